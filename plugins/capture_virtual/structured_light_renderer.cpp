#include "plugins/capture_virtual/structured_light_renderer.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

#include "plugins/capture_virtual/parallel_for.hpp"
#include "plugins/capture_virtual/pixel_noise.hpp"

namespace pdk::capture_virtual {
namespace {

constexpr unsigned kStaticInstance = 0;  // instance id of the static scene; part k is k + 1
constexpr float kShadowOffset = 1e-5f;   // m along the normal before a shadow ray starts

void onEmbreeError(void* user, RTCError code, const char* message) {
  auto* sink = static_cast<std::pair<std::mutex, std::string>*>(user);
  std::lock_guard lock(sink->first);
  sink->second = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                 (message ? message : "(no message)");
}

void attachMesh(RTCDevice device, RTCScene scene, const TriangleMesh& mesh, unsigned id) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    return;
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.vertices[i][k];
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh.triangles[i][k];
  rtcCommitGeometry(geometry);
  rtcAttachGeometryByID(scene, geometry, id);
  rtcReleaseGeometry(geometry);
}

void attachInstance(RTCDevice device, RTCScene top, RTCScene instanced, const Pose& pose,
                    unsigned id) {
  RTCGeometry instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(instance, instanced);
  rtcSetGeometryTimeStepCount(instance, 1);
  float xfm[12];
  const Eigen::Matrix<double, 3, 4> m = pose.matrix().topRows<3>();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(m(r, c));
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(instance);
  rtcAttachGeometryByID(top, instance, id);
  rtcReleaseGeometry(instance);
}

constexpr std::size_t kPacket = 16;  // rays traced together (rtcIntersect16)

/// Lane `i` of a packet: a ray from `origin` along `direction` (not normalised), t in [0, tfar].
void setRay(RTCRay16& ray, std::size_t i, const Eigen::Vector3f& origin,
            const Eigen::Vector3f& direction, float tfar) {
  ray.org_x[i] = origin.x();
  ray.org_y[i] = origin.y();
  ray.org_z[i] = origin.z();
  ray.dir_x[i] = direction.x();
  ray.dir_y[i] = direction.y();
  ray.dir_z[i] = direction.z();
  ray.tnear[i] = 0;
  ray.tfar[i] = tfar;
  ray.time[i] = 0;
  ray.mask[i] = 0xFFFFFFFFu;
  ray.id[i] = static_cast<unsigned>(i);
  ray.flags[i] = 0;
}

std::vector<Eigen::Vector3f> triangleNormals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> normals(mesh.triangles.size());
  for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = mesh.normal(i);
  return normals;
}

/// Pixel rectangle [x0, x1) x [y0, y1) that holds the projection of a world box.
struct PixelRect {
  std::size_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

PixelRect projectBounds(const Eigen::AlignedBox3d& modelBounds, const Pose& cameraFromModel,
                        const CameraIntrinsics& intrinsics) {
  PixelRect all{0, 0, intrinsics.width, intrinsics.height};
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner =
        cameraFromModel * modelBounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
    if (corner.z() <= 1e-6) return all;  // reaches behind the camera: search the whole image
    const Eigen::Vector2d uv = intrinsics.project(corner);
    u0 = std::min(u0, uv.x());
    v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x());
    v1 = std::max(v1, uv.y());
  }
  auto clampTo = [](double value, std::size_t size) {
    return static_cast<std::size_t>(std::clamp(value, 0.0, static_cast<double>(size)));
  };
  // Pixel centres sit at integer coordinates; grow by one pixel against rounding.
  return {
      clampTo(std::floor(u0) - 1, intrinsics.width), clampTo(std::floor(v0) - 1, intrinsics.height),
      clampTo(std::ceil(u1) + 2, intrinsics.width), clampTo(std::ceil(v1) + 2, intrinsics.height)};
}

}  // namespace

struct StructuredLightRenderer::Impl {
  RTCDevice device = nullptr;
  RTCScene staticScene = nullptr;
  RTCScene partScene = nullptr;
  bool hasStatic = false;
  bool hasPart = false;
  std::vector<std::vector<Eigen::Vector3f>> staticNormals;  // per static mesh, per triangle
  std::vector<Eigen::Vector3f> partNormals;                 // model frame
  Eigen::AlignedBox3d partBounds;
  std::pair<std::mutex, std::string> error;

  ~Impl() {
    if (staticScene) rtcReleaseScene(staticScene);
    if (partScene) rtcReleaseScene(partScene);
    if (device) rtcReleaseDevice(device);
  }
  std::string lastError() {
    std::lock_guard lock(error.first);
    return error.second;
  }
};

