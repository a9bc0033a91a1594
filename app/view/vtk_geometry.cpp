#include "app/view/vtk_geometry.hpp"

#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

namespace pdk::gui::vtk {

vtkSmartPointer<vtkPolyData> polyData(const geometry::TriangleSoup& soup) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(soup.vertices.size()));
  for (std::size_t i = 0; i < soup.vertices.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), soup.vertices[i].data());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(soup.triangles.size()),
                       static_cast<vtkIdType>(soup.triangles.size() * 3));
  for (const auto& t : soup.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto raw = vtkSmartPointer<vtkPolyData>::New();
  raw->SetPoints(points);
  raw->SetPolys(polys);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(raw);
  normals->SetFeatureAngle(40);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->Update();
  return normals->GetOutput();
}

vtkSmartPointer<vtkPolyData> box(const Eigen::Vector3d& size) {
  auto source = vtkSmartPointer<vtkCubeSource>::New();
  source->SetXLength(size.x());
  source->SetYLength(size.y());
  source->SetZLength(size.z());
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> cylinder(double radius, double length, double centreZ) {
  // vtkCylinderSource's axis is y: turn it onto z.
  auto source = vtkSmartPointer<vtkCylinderSource>::New();
  source->SetRadius(radius);
  source->SetHeight(length);
  source->SetResolution(32);
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->Translate(0, 0, centreZ);
  transform->RotateX(90);
  auto filter = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetTransform(transform);
  filter->Update();
  return filter->GetOutput();
}

vtkSmartPointer<vtkPolyData> sphere(double radius) {
  auto source = vtkSmartPointer<vtkSphereSource>::New();
  source->SetRadius(radius);
  source->SetThetaResolution(24);
  source->SetPhiResolution(16);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> axes(double length) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetName("colors");
  const unsigned char rgb[3][3] = {{230, 40, 40}, {40, 200, 40}, {50, 90, 240}};
  for (int axis = 0; axis < 3; ++axis) {
    double end[3] = {0, 0, 0};
    end[axis] = length;
    const vtkIdType a = points->InsertNextPoint(0, 0, 0);
    const vtkIdType b = points->InsertNextPoint(end);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(rgb[axis]);
    colors->InsertNextTypedTuple(rgb[axis]);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetPointData()->SetScalars(colors);
  return data;
}

vtkSmartPointer<vtkPolyData> polyline(const std::vector<Eigen::Vector3d>& pts) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (pts.size() >= 2) {
    lines->InsertNextCell(static_cast<int>(pts.size()));
    for (const auto& p : pts) lines->InsertCellPoint(points->InsertNextPoint(p.data()));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

vtkSmartPointer<vtkPolyData> segments(const std::vector<Eigen::Vector3d>& pts) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const vtkIdType ids[2] = {points->InsertNextPoint(pts[i].data()),
                              points->InsertNextPoint(pts[i + 1].data())};
    lines->InsertNextCell(2, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

vtkSmartPointer<vtkActor> surfaceActor(vtkPolyData* data, const Rgb& color, double opacity) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.x(), color.y(), color.z());
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
  return actor;
}

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* data, const Rgb& color, float width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarVisibility(data->GetPointData()->GetScalars() != nullptr);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.x(), color.y(), color.z());
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkBillboardTextActor3D> label(const std::string& text, const Eigen::Vector3d& at,
                                               const Rgb& color, int fontSize) {
  auto actor = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  actor->SetInput(text.c_str());
  actor->SetPosition(at.x(), at.y(), at.z());
  actor->GetTextProperty()->SetFontSize(fontSize);
  actor->GetTextProperty()->SetColor(color.x(), color.y(), color.z());
  actor->GetTextProperty()->SetBackgroundColor(0.05, 0.05, 0.05);
  actor->GetTextProperty()->SetBackgroundOpacity(0.55);
  actor->GetTextProperty()->SetJustificationToCentered();
  actor->PickableOff();
  return actor;
}

void setPose(vtkProp3D* actor, const Pose& pose, const Eigen::Vector3d& scale) {
  const Eigen::Matrix4d m =
      pose.matrix() * Eigen::Vector4d(scale.x(), scale.y(), scale.z(), 1).asDiagonal();
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, m(r, c));
  actor->SetUserMatrix(matrix);
}

}  // namespace pdk::gui::vtk
