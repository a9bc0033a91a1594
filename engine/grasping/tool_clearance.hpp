#pragma once
// Does the tool, approaching a grasp, stay clear of the bin walls and of other parts?

#include <optional>
#include <string>

#include "engine/cell/cell.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk::grasping {

/// The tool as the clearance check sees it: a cylinder along the TCP's -Z axis.
struct ToolCylinder {
  double radius = 0.02;  ///< m
  double length = 0.2;   ///< m, from the TCP back to the flange
};

/// Why a grasp collides, or nothing when it is clear.
struct ClearanceResult {
  std::optional<std::string> collision;
  bool clear() const { return !collision.has_value(); }
};

/// Checks the tool cylinder along the whole approach (pre-pick to pick, every `step` m)
/// against the bin's walls and floor, padded by `padding` m.
ClearanceResult checkBinClearance(const cell::Bin& bin, const ToolCylinder& tool, const Pose& tcp,
                                  double approachDistance, double padding, double step = 0.005);

/// Counts scene points (world frame) inside the tool cylinder along the approach, ignoring the
/// first `contactDepth` m above the TCP where the tool touches the part it picks.
std::size_t countPointsInToolPath(const PointCloud& worldCloud, const ToolCylinder& tool,
                                  const Pose& tcp, double approachDistance, double contactDepth);

}  // namespace pdk::grasping