StructuredLightRenderer::StructuredLightRenderer(std::unique_ptr<Impl> impl)
    : impl_(std::move(impl)) {}

StructuredLightRenderer::~StructuredLightRenderer() = default;

Result<std::unique_ptr<StructuredLightRenderer>> StructuredLightRenderer::create(
    const TriangleMesh& partMesh, const std::vector<TriangleMesh>& staticMeshes, int buildThreads) {
  auto impl = std::make_unique<Impl>();
  const std::string config = "threads=" + std::to_string(std::max(1, buildThreads));
  impl->device = rtcNewDevice(config.c_str());
  if (impl->device == nullptr)
    return fail(ErrorCode::Unsupported,
                "virtual camera: cannot create an Embree device (error " +
                    std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) +
                    "); the CPU may lack the SSE2 Embree needs");
  rtcSetDeviceErrorFunction(impl->device, onEmbreeError, &impl->error);

  impl->staticScene = rtcNewScene(impl->device);
  // Robust: watertight triangle tests, so no camera ray slips through a shared edge.
  rtcSetSceneFlags(impl->staticScene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->staticScene, RTC_BUILD_QUALITY_HIGH);
  for (std::size_t i = 0; i < staticMeshes.size(); ++i) {
    impl->staticNormals.push_back(triangleNormals(staticMeshes[i]));
    if (staticMeshes[i].empty()) continue;
    attachMesh(impl->device, impl->staticScene, staticMeshes[i], static_cast<unsigned>(i));
    impl->hasStatic = true;
  }
  rtcCommitScene(impl->staticScene);

  impl->partScene = rtcNewScene(impl->device);
  rtcSetSceneFlags(impl->partScene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->partScene, RTC_BUILD_QUALITY_HIGH);
  if (!partMesh.empty()) {
    attachMesh(impl->device, impl->partScene, partMesh, 0);
    impl->hasPart = true;
    impl->partNormals = triangleNormals(partMesh);
    impl->partBounds = partMesh.bounds();
  }
  rtcCommitScene(impl->partScene);
  if (const auto message = impl->lastError(); !message.empty())
    return fail(ErrorCode::Internal, "virtual camera: building the scene failed: " + message);
  return std::unique_ptr<StructuredLightRenderer>(new StructuredLightRenderer(std::move(impl)));
}

