#include "engine/motion/linear_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/text.hpp"

namespace pdk::motion {

Result<std::vector<std::vector<double>>> linearJointPath(
    const robot::RobotModel& robot, const std::vector<double>& start, const Pose& goal,
    const LinearOptions& options, const std::function<Status()>& keepGoing) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto from = robot.tcpPose(start);
  if (!from) return std::unexpected(from.error());
  const double distance = (goal.translation() - from->translation()).norm();
  const double angle = rotationAngleBetween(*from, goal);
  const int steps = std::max({1, static_cast<int>(std::ceil(distance / options.step)),
                              static_cast<int>(std::ceil(angle / options.angleStep))});
  const Eigen::Quaterniond q0(from->linear()), q1(goal.linear());
  robot::IkOptions continuous;
  continuous.randomRestarts = 0;  // a restart would land on another branch: that is a jump
  std::vector<std::vector<double>> path{start};
  for (int k = 1; k <= steps; ++k) {
    if (auto going = keepGoing(); !going) return std::unexpected(going.error());
    const double s = static_cast<double>(k) / steps;
    Pose pose = Pose::Identity();
    pose.linear() = q0.slerp(s, q1).toRotationMatrix();
    pose.translation() = from->translation() + s * (goal.translation() - from->translation());
    auto q = robot.inverseKinematics(pose, path.back(), continuous);
    if (!q)
      return fail(ErrorCode::PlanningFailed,
                  formatText("linear motion has no inverse-kinematics solution next to the previous "
                             "step at s=%.2f: the line leaves the robot's reach or runs into a "
                             "singularity; plan a free motion instead",
                             s));
    std::size_t joint = 0;
    double jump = 0;
    for (std::size_t i = 0; i < q->size(); ++i)
      if (std::abs((*q)[i] - path.back()[i]) > jump) {
        jump = std::abs((*q)[i] - path.back()[i]);
        joint = i;
      }
    if (jump > options.maxJointJump)
      return fail(ErrorCode::PlanningFailed,
                  formatText("linear motion crosses a singularity or IK branch at s=%.2f: joint '%s' "
                             "jumps %.1f deg in one %.1f mm step",
                             s, robot.jointNames()[joint].c_str(), jump / kDeg,
                             distance / steps * 1e3));
    path.push_back(std::move(*q));
  }
  return path;
}

}  // namespace pdk::motion
