#pragma once
// Private to app/view: small builders of VTK geometry (meshes, boxes, frames, lines, labels).

#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include "engine/core/pose.hpp"
#include "engine/geometry/mesh_loader.hpp"

namespace pdk::gui::vtk {

/// RGB colour in [0, 1].
using Rgb = Eigen::Vector3d;

/// Triangles of a mesh with smooth point normals.
vtkSmartPointer<vtkPolyData> polyData(const geometry::TriangleSoup& soup);
/// A box of edge lengths `size` centred on its origin.
vtkSmartPointer<vtkPolyData> box(const Eigen::Vector3d& size);
/// A cylinder of `radius` and `length` along z, centred on z = `centreZ`.
vtkSmartPointer<vtkPolyData> cylinder(double radius, double length, double centreZ = 0);
/// A sphere of `radius`.
vtkSmartPointer<vtkPolyData> sphere(double radius);
/// Three axes of `length` coloured red, green, blue (x, y, z), as lines.
vtkSmartPointer<vtkPolyData> axes(double length);
/// An open polyline through `points`.
vtkSmartPointer<vtkPolyData> polyline(const std::vector<Eigen::Vector3d>& points);
/// Separate segments: points[2i] to points[2i + 1].
vtkSmartPointer<vtkPolyData> segments(const std::vector<Eigen::Vector3d>& points);

/// A surface actor showing `data` in one colour.
vtkSmartPointer<vtkActor> surfaceActor(vtkPolyData* data, const Rgb& color, double opacity = 1.0);
/// A line actor; uses the data's point colours when it has them.
vtkSmartPointer<vtkActor> lineActor(vtkPolyData* data, const Rgb& color, float width);
/// A text label that always faces the camera, at a world position.
vtkSmartPointer<vtkBillboardTextActor3D> label(const std::string& text, const Eigen::Vector3d& at,
                                               const Rgb& color, int fontSize = 14);

/// Places an actor: world pose times a per-axis scale.
void setPose(vtkProp3D* actor, const Pose& pose, const Eigen::Vector3d& scale = {1, 1, 1});

}  // namespace pdk::gui::vtk
