#include "app/view/cloud_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "app/view/cell_scene.hpp"

namespace pdk::gui {

namespace {

/// Blue -> cyan -> green -> yellow -> red ramp for t in [0, 1].
void heatColor(float t, unsigned char* rgb) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float r = std::clamp(1.5f - std::abs(4.0f * t - 3.0f), 0.0f, 1.0f);
  const float g = std::clamp(1.5f - std::abs(4.0f * t - 2.0f), 0.0f, 1.0f);
  const float b = std::clamp(1.5f - std::abs(4.0f * t - 1.0f), 0.0f, 1.0f);
  rgb[0] = static_cast<unsigned char>(255 * r);
  rgb[1] = static_cast<unsigned char>(255 * g);
  rgb[2] = static_cast<unsigned char>(255 * b);
}

}  // namespace

CloudLayer::CloudLayer() {
  data_ = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  data_->SetPoints(points);
  data_->SetVerts(vtkSmartPointer<vtkCellArray>::New());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data_);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetPointSize(2.0f);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
}

void CloudLayer::setPointSize(float size) { actor_->GetProperty()->SetPointSize(size); }

std::size_t CloudLayer::set(const PointCloud& cloud, const Pose& worldFromCloud,
                            CloudColoring coloring, std::size_t maxPoints) {
  const Eigen::Matrix3f rotation = worldFromCloud.linear().cast<float>();
  const Eigen::Vector3f translation = worldFromCloud.translation().cast<float>();
  std::size_t finite = 0;
  for (const auto& p : cloud.points) finite += p.allFinite() ? 1 : 0;
  const std::size_t stride =
      maxPoints > 0 && finite > maxPoints ? (finite + maxPoints - 1) / maxPoints : 1;
  const std::size_t valid = (finite + stride - 1) / stride;

  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(valid));
  float* out = coords->GetPointer(0);
  std::vector<float> value(valid);
  const bool byIntensity = coloring == CloudColoring::Intensity && cloud.hasIntensity();
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  std::size_t k = 0, seen = 0;
  for (std::size_t i = 0; i < cloud.points.size() && k < valid; ++i) {
    if (!cloud.points[i].allFinite()) continue;
    if (seen++ % stride != 0) continue;
    const Eigen::Vector3f w = rotation * cloud.points[i] + translation;
    out[3 * k] = w.x();
    out[3 * k + 1] = w.y();
    out[3 * k + 2] = w.z();
    value[k] = byIntensity ? cloud.intensity[i] : w.z();
    lo = std::min(lo, value[k]);
    hi = std::max(hi, value[k]);
    ++k;
  }
  if (byIntensity) lo = 0, hi = 1;
  const float span = hi > lo ? hi - lo : 1.0f;

  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(valid));
  colors->SetName("colors");
  unsigned char* rgb = colors->GetPointer(0);
  for (std::size_t i = 0; i < valid; ++i) {
    const float t = (value[i] - lo) / span;
    if (coloring == CloudColoring::Uniform) {
      rgb[3 * i] = 200, rgb[3 * i + 1] = 200, rgb[3 * i + 2] = 210;
    } else if (byIntensity) {
      const auto g = static_cast<unsigned char>(40 + 215 * std::clamp(t, 0.0f, 1.0f));
      rgb[3 * i] = g, rgb[3 * i + 1] = g, rgb[3 * i + 2] = g;
    } else {
      heatColor(t, rgb + 3 * i);
    }
  }

  data_->GetPoints()->SetData(coords);
  if (vertexCount_ != static_cast<vtkIdType>(valid)) {
    // One vertex cell per point: offsets 0..n, connectivity 0..n-1 (rebuilt only when n changes).
    const auto n = static_cast<vtkIdType>(valid);
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfTuples(n + 1);
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    connectivity->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) {
      offsets->SetValue(i, i);
      connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    verts->SetData(offsets, connectivity);
    data_->SetVerts(verts);
    vertexCount_ = n;
  }
  data_->GetPointData()->SetScalars(colors);
  data_->Modified();
  return valid;
}

void CloudLayer::clear() {
  PointCloud empty;
  set(empty, Pose::Identity(), CloudColoring::Uniform);
}

}  // namespace pdk::gui
