#include "app/view/cloud_layer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <vector>

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLActor.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "app/view/cell_scene.hpp"
#include "app/view/scene_view.hpp"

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

/// The value at fraction `q` (0..1) of `values` (reordered).
float quantile(std::vector<float>& values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

/// The cloud's actor: lets its layer choose the level of detail for the view it is drawn in.
class CloudActor : public vtkOpenGLActor {
 public:
  static CloudActor* New();
  vtkTypeMacro(CloudActor, vtkOpenGLActor);
  CloudLayer* layer = nullptr;
  int RenderOpaqueGeometry(vtkViewport* viewport) override {
    if (layer) layer->chooseLevel(vtkRenderer::SafeDownCast(viewport));
    return vtkOpenGLActor::RenderOpaqueGeometry(viewport);
  }
};
vtkStandardNewMacro(CloudActor);

/// A well-mixed hash of a point index: the level-k subset is the points whose hash is 0 modulo
/// 2^k, so the subsets are nested and carry no stripes of the sensor's grid.
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

/// On unless the environment sets PDK_CLOUD_LOD=0 (to compare pictures and timings without it).
std::atomic<bool> lodByDefault{[] {
  const char* env = std::getenv("PDK_CLOUD_LOD");
  return !(env && std::string_view(env) == "0");
}()};
std::atomic<std::size_t> lastDrawn{0};

/// Deepest level of detail: 1 point of 2^kMaxLevel.
constexpr int kMaxLevel = 6;

/// Points inside the height volume needed before its statistics are trusted.
constexpr std::size_t kMinVolumePoints = 200;
/// Without a height volume: this fraction of the footprint's extent is left out on every side.
constexpr double kFootprintMargin = 0.15;
/// Wall faces are this far inside the volume's side walls at most (sensor noise, thickness).
constexpr double kWallMargin = 0.01;

}  // namespace

void SceneView::setCloudLevelOfDetail(bool on) { lodByDefault = on; }
bool SceneView::cloudLevelOfDetail() { return lodByDefault; }
std::size_t SceneView::lastCloudPointsDrawn() { return lastDrawn; }

CloudLayer::CloudLayer() : lod_(lodByDefault) {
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
  auto actor = vtkSmartPointer<CloudActor>::New();
  actor->layer = this;
  actor_ = actor;
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetPointSize(2.0f);
  actor_->GetProperty()->LightingOff();  // points have no normals: flat colour, no light pass
  actor_->GetProperty()->SetInterpolationToFlat();
  actor_->PickableOff();
}

void CloudLayer::setPointSize(float size) { actor_->GetProperty()->SetPointSize(size); }

void CloudLayer::setLevelOfDetail(bool on) { lod_ = on; }

vtkSmartPointer<vtkCellArray> CloudLayer::levelVerts(int level) {
  auto& verts = levelVerts_[level];
  if (verts) return verts;
  // One vertex cell per drawn point: offsets 0..m, connectivity = the indices of the subset.
  const vtkIdType n = std::max<vtkIdType>(vertexCount_, 0);
  const std::uint32_t mask = (1u << level) - 1u;
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->Allocate(level == 0 ? n : n / (vtkIdType{1} << level) + 64);
  for (vtkIdType i = 0; i < n; ++i)
    if ((mix(static_cast<std::uint32_t>(i)) & mask) == 0) connectivity->InsertNextValue(i);
  const vtkIdType m = connectivity->GetNumberOfTuples();
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(m + 1);
  for (vtkIdType i = 0; i <= m; ++i) offsets->SetValue(i, i);
  verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  return verts;
}

