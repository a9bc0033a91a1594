#pragma once
// The demo cell and scenes of it rendered by VirtualCapture, shared by the localizer tests.

#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/capture_virtual/virtual_capture.hpp"

namespace pdk::plugins::localization_ppf::test {

inline const std::filesystem::path kDemo =
    std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo";

inline const cell::Cell& demoCell() {
  static const cell::Cell cell = [] {
    std::ifstream in(kDemo / "cell.json");
    return cell::cellFromJson(nlohmann::json::parse(in)).value();
  }();
  return cell;
}

inline ServiceContext demoContext() {
  ServiceContext context;
  context.cell = &demoCell();
  context.dataDir = kDemo;
  return context;
}

/// A frame of `parts` parts from VirtualCapture, exact depth (no sensor noise) unless `noise`.
inline Frame render(int parts, std::int64_t seed, double noise = 0.0) {
  capture_virtual::VirtualCapture camera;
  ServiceContext context = demoContext();
  context.simulation = std::make_shared<sim::SimulatedCell>();
  context.seed = static_cast<std::uint64_t>(seed);
  const auto params = params::withDefaults(
      capture_virtual::VirtualCapture::schema(),
      {{"part_count", parts}, {"seed", seed}, {"noise_coefficient", noise}, {"render_threads", 2}});
  EXPECT_TRUE(camera.configure(params, context));
  EXPECT_TRUE(camera.connect({}));
  auto frame = camera.capture3D({});
  EXPECT_TRUE(frame.has_value()) << (frame ? "" : frame.error().describe());
  return frame ? std::move(*frame) : Frame{};
}

/// Position (m) and rotation (rad) error over the demo part's 2-fold symmetry about model z.
inline std::pair<double, double> poseError(const Pose& found, const Pose& truth) {
  const auto symmetries = localization_common::symmetryTransforms(demoCell().part.symmetry);
  const auto [angle, dist] = localization_common::symmetricPoseDistance(found, truth, symmetries);
  return {dist, angle};
}

}  // namespace pdk::plugins::localization_ppf::test
