#pragma once
// VirtualCapture: a simulated structured-light sensor over a bin of randomly piled parts.
// Physics (Bullet) piles and re-settles the parts, a ray tracer (Embree) renders what the sensor
// measures, with projector shadows, grazing-angle dropouts and depth noise, plus ground truth.

#include <cstdint>
#include <memory>
#include <mutex>
#include <random>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"
#include "plugins/capture_virtual/virtual_capture_settings.hpp"
#include "plugins/capture_virtual/virtual_pile.hpp"

namespace pdk::capture_virtual {

/// One virtual camera, registered as both a Capture3D and a Capture2D implementation.
class VirtualCapture final : public Capture3D, public Capture2D {
 public:
  VirtualCapture();
  ~VirtualCapture() override;

  static params::Schema schema();

  /// Reads the parameters and the cell (camera, bin, part and environment meshes).
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  /// Builds the collision model, the renderer and the pile (fills and settles the bin).
  Status connect(std::stop_token stop) override;
  void disconnect() override;
  /// Re-settles the pile if it changed, then renders cloud, depth, grey image and ground truth.
  Result<Frame> capture3D(std::stop_token stop) override;
  /// As capture3D, but the frame carries only the grey image (and ground truth).
  Result<Frame> capture2D(std::stop_token stop) override;

  /// The pile after connect() (null before); for tests and tools.
  const VirtualPile* pile() const { return pile_.get(); }

 private:
  Result<Frame> capture(bool withDepth, std::stop_token stop);
  Result<Frame> captureLocked(bool withDepth, std::stop_token stop);

  std::mutex mutex_;
  VirtualCaptureSettings settings_;
  bool configured_ = false;
  bool connected_ = false;
  std::uint64_t seed_ = 1;
  cell::Camera camera_;
  cell::Bin bin_;
  double partMassKg_ = 0.2;
  TriangleMesh partMesh_;
  std::vector<TriangleMesh> staticMeshes_;  ///< world frame: the bin, then the environment
  std::shared_ptr<sim::SimulatedCell> simulation_;
  std::function<void(LogLevel, const std::string&)> log_;
  std::unique_ptr<StructuredLightRenderer> renderer_;
  std::unique_ptr<VirtualPile> pile_;
  std::mt19937_64 faultRng_;
  std::uint64_t sequence_ = 0;
  double clock_ = 0;
};

}  // namespace pdk::capture_virtual