void CloudLayer::chooseLevel(vtkRenderer* renderer) {
  int level = 0;
  if (lod_ && renderer && vertexCount_ > 0 && bounds_[0] <= bounds_[1]) {
    // Screen footprint: the viewport part of the 2D box around the projected bounds (an upper
    // bound of the pixels the cloud covers). Any corner behind the camera: draw everything.
    const int* size = renderer->GetSize();
    vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        renderer->GetTiledAspectRatio(), -1, 1);
    double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
    bool behind = false;
    for (int c = 0; c < 8; ++c) {
      const double p[4] = {bounds_[c & 1], bounds_[2 + ((c >> 1) & 1)], bounds_[4 + (c >> 2)], 1};
      double q[4];
      m->MultiplyPoint(p, q);
      if (q[3] <= 1e-9) {
        behind = true;
        break;
      }
      x0 = std::min(x0, q[0] / q[3]), x1 = std::max(x1, q[0] / q[3]);
      y0 = std::min(y0, q[1] / q[3]), y1 = std::max(y1, q[1] / q[3]);
    }
    if (!behind) {
      const double w = std::max(0.0, std::min(x1, 1.0) - std::max(x0, -1.0)) * 0.5 * size[0];
      const double h = std::max(0.0, std::min(y1, 1.0) - std::max(y0, -1.0)) * 0.5 * size[1];
      const double cell = std::max(1.0, static_cast<double>(actor_->GetProperty()->GetPointSize()));
      const double needed = std::max(1.0, kPointsPerCell * w * h / (cell * cell));
      const double ratio = static_cast<double>(vertexCount_) / needed;  // points per needed point
      // Levels are powers of two; a change needs a clear margin, so an orbit does not flicker.
      level = level_;
      while (level < kMaxLevel && ratio >= std::ldexp(1.0, level + 1) * 1.2) ++level;
      while (level > 0 && ratio < std::ldexp(1.0, level)) --level;
    }
  }
  if (level != level_ || !data_->GetVerts() ||
      data_->GetVerts() != levelVerts_[level].GetPointer()) {
    level_ = level;
    data_->SetVerts(levelVerts(level));
  }
  pointsDrawn_ = static_cast<std::size_t>(data_->GetVerts()->GetNumberOfCells());
  lastDrawn = pointsDrawn_;
}

void CloudLayer::setHeightVolume(const Pose& worldFromVolume, const Eigen::Vector3d& size) {
  volume_ = Volume{worldFromVolume.inverse(), size};
}

std::pair<float, float> CloudLayer::robustHeightRange(const float* xyz, std::size_t n) const {
  std::vector<float> heights;
  if (volume_) {
    heights.reserve(n / 2);
    const Eigen::Matrix3f r = volume_->volumeFromWorld.linear().cast<float>();
    const Eigen::Vector3f t = volume_->volumeFromWorld.translation().cast<float>();
    const float hx = static_cast<float>(0.5 * volume_->size.x() - kWallMargin);
    const float hy = static_cast<float>(0.5 * volume_->size.y() - kWallMargin);
    const float top = static_cast<float>(volume_->size.z());
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f w(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      const Eigen::Vector3f p = r * w + t;
      if (std::abs(p.x()) <= hx && std::abs(p.y()) <= hy && p.z() >= -kWallMargin && p.z() <= top)
        heights.push_back(w.z());
    }
  }
  if (heights.size() < kMinVolumePoints) {
    // No bin known: the middle of the cloud's footprint (a bin camera sees the bin's walls and rim
    // at the footprint's edges), all of it when that holds too few points.
    heights.clear();
    const float x0 = static_cast<float>(bounds_[0] + kFootprintMargin * (bounds_[1] - bounds_[0]));
    const float x1 = static_cast<float>(bounds_[1] - kFootprintMargin * (bounds_[1] - bounds_[0]));
    const float y0 = static_cast<float>(bounds_[2] + kFootprintMargin * (bounds_[3] - bounds_[2]));
    const float y1 = static_cast<float>(bounds_[3] - kFootprintMargin * (bounds_[3] - bounds_[2]));
    for (std::size_t i = 0; i < n; ++i)
      if (xyz[3 * i] >= x0 && xyz[3 * i] <= x1 && xyz[3 * i + 1] >= y0 && xyz[3 * i + 1] <= y1)
        heights.push_back(xyz[3 * i + 2]);
  }
  if (heights.size() < kMinVolumePoints) {
    heights.resize(n);
    for (std::size_t i = 0; i < n; ++i) heights[i] = xyz[3 * i + 2];
  }
  if (heights.empty()) return {0.0f, 1.0f};
  const float lo = quantile(heights, 0.01);
  const float hi = quantile(heights, 0.99);
  return {lo, hi > lo ? hi : lo + 1e-3f};
}

