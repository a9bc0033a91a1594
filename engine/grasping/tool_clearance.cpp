#include "engine/grasping/tool_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace pdk::grasping {

namespace {

/// Which wall (if any) a sphere of radius r at p (bin frame) touches.
std::optional<std::string> wallHit(const cell::Bin& bin, const Eigen::Vector3d& p, double r) {
  const Eigen::Vector3d half = bin.innerSize / 2.0;
  const double wallTop = bin.innerSize.z();
  if (p.z() - r < 0.0) return "bin floor";
  if (p.z() - r > wallTop) return std::nullopt;  // above the walls: nothing to hit
  // Inside the walls' height: the sphere must stay within the inner footprint.
  if (p.x() + r > half.x()) return "bin wall +x";
  if (p.x() - r < -half.x()) return "bin wall -x";
  if (p.y() + r > half.y()) return "bin wall +y";
  if (p.y() - r < -half.y()) return "bin wall -y";
  return std::nullopt;
}

}  // namespace

ClearanceResult checkBinClearance(const cell::Bin& bin, const ToolCylinder& tool, const Pose& tcp,
                                  double approachDistance, double padding, double step) {
  const Pose binFromWorld = bin.pose.inverse();
  const Eigen::Vector3d axis = tcp.linear().col(2);  // approach direction
  const double r = tool.radius + padding;
  // Sweep the TCP back along the approach and sample the tool axis at each position. The tool
  // tip (TCP) is lifted by r so the sphere at the tip does not count the part surface itself.
  for (double s = 0.0; s <= approachDistance + 1e-9; s += step) {
    const Eigen::Vector3d tip = tcp.translation() - axis * s;
    for (double t = r; t <= tool.length + 1e-9; t += step) {
      const Eigen::Vector3d p = binFromWorld * (tip - axis * t);
      if (auto wall = wallHit(bin, p, r))
        return {"the tool hits the " + *wall + " " +
                std::to_string(static_cast<int>(std::round(s * 1000))) +
                " mm before the pick pose"};
    }
  }
  return {};
}

std::size_t countPointsInToolPath(const PointCloud& worldCloud, const ToolCylinder& tool,
                                  const Pose& tcp, double approachDistance, double contactDepth) {
  const Eigen::Vector3f origin = tcp.translation().cast<float>();
  const Eigen::Vector3f axis = tcp.linear().col(2).cast<float>();
  const float r2 = static_cast<float>(tool.radius * tool.radius);
  const float start = static_cast<float>(contactDepth);
  const float end = static_cast<float>(approachDistance + tool.length);
  std::size_t count = 0;
  for (const auto& p : worldCloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f d = p - origin;
    const float along = -d.dot(axis);  // distance back from the TCP along the tool
    if (along < start || along > end) continue;
    if ((d + axis * along).squaredNorm() <= r2) ++count;
  }
  return count;
}

}  // namespace pdk::grasping
