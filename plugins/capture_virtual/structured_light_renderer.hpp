#pragma once
// Ray-traced structured-light sensor (Embree 3): depth, cloud, normals, grey image and
// ground-truth instance mask of a scene made of static meshes and instances of one part mesh.

#include <cstdint>
#include <memory>
#include <stop_token>
#include <vector>

#include "engine/core/camera.hpp"
#include "engine/core/error.hpp"
#include "engine/core/image.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"
#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

/// Sensor model parameters of one rendering.
struct RenderSettings {
  /// Projector offset from the camera along camera +X, m (0: no structured-light shadows).
  double projectorBaseline = 0.1;
  /// Depth noise sigma = noiseCoefficient * z^2 (1/m); 0 renders exact depth.
  double noiseCoefficient = 0;
  /// A point whose normal is further than this from the view ray is a dropout, rad.
  double grazingAngleLimit = 1.4;
  double ambient = 0.15;        ///< share of the grey level lit by ambient light, [0, 1]
  double grayNoise = 2.0;       ///< sigma of the grey-level noise, grey levels
  double partAlbedo = 0.8;      ///< reflectance of the parts
  double staticAlbedo = 0.45;   ///< reflectance of the bin and the environment
  std::uint64_t noiseSeed = 0;  ///< seeds the per-pixel noise of this frame
  int threads = 2;
  /// Also count, per part, the pixels it would cover alone (for visible fractions).
  bool computeFractions = true;
};

/// One part to draw.
struct RenderedPart {
  std::int64_t id = -1;
  Pose worldFromModel = Pose::Identity();
};

/// Everything one rendering produces. Pixel (x, y) looks along intrinsics.ray(x, y).
struct RenderOutput {
  PointCloud cloud;  ///< organized, camera frame, NaN where there is no measurement
  Image depth;       ///< Depth32F, camera z in m, 0 where there is no measurement
  Image gray;        ///< Gray8 image lit by the projector and ambient light
  Image mask;        ///< Gray16: id + 1 of the part seen first at each pixel, 0 elsewhere
  /// Per part (in the order given): pixels where it is the first surface along the camera ray.
  std::vector<std::size_t> visiblePixels;
  /// Per part: pixels its silhouette covers when it is alone in front of the camera (nothing else
  /// in the scene). Filled when computeFractions is set.
  std::vector<std::size_t> alonePixels;
};

/// An Embree scene of the static geometry plus a prototype of the part, instanced per frame.
class StructuredLightRenderer {
 public:
  /// Builds the device and the static scenes; `staticMeshes` are in the world frame, `partMesh`
  /// in the part's model frame (may be empty when no part is ever drawn). `buildThreads` limits
  /// Embree's BVH build threads.
  static Result<std::unique_ptr<StructuredLightRenderer>> create(
      const TriangleMesh& partMesh, const std::vector<TriangleMesh>& staticMeshes,
      int buildThreads = 2);
  ~StructuredLightRenderer();
  StructuredLightRenderer(const StructuredLightRenderer&) = delete;
  StructuredLightRenderer& operator=(const StructuredLightRenderer&) = delete;

  /// Renders one frame seen from `worldFromCamera` (+Z viewing, X right, Y down).
  /// Aborted when `stop` is requested.
  Result<RenderOutput> render(const CameraIntrinsics& intrinsics, const Pose& worldFromCamera,
                              const std::vector<RenderedPart>& parts,
                              const RenderSettings& settings, std::stop_token stop) const;

 private:
  struct Impl;
  explicit StructuredLightRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Scales intrinsics to another resolution (0.5: half width and height), keeping the field of
/// view: pixel centres stay at integer coordinates.
CameraIntrinsics scaleIntrinsics(const CameraIntrinsics& intrinsics, double scale);

}  // namespace pdk::capture_virtual
