#pragma once
// Helpers of the QtTest programs: a not-blank check for screenshots and a baseline
// comparison with a tolerance, as VTK's regression tests do (vtkImageDifference).

#include <QImage>
#include <QString>

namespace adit::test {

/// Share of pixels that differ from the image's most common colour by more than 24 grey
/// levels in some channel (0 for a blank image).
double contentShare(const QImage& img);

/// Compares with tests/data/screenshots/<name>.png through vtkImageDifference (which
/// tolerates anti-aliasing shifts of a pixel). Returns the thresholded error (VTK's
/// regression tests fail above 10; 0 = identical), or -1 when there is no baseline; the
/// image is then written to <build>/screenshots/<name>.png to be reviewed and copied
/// into tests/data/screenshots/. ADIT_UPDATE_BASELINES=1 writes the baseline instead.
double compareWithBaseline(const QImage& img, const QString& name, QString* report);

/// The same thresholded error between two images of one size.
double imageDifference(const QImage& a, const QImage& b);

}  // namespace adit::test
