#include "tests/widgets/gui_test_support.hpp"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <cstdlib>
#include <cstring>

namespace adit::test {
namespace {

vtkSmartPointer<vtkImageData> toVtk(const QImage& in) {
  const QImage img = in.convertToFormat(QImage::Format_RGB888);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(img.width(), img.height(), 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < img.height(); ++y) {
    // VTK images start at the bottom row.
    auto* dst = static_cast<unsigned char*>(out->GetScalarPointer(0, img.height() - 1 - y, 0));
    std::memcpy(dst, img.constScanLine(y), static_cast<std::size_t>(img.width()) * 3);
  }
  return out;
}

}  // namespace

double contentShare(const QImage& in) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  if (img.isNull()) return 0;
  QHash<QRgb, int> counts;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) ++counts[img.pixel(x, y)];
  QRgb common = 0;
  int best = -1;
  for (auto it = counts.begin(); it != counts.end(); ++it)
    if (it.value() > best) best = it.value(), common = it.key();
  int differ = 0, total = 0;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2, ++total) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - qRed(common)) > 24 || std::abs(qGreen(p) - qGreen(common)) > 24 ||
          std::abs(qBlue(p) - qBlue(common)) > 24)
        ++differ;
    }
  return total ? static_cast<double>(differ) / total : 0;
}

double compareWithBaseline(const QImage& img, const QString& name, QString* report) {
  const QString baseline = QString(ADIT_TEST_DATA_DIR) + "/screenshots/" + name + ".png";
  const QImage rgb = img.convertToFormat(QImage::Format_RGB888);
  if (qEnvironmentVariableIntValue("ADIT_UPDATE_BASELINES") == 1) rgb.save(baseline);
  QDir().mkpath(QString(ADIT_TEST_OUTPUT_DIR) + "/screenshots");
  const QString actual = QString(ADIT_TEST_OUTPUT_DIR) + "/screenshots/" + name + ".png";
  rgb.save(actual);
  if (!QFileInfo::exists(baseline)) {
    *report = QString("no baseline %1; review %2 and copy it there").arg(baseline, actual);
    return -1;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.toUtf8().constData());
  reader->Update();
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(toVtk(rgb));
  diff->SetImageData(reader->GetOutput());
  diff->Update();
  *report =
      QString("baseline %1, this run %2: thresholded error %3").arg(baseline, actual).arg(diff->GetThresholdedError());
  return diff->GetThresholdedError();
}

double imageDifference(const QImage& a, const QImage& b) {
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(toVtk(a));
  diff->SetImageData(toVtk(b));
  diff->Update();
  return diff->GetThresholdedError();
}

}  // namespace adit::test
