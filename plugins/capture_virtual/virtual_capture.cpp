#include "plugins/capture_virtual/virtual_capture.hpp"

#include <cstdio>
#include <exception>

#include "engine/core/guarded.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/part_collision_model.hpp"
#include "plugins/capture_virtual/pixel_noise.hpp"

namespace pdk::capture_virtual {
namespace {

const std::string kServiceName = "VirtualCapture";

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

}  // namespace

VirtualCapture::VirtualCapture() = default;
VirtualCapture::~VirtualCapture() = default;

params::Schema VirtualCapture::schema() { return virtualCaptureSchema(); }

Status VirtualCapture::configure(const nlohmann::json& params, const ServiceContext& context) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<void>(kServiceName, "configure", [&]() -> Status {
    if (connected_)
      return fail(ErrorCode::InvalidInput, "VirtualCapture: disconnect before configuring again");
    configured_ = false;
    auto parsed = parseVirtualCaptureSettings(params);
    if (!parsed) return std::unexpected(parsed.error());
    if (context.cell == nullptr)
      return fail(ErrorCode::InvalidInput,
                  "VirtualCapture needs a cell (camera, bin and part); none was given");
    const cell::Cell& cell = *context.cell;
    if (auto status = checkBin(cell.bin); !status) return status;
    if (!cell.camera.intrinsics.isValid())
      return fail(ErrorCode::InvalidInput,
                  "VirtualCapture: the cell's camera.intrinsics are not valid (width, height, fx "
                  "and fy must be > 0)");
    if (cell.part.mesh.empty())
      return fail(ErrorCode::InvalidInput,
                  "VirtualCapture: the cell's part has no mesh (part.mesh); the camera needs the "
                  "part's CAD model to pile and render it");

    auto part = loadMesh(context.resolve(cell.part.mesh), cell.part.meshScale, "cell.part.mesh");
    if (!part) return std::unexpected(part.error());
    std::vector<TriangleMesh> statics{binMesh(cell.bin)};
    for (std::size_t i = 0; i < cell.environment.size(); ++i) {
      const auto& placement = cell.environment[i];
      auto mesh = loadMesh(context.resolve(placement.mesh), placement.scale,
                           "cell.environment[" + std::to_string(i) + "].mesh");
      if (!mesh) return std::unexpected(mesh.error());
      statics.push_back(mesh->transformed(placement.pose));
    }

    settings_ = *parsed;
    seed_ = settings_.seed != 0 ? static_cast<std::uint64_t>(settings_.seed) : context.seed;
    camera_ = cell.camera;
    bin_ = cell.bin;
    partMassKg_ = cell.part.massKg;
    partMesh_ = std::move(*part);
    staticMeshes_ = std::move(statics);
    simulation_ = context.simulation;
    log_ = context.log;
    configured_ = true;
    return {};
  });
}

Status VirtualCapture::connect(std::stop_token stop) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<void>(kServiceName, "connect", [&]() -> Status {
    if (!configured_)
      return fail(ErrorCode::NotConnected,
                  "VirtualCapture: configure() must come before connect()");
    if (connected_) return {};
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "VirtualCapture: connect cancelled");

    auto model = buildCollisionModel(partMesh_, partMassKg_, settings_.collisionShape,
                                     settings_.collisionVoxelSize);
    if (!model) return std::unexpected(model.error());
    auto renderer =
        StructuredLightRenderer::create(partMesh_, staticMeshes_, settings_.renderThreads);
    if (!renderer) return std::unexpected(renderer.error());

    PileSettings pile;
    pile.drop = settings_.drop;
    pile.physics = settings_.physics;
    pile.seed = mix64(seed_);
    pile.refillWhenEmpty = settings_.refillWhenEmpty;
    std::vector<TriangleMesh> environment(staticMeshes_.begin() + 1, staticMeshes_.end());
    auto newPile = std::make_unique<VirtualPile>(bin_, *model, environment, pile, simulation_);
    if (auto status = newPile->initialize(stop); !status) return status;

    const auto& fill = newPile->lastFill();
    if (log_ && fill.batches > 0)
      log_(fill.atRest ? LogLevel::Info : LogLevel::Warning,
           "VirtualCapture: dropped " + std::to_string(settings_.drop.count) + " parts in " +
               std::to_string(fill.batches) + " batches, " + seconds(fill.simulatedSeconds) +
               " simulated" + (fill.atRest ? ", at rest" : ", not fully at rest") +
               (fill.outside > 0 ? ", " + std::to_string(fill.outside) + " outside the bin" : ""));
    renderer_ = std::move(*renderer);
    pile_ = std::move(newPile);
    faultRng_.seed(mix64(seed_ ^ 0x5EEDFA17ull));
    sequence_ = 0;
    clock_ = 0;
    connected_ = true;
    return {};
  });
}

