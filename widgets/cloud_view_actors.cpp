#include "widgets/cloud_view_actors.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>

namespace adit::widgets::actors {

vtkSmartPointer<vtkLookupTable> lookupTable(ColorMapKind kind) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const Rgb c = colorAt(kind, i / 255.0);
    lut->SetTableValue(i, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  lut->Build();
  return lut;
}

vtkSmartPointer<vtkActor> cloud(vtkPolyData* data, vtkLookupTable* lut, int pointSize) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("height");
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  mapper->UseLookupTableScalarRangeOn();
  mapper->StaticOn();  // the data never changes: skip pipeline checks each frame
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(pointSize);
  actor->GetProperty()->SetInterpolationToFlat();
  actor->GetProperty()->LightingOff();
  return actor;
}

void colourBy(vtkActor* cloud, const char* array, vtkLookupTable* lut, const double range[2]) {
  auto* mapper = vtkPolyDataMapper::SafeDownCast(cloud->GetMapper());
  mapper->SelectColorArray(array);
  mapper->SetLookupTable(lut);
  lut->SetTableRange(range[0], range[1]);
  mapper->Modified();
}

vtkSmartPointer<vtkActor> trajectory(const core::Trajectory& t, double t0, const QColor& colour) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto time = vtkSmartPointer<vtkFloatArray>::New();
  time->SetName("time");
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(static_cast<int>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector3d p = t[i].pose.translation();
    points->InsertNextPoint(p.x(), p.y(), p.z());
    time->InsertNextValue(static_cast<float>(t[i].stamp.seconds() - t0));
    cells->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(cells);
  poly->GetPointData()->AddArray(time);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("time");
  mapper->ScalarVisibilityOff();
  mapper->UseLookupTableScalarRangeOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->GetProperty()->SetLineWidth(3);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> sphere(const QVector3D& centre, double radius, const QColor& colour) {
  auto src = vtkSmartPointer<vtkSphereSource>::New();
  src->SetCenter(centre.x(), centre.y(), centre.z());
  src->SetRadius(radius);
  src->SetThetaResolution(16);
  src->SetPhiResolution(12);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> line(const QVector3D& a, const QVector3D& b, const QColor& colour, double width) {
  auto src = vtkSmartPointer<vtkLineSource>::New();
  src->SetPoint1(a.x(), a.y(), a.z());
  src->SetPoint2(b.x(), b.y(), b.z());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(src->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkBillboardTextActor3D> label(const QVector3D& at, const QString& text, const QColor& colour,
                                               int fontSize) {
  auto actor = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  actor->SetInput(text.toUtf8().constData());
  actor->SetPosition(at.x(), at.y(), at.z());
  actor->SetDisplayOffset(8, 8);
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontSize(fontSize);
  p->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  p->SetBackgroundColor(0.05, 0.05, 0.08);
  p->SetBackgroundOpacity(0.6);
  p->SetFrame(false);
  actor->PickableOff();
  return actor;
}

}  // namespace adit::widgets::actors
