#pragma once
// Frames of parts placed at chosen poses in the demo cell's bin (no physics), ray-traced by
// VirtualCapture's renderer with its sensor model: for scenes a random pile rarely gives, such as
// one part lying flat on the floor, upside down, or a part of another shape.

#include <filesystem>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/cell/cell.hpp"
#include "engine/core/frame.hpp"
#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"

namespace pdk::plugins::localization_ppf::test {

/// Renders `parts` (world poses of `cell`'s part, whose mesh is `mesh`) in `cell`'s bin from its
/// camera at full resolution, with depth noise sigma = noise x z^2 (VirtualCapture's default
/// 2e-4 /m); ground truth holds the poses.
inline Frame renderPlaced(const cell::Cell& cell, const std::filesystem::path& mesh,
                          const std::vector<Pose>& parts, double noise = 2e-4,
                          std::uint64_t noiseSeed = 11) {
  namespace cv = capture_virtual;
  auto part = cv::loadMesh(mesh, cell.part.meshScale, "part");
  EXPECT_TRUE(part.has_value()) << (part ? "" : part.error().describe());
  if (!part) return {};
  auto renderer = cv::StructuredLightRenderer::create(*part, {cv::binMesh(cell.bin)});
  EXPECT_TRUE(renderer.has_value());
  if (!renderer) return {};
  Frame frame;
  frame.intrinsics = cell.camera.intrinsics;
  frame.worldFromCamera = cell.camera.worldFromCamera;
  std::vector<cv::RenderedPart> drawn;
  for (std::size_t i = 0; i < parts.size(); ++i)
    drawn.push_back({static_cast<std::int64_t>(i), parts[i]});
  cv::RenderSettings settings;
  settings.noiseCoefficient = noise;
  settings.noiseSeed = noiseSeed;
  settings.computeFractions = false;
  auto out = (*renderer)->render(frame.intrinsics, frame.worldFromCamera, drawn, settings, {});
  EXPECT_TRUE(out.has_value());
  if (!out) return {};
  frame.cloud = std::move(out->cloud);
  frame.depth = std::move(out->depth);
  frame.gray = std::move(out->gray);
  GroundTruth truth;
  for (const auto& p : drawn) {
    ObjectPose o;
    o.id = p.id;
    o.pose = p.worldFromModel;
    o.visibleFraction = 1.0;
    truth.objects.push_back(o);
  }
  frame.groundTruth = std::move(truth);
  return frame;
}

/// A world pose on the bin floor: (x, y) in the bin frame, turned by `yaw` about the vertical,
/// the model frame's origin `height` above the floor, flipped upside down (a half turn about the
/// model's x axis) when `upsideDown`.
inline Pose onFloor(const cell::Cell& cell, double x, double y, double yaw, double height,
                    bool upsideDown = false) {
  Pose p = cell.bin.pose * Eigen::Translation3d(x, y, height) *
           Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  if (upsideDown) p = p * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  return p;
}

}  // namespace pdk::plugins::localization_ppf::test
