#pragma once
// TestCapture: a synthetic 3D sensor that sees a flat (or tilted) grid of points.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"

namespace pdk::test_plugins {

/// Produces a grid of width x height points, `spacing` apart, centred on `offset` in the camera
/// frame; "ramp" tilts the grid so depth grows along +X. Listed holes become NaN points.
class TestCapture : public Capture3D {
 public:
  /// Every parameter type the schema language has, so the loader and the GUIs can be tested.
  static params::Schema schema();

  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Status connect(std::stop_token stop) override;
  void disconnect() override { connected_ = false; }
  Result<Frame> capture3D(std::stop_token stop) override;

 private:
  bool organized_ = true;
  int width_ = 0;
  int height_ = 0;
  double spacing_ = 0;  // metres
  std::string label_;
  bool ramp_ = false;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  Pose worldFromCamera_ = Pose::Identity();
  std::vector<std::int64_t> holes_;
  double acquisitionSeconds_ = 0;
  bool configured_ = false;
  bool connected_ = false;
  std::uint64_t sequence_ = 0;
  double clock_ = 0;
};

}  // namespace pdk::test_plugins
