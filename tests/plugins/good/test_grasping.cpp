#include "tests/plugins/good/test_grasping.hpp"

#include <algorithm>
#include <numbers>

#include "engine/core/json_io.hpp"

namespace pdk::test_plugins {

params::Schema TestGrasping::schema() {
  using namespace params;
  return {
      real("standoff")
          .withUnit("mm")
          .range(0, 500)
          .defaults(0.0)
          .withDoc("Height of the TCP above the part origin."),
      real("approach_distance")
          .withUnit("mm")
          .range(0, 1000)
          .defaults(100.0)
          .withDoc("Pre-pick offset along the approach axis."),
      integer("max_grasps").range(1, 1000).defaults(10).withDoc("Grasps returned at most."),
  };
}

Status TestGrasping::configure(const nlohmann::json& params, const ServiceContext&) {
  json_io::Reader in(params, "TestGrasping");
  standoff_ = in.optional("standoff").number(0.0) * 1e-3;
  approach_ = in.optional("approach_distance").number(100.0) * 1e-3;
  maxGrasps_ = in.optional("max_grasps").integer(10);
  if (auto status = in.status(); !status)
    return fail(ErrorCode::InvalidParameter, status.error().message);
  if (maxGrasps_ < 1)
    return fail(ErrorCode::InvalidParameter, "TestGrasping.max_grasps: must be at least 1");
  return {};
}

Result<std::vector<Grasp>> TestGrasping::computeGrasps(const GraspRequest& request,
                                                       std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "TestGrasping: cancelled");
  std::vector<ObjectPose> parts;
  for (const auto& part : request.objects)
    if (!request.avoidObjectIds.contains(part.id)) parts.push_back(part);
  std::stable_sort(parts.begin(), parts.end(),
                   [](const ObjectPose& a, const ObjectPose& b) { return a.score > b.score; });

  // TCP +Z along world -Z: half a turn about X.
  const Eigen::Matrix3d down =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<Grasp> grasps;
  for (const auto& part : parts) {
    if (static_cast<int>(grasps.size()) >= maxGrasps_) break;
    Grasp grasp;
    grasp.objectId = part.id;
    grasp.graspPointIndex = 0;
    grasp.tcpPose = Pose::Identity();
    grasp.tcpPose.linear() = down;
    grasp.tcpPose.translation() = part.pose.translation() + Eigen::Vector3d(0, 0, standoff_);
    grasp.partInTcp = grasp.tcpPose.inverse() * part.pose;
    grasp.approachDistance = approach_;
    grasp.score = part.score;
    grasps.push_back(grasp);
  }
  return grasps;
}

}  // namespace pdk::test_plugins