void VirtualCapture::disconnect() {
  std::lock_guard lock(mutex_);
  connected_ = false;
  pile_.reset();
  renderer_.reset();
}

Result<Frame> VirtualCapture::capture3D(std::stop_token stop) { return capture(true, stop); }

Result<Frame> VirtualCapture::capture2D(std::stop_token stop) { return capture(false, stop); }

Result<Frame> VirtualCapture::capture(bool withDepth, std::stop_token stop) {
  std::lock_guard lock(mutex_);
  return pdk::guarded<Frame>(kServiceName, "capture", [&] { return captureLocked(withDepth, stop); });
}

Result<Frame> VirtualCapture::captureLocked(bool withDepth, std::stop_token stop) {
  const char* call = withDepth ? "capture3D()" : "capture2D()";
  if (!connected_)
    return fail(ErrorCode::NotConnected, std::string("VirtualCapture: ") + call +
                                             " before connect(); connect the camera first");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "VirtualCapture: capture cancelled");
  if (settings_.timeoutRate > 0 && uniform01(faultRng_) < settings_.timeoutRate)
    return fail(ErrorCode::Timeout,
                "virtual camera did not deliver a frame within " +
                    seconds(settings_.triggerTimeoutSeconds) +
                    " (fault injected by timeout_rate = " + std::to_string(settings_.timeoutRate) +
                    "); check the trigger and the link, or lower timeout_rate");

  auto view = pile_->update(stop);
  if (!view) return std::unexpected(view.error());
  std::vector<RenderedPart> parts = view->inBin;
  parts.insert(parts.end(), view->attached.begin(), view->attached.end());

  RenderSettings render;
  render.projectorBaseline = settings_.projectorBaseline.value_or(camera_.projectorBaseline);
  render.noiseCoefficient = settings_.noiseCoefficient;
  render.grazingAngleLimit = settings_.grazingAngleLimit;
  render.ambient = settings_.ambient;
  render.grayNoise = settings_.grayNoise;
  render.threads = settings_.renderThreads;
  render.noiseSeed = mix64(seed_ ^ mix64(sequence_ + 1));
  const CameraIntrinsics intrinsics =
      scaleIntrinsics(camera_.intrinsics, settings_.resolutionScale);
  auto out = renderer_->render(intrinsics, camera_.worldFromCamera, parts, render, stop);
  if (!out) return std::unexpected(out.error());

  Frame frame;
  frame.sequence = ++sequence_;
  if (simulation_) {
    frame.timestamp = simulation_->now();
  } else {
    clock_ += settings_.acquisitionSeconds;
    frame.timestamp = clock_;
  }
  frame.acquisitionSeconds = settings_.acquisitionSeconds;
  frame.intrinsics = intrinsics;
  frame.worldFromCamera = camera_.worldFromCamera;
  frame.source = "VirtualCapture";
  frame.gray = std::move(out->gray);
  if (withDepth) {
    frame.cloud = std::move(out->cloud);
    frame.depth = std::move(out->depth);
  }
  GroundTruth truth;
  truth.instanceMask = std::move(out->mask);
  // Visible fraction: pixels where the part is the first surface the camera ray meets, over the
  // pixels its silhouette covers when it is alone in front of the camera (same camera, nothing
  // else in the scene). Occlusion only: projector shadows and dropouts do not lower it.
  for (std::size_t k = 0; k < view->inBin.size(); ++k) {
    ObjectPose object;
    object.id = view->inBin[k].id;
    object.pose = view->inBin[k].worldFromModel;
    object.score = 1.0;
    const auto alone = out->alonePixels[k];
    object.visibleFraction =
        alone > 0 ? static_cast<double>(out->visiblePixels[k]) / static_cast<double>(alone) : 0.0;
    truth.objects.push_back(object);
  }
  frame.groundTruth = std::move(truth);
  return frame;
}

}  // namespace pdk::capture_virtual