std::size_t CloudLayer::set(const PointCloud& cloud, const Pose& worldFromCloud,
                            CloudColoring coloring, std::size_t maxPoints) {
  const Eigen::Matrix3f rotation = worldFromCloud.linear().cast<float>();
  const Eigen::Vector3f translation = worldFromCloud.translation().cast<float>();
  std::size_t finite = 0;
  for (const auto& p : cloud.points) finite += p.allFinite() ? 1 : 0;
  const std::size_t stride =
      maxPoints > 0 && finite > maxPoints ? (finite + maxPoints - 1) / maxPoints : 1;
  const std::size_t valid = (finite + stride - 1) / stride;
  const auto n = static_cast<vtkIdType>(valid);

  // The arrays are refilled in place while the point count stays (every capture of one camera):
  // no reallocation, and the mapper re-uploads the same buffer size.
  const bool resized = !coords_ || coords_->GetNumberOfTuples() != n;
  if (resized) {
    coords_ = vtkSmartPointer<vtkFloatArray>::New();
    coords_->SetNumberOfComponents(3);
    coords_->SetNumberOfTuples(n);
    colors_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors_->SetNumberOfComponents(3);
    colors_->SetNumberOfTuples(n);
    colors_->SetName("colors");
  }
  float* out = coords_->GetPointer(0);
  const bool byIntensity = coloring == CloudColoring::Intensity && cloud.hasIntensity();
  std::vector<float> intensity(byIntensity ? valid : 0);
  std::size_t k = 0, seen = 0;
  for (std::size_t i = 0; i < cloud.points.size() && k < valid; ++i) {
    if (!cloud.points[i].allFinite()) continue;
    if (seen++ % stride != 0) continue;
    const Eigen::Vector3f w = rotation * cloud.points[i] + translation;
    out[3 * k] = w.x();
    out[3 * k + 1] = w.y();
    out[3 * k + 2] = w.z();
    if (byIntensity) intensity[k] = cloud.intensity[i];
    ++k;
  }

  bounds_[0] = bounds_[2] = bounds_[4] = std::numeric_limits<double>::max();
  bounds_[1] = bounds_[3] = bounds_[5] = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < valid; ++i)
    for (int a = 0; a < 3; ++a) {
      bounds_[2 * a] = std::min(bounds_[2 * a], static_cast<double>(out[3 * i + a]));
      bounds_[2 * a + 1] = std::max(bounds_[2 * a + 1], static_cast<double>(out[3 * i + a]));
    }

  unsigned char* rgb = colors_->GetPointer(0);
  if (coloring == CloudColoring::Uniform) {
    for (std::size_t i = 0; i < valid; ++i)
      rgb[3 * i] = 200, rgb[3 * i + 1] = 200, rgb[3 * i + 2] = 210;
  } else if (byIntensity) {
    for (std::size_t i = 0; i < valid; ++i) {
      const auto g = static_cast<unsigned char>(40 + 215 * std::clamp(intensity[i], 0.0f, 1.0f));
      rgb[3 * i] = g, rgb[3 * i + 1] = g, rgb[3 * i + 2] = g;
    }
  } else {
    heightRange_ = robustHeightRange(out, valid);
    const float lo = heightRange_.first, span = heightRange_.second - heightRange_.first;
    for (std::size_t i = 0; i < valid; ++i) heatColor((out[3 * i + 2] - lo) / span, rgb + 3 * i);
  }
  coords_->Modified();
  colors_->Modified();

  if (resized) {
    data_->GetPoints()->SetData(coords_);
    data_->GetPointData()->SetScalars(colors_);
  }
  if (vertexCount_ != n) {
    // Vertex cells are rebuilt only when the point count changes.
    vertexCount_ = n;
    levelVerts_.clear();
    data_->SetVerts(levelVerts(level_));
    pointsDrawn_ = static_cast<std::size_t>(data_->GetVerts()->GetNumberOfCells());
  }

  data_->GetPoints()->Modified();
  data_->Modified();
  return valid;
}

void CloudLayer::clear() {
  PointCloud empty;
  set(empty, Pose::Identity(), CloudColoring::Uniform);
}

}  // namespace pdk::gui
