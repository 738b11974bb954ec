#pragma once
// VTK pieces of the 3D view (internal to widgets/): lookup tables from our colour maps,
// the actor of a cloud, of a trajectory (a polyline with a "time" array), spheres, lines
// and billboard labels for markers, picks and measurements.

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <QColor>
#include <QString>
#include <QVector3D>

#include "engine/core/trajectory.hpp"
#include "widgets/color_map.hpp"

namespace adit::widgets::actors {

vtkSmartPointer<vtkLookupTable> lookupTable(ColorMapKind kind);
/// Points coloured through `lut` by a point array chosen later (see colourBy).
vtkSmartPointer<vtkActor> cloud(vtkPolyData* data, vtkLookupTable* lut, int pointSize);
void colourBy(vtkActor* cloud, const char* array, vtkLookupTable* lut, const double range[2]);
/// A polyline through the positions with a point array "time" = stamp - t0 [s].
vtkSmartPointer<vtkActor> trajectory(const core::Trajectory& t, double t0, const QColor& colour);
vtkSmartPointer<vtkActor> sphere(const QVector3D& centre, double radius, const QColor& colour);
vtkSmartPointer<vtkActor> line(const QVector3D& a, const QVector3D& b, const QColor& colour, double width = 3);
vtkSmartPointer<vtkBillboardTextActor3D> label(const QVector3D& at, const QString& text, const QColor& colour,
                                               int fontSize = 16);

}  // namespace adit::widgets::actors