Result<RenderOutput> StructuredLightRenderer::render(const CameraIntrinsics& intrinsics,
                                                     const Pose& worldFromCamera,
                                                     const std::vector<RenderedPart>& parts,
                                                     const RenderSettings& settings,
                                                     std::stop_token stop) const {
  if (!intrinsics.isValid())
    return fail(ErrorCode::InvalidInput,
                "virtual camera: the camera intrinsics are not valid "
                "(width, height, fx and fy must be > 0)");
  if (!parts.empty() && !impl_->hasPart)
    return fail(ErrorCode::InvalidInput, "virtual camera: parts to draw but no part mesh");
  if (parts.size() >= 0xFFFF)
    return fail(ErrorCode::LimitExceeded,
                "virtual camera: at most 65534 parts fit the 16-bit mask");

  Impl& impl = *impl_;
  RTCScene top = rtcNewScene(impl.device);
  rtcSetSceneFlags(top, RTC_SCENE_FLAG_ROBUST);
  if (impl.hasStatic)
    attachInstance(impl.device, top, impl.staticScene, Pose::Identity(), kStaticInstance);
  for (std::size_t k = 0; k < parts.size(); ++k)
    attachInstance(impl.device, top, impl.partScene, parts[k].worldFromModel,
                   static_cast<unsigned>(k + 1));
  rtcCommitScene(top);
  struct SceneGuard {
    RTCScene scene;
    ~SceneGuard() { rtcReleaseScene(scene); }
  } guard{top};
  if (const auto message = impl.lastError(); !message.empty())
    return fail(ErrorCode::Internal,
                "virtual camera: building the frame's scene failed: " + message);

  const std::size_t width = intrinsics.width, height = intrinsics.height;
  const std::size_t pixels = width * height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  RenderOutput out;
  out.cloud.width = width;
  out.cloud.height = height;
  // Every element is written by the row loop below (first touch on the rendering threads).
  out.cloud.points.resize(pixels);
  out.cloud.normals.resize(pixels);
  out.cloud.intensity.resize(pixels);
  out.depth = Image::zeros(width, height, PixelFormat::Depth32F);
  out.gray = Image::zeros(width, height, PixelFormat::Gray8);
  out.mask = Image::zeros(width, height, PixelFormat::Gray16);
  std::unique_ptr<std::int32_t[]> hitPart(new std::int32_t[pixels]);

  const Eigen::Matrix3f rotation = worldFromCamera.linear().cast<float>();
  const Eigen::Vector3f eye = worldFromCamera.translation().cast<float>();
  const Eigen::Vector3f projector =
      (worldFromCamera * Eigen::Vector3d(settings.projectorBaseline, 0, 0)).cast<float>();
  std::vector<Eigen::Matrix3f> partRotations;
  for (const auto& p : parts) partRotations.push_back(p.worldFromModel.linear().cast<float>());
  const float cosGrazing = static_cast<float>(std::cos(settings.grazingAngleLimit));
  const double ambient = std::clamp(settings.ambient, 0.0, 1.0);
  auto cameraRay = [&](std::size_t x, std::size_t y) {
    return Eigen::Vector3f(
        static_cast<float>((static_cast<double>(x) - intrinsics.cx) / intrinsics.fx),
        static_cast<float>((static_cast<double>(y) - intrinsics.cy) / intrinsics.fy), 1.0f);
  };
  auto grayLevel = [](double level) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(level), 0l, 255l));
  };

  std::atomic<bool> aborted{false};
  parallelFor(height, settings.threads, [&](std::size_t y) {
    if (aborted.load(std::memory_order_relaxed)) return;
    if (stop.stop_requested()) {
      aborted = true;
      return;
    }
    RTCIntersectContext context;
    // Incoherent: Embree 3.13.5 never returns from a coherent packet that meets an instance.
    rtcInitIntersectContext(&context);
    RTCRayHit16 primary;
    RTCRay16 shadow;
    alignas(64) int valid[kPacket];  // Embree reads the masks of 16-ray packets as 64-byte words
    alignas(64) int shadowValid[kPacket];
    Eigen::Vector3f normals[kPacket], points[kPacket];
    float cosProjector[kPacket];
    for (std::size_t x0 = 0; x0 < width; x0 += kPacket) {
      const std::size_t lanes = std::min(kPacket, width - x0);
      for (std::size_t i = 0; i < kPacket; ++i) {
        valid[i] = i < lanes ? -1 : 0;
        const Eigen::Vector3f direction = rotation * cameraRay(x0 + std::min(i, lanes - 1), y);
        setRay(primary.ray, i, eye, direction, std::numeric_limits<float>::infinity());
        primary.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        primary.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, top, &context, &primary);

      for (std::size_t i = 0; i < kPacket; ++i) {
        // Every lane holds a well-formed ray, active or not: Embree's SIMD traversal reads all.
        shadowValid[i] = 0;
        setRay(shadow, i, eye, Eigen::Vector3f::UnitZ(), 0.0f);
      }
      for (std::size_t i = 0; i < lanes; ++i) {
        const std::size_t index = y * width + x0 + i;
        hitPart[index] = -1;
        if (primary.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const unsigned instance = primary.hit.instID[0][i];
        Eigen::Vector3f normal;
        if (instance == kStaticInstance) {
          normal = impl.staticNormals[primary.hit.geomID[i]][primary.hit.primID[i]];
        } else {
          const std::size_t k = instance - 1;
          normal = partRotations[k] * impl.partNormals[primary.hit.primID[i]];
          hitPart[index] = static_cast<std::int32_t>(k);
        }
        const Eigen::Vector3f direction(primary.ray.dir_x[i], primary.ray.dir_y[i],
                                        primary.ray.dir_z[i]);
        if (normal.dot(direction) > 0) normal = -normal;  // normals face the camera
        const Eigen::Vector3f point = eye + primary.ray.tfar[i] * direction;
        const Eigen::Vector3f toProjector = projector - point;
        normals[i] = normal;
        points[i] = point;
        cosProjector[i] = normal.dot(toProjector.normalized());
        if (cosProjector[i] <= 0) continue;  // the projector lights the other side
        shadowValid[i] = -1;
        setRay(shadow, i, point + kShadowOffset * normal, toProjector, 1.0f);
      }
      rtcOccluded16(shadowValid, top, &context, &shadow);

      for (std::size_t i = 0; i < lanes; ++i) {
        const std::size_t x = x0 + i, index = y * width + x;
        const auto [noiseDepth, noiseGray] = pixelGaussians(settings.noiseSeed, index);
        out.cloud.points[index].setConstant(nan);
        out.cloud.normals[index].setConstant(nan);
        out.cloud.intensity[index] = 0;
        if (primary.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
          out.gray.data[index] = grayLevel(settings.grayNoise * noiseGray);
          continue;
        }
        const std::int32_t k = hitPart[index];
        if (k >= 0) out.mask.set<std::uint16_t>(x, y, static_cast<std::uint16_t>(parts[k].id + 1));
        // Embree sets tfar to -inf when something blocks the way to the projector.
        const bool lit = shadowValid[i] != 0 && shadow.tfar[i] >= 0;
        const double albedo = k >= 0 ? settings.partAlbedo : settings.staticAlbedo;
        out.gray.data[index] =
            grayLevel(255.0 * albedo * (ambient + (1 - ambient) * (lit ? cosProjector[i] : 0.0f)) +
                      settings.grayNoise * noiseGray);
        // A structured-light sensor measures a point only where the projector's pattern reaches
        // it and the camera does not see the surface at a grazing angle.
        const Eigen::Vector3f direction(primary.ray.dir_x[i], primary.ray.dir_y[i],
                                        primary.ray.dir_z[i]);
        const float cosView = -normals[i].dot(direction.normalized());
        if (!lit || cosView < cosGrazing) continue;
        const double t = primary.ray.tfar[i];  // unit camera z: t is the depth
        const double z = t + settings.noiseCoefficient * t * t * noiseDepth;
        out.cloud.points[index] = static_cast<float>(z) * cameraRay(x, y);
        out.cloud.normals[index] = rotation.transpose() * normals[i];
        out.cloud.intensity[index] = out.gray.data[index] / 255.0f;
        out.depth.set<float>(x, y, static_cast<float>(z));
      }
    }
  });
  if (aborted || stop.stop_requested())
    return fail(ErrorCode::Aborted, "virtual camera: rendering was cancelled");

  out.visiblePixels.assign(parts.size(), 0);
  for (std::size_t i = 0; i < pixels; ++i)
    if (hitPart[i] >= 0) ++out.visiblePixels[static_cast<std::size_t>(hitPart[i])];
  if (!settings.computeFractions || parts.empty()) return out;

  // Alone: the part's prototype scene, intersected with the camera rays mapped into its frame.
  // A pixel where the part is seen first is covered alone too and needs no ray (this also keeps
  // visible pixels from ever exceeding alone pixels through rounding at the silhouette).
  out.alonePixels.assign(parts.size(), 0);
  parallelFor(parts.size(), settings.threads, [&](std::size_t k) {
    if (aborted.load(std::memory_order_relaxed)) return;
    if (stop.stop_requested()) {
      aborted = true;
      return;
    }
    const Pose modelFromCamera = parts[k].worldFromModel.inverse() * worldFromCamera;
    const PixelRect rect = projectBounds(impl.partBounds, modelFromCamera.inverse(), intrinsics);
    const Eigen::Matrix3f rotationInModel = modelFromCamera.linear().cast<float>();
    const Eigen::Vector3f eyeInModel = modelFromCamera.translation().cast<float>();
    const auto self = static_cast<std::int32_t>(k);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit16 rays;
    alignas(64) int valid[kPacket];
    std::size_t covered = 0, visibleInRect = 0;
    for (std::size_t y = rect.y0; y < rect.y1; ++y) {
      for (std::size_t x0 = rect.x0; x0 < rect.x1; x0 += kPacket) {
        const std::size_t lanes = std::min(kPacket, rect.x1 - x0);
        int cast = 0;
        for (std::size_t i = 0; i < kPacket; ++i) {
          const bool visible = i < lanes && hitPart[y * width + x0 + i] == self;
          visibleInRect += visible;
          valid[i] = i < lanes && !visible ? -1 : 0;
          cast += valid[i] != 0;
          setRay(rays.ray, i, eyeInModel,
                 rotationInModel * cameraRay(x0 + std::min(i, lanes - 1), y),
                 std::numeric_limits<float>::infinity());
          rays.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        }
        if (cast > 0) rtcIntersect16(valid, impl.partScene, &context, &rays);
        for (std::size_t i = 0; i < lanes; ++i)
          covered += valid[i] == 0 || rays.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      }
    }
    out.alonePixels[k] = covered + (out.visiblePixels[k] - visibleInRect);
  });
  if (aborted || stop.stop_requested())
    return fail(ErrorCode::Aborted, "virtual camera: rendering was cancelled");
  return out;
}

CameraIntrinsics scaleIntrinsics(const CameraIntrinsics& intrinsics, double scale) {
  CameraIntrinsics out = intrinsics;
  out.width =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(intrinsics.width * scale)));
  out.height =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(intrinsics.height * scale)));
  const double sx = static_cast<double>(out.width) / static_cast<double>(intrinsics.width);
  const double sy = static_cast<double>(out.height) / static_cast<double>(intrinsics.height);
  out.fx = intrinsics.fx * sx;
  out.fy = intrinsics.fy * sy;
  out.cx = (intrinsics.cx + 0.5) * sx - 0.5;
  out.cy = (intrinsics.cy + 0.5) * sy - 0.5;
  return out;
}

}  // namespace pdk::capture_virtual
