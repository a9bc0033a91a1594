// Example plugin: a Grasping service that picks parts straight from above.
//
// For every localized part whose +Z axis is within `max_tilt` of world up, it proposes a grasp
// with the TCP above the part origin, pointing down, rotated about the vertical so the gripper
// jaws line up with the part's X axis. Grasps are ordered by localization score or by height.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/json_io.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/plugin_api.hpp"
#include "engine/services/grasping.hpp"

namespace {

using namespace pdk;

class TopDownGrasping : public Grasping {
 public:
  static params::Schema schema() {
    using namespace params;
    return {
        real("approach_distance")
            .withUnit("mm")
            .range(0, 500)
            .defaults(80.0)
            .withDoc("Pre-pick offset along the approach axis."),
        real("grip_height")
            .withUnit("mm")
            .range(-100, 100)
            .defaults(0.0)
            .withDoc("TCP height above the part origin when gripping."),
        real("max_tilt")
            .withUnit("deg")
            .range(0, 90)
            .defaults(30.0)
            .withDoc("Parts tilted more than this from upright are not grasped."),
        choice("order", {"score", "height"})
            .defaults("score")
            .withDoc("score: best localization first; height: topmost part first."),
        integer("max_grasps").range(1, 100).defaults(5),
    };
  }

  Status configure(const nlohmann::json& params, const ServiceContext&) override {
    json_io::Reader in(params, "ExampleTopDownGrasping");
    approach_ = in.optional("approach_distance").number(80.0) * 1e-3;
    gripHeight_ = in.optional("grip_height").number(0.0) * 1e-3;
    maxTilt_ = in.optional("max_tilt").number(30.0) * std::numbers::pi / 180.0;
    const std::string order = in.optional("order").string("score");
    maxGrasps_ = in.optional("max_grasps").integer(5);
    if (auto status = in.status(); !status)
      return fail(ErrorCode::InvalidParameter, status.error().message);
    if (order != "score" && order != "height")
      return fail(ErrorCode::InvalidParameter,
                  "ExampleTopDownGrasping.order: '" + order + "' is not one of: score, height");
    byHeight_ = order == "height";
    return {};
  }

  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request,
                                           std::stop_token stop) override {
    std::vector<ObjectPose> parts;
    for (const auto& part : request.objects) {
      if (stop.stop_requested())
        return fail(ErrorCode::Aborted, "ExampleTopDownGrasping: cancelled");
      if (request.avoidObjectIds.contains(part.id)) continue;
      const Eigen::Vector3d up = part.pose.linear().col(2);
      if (std::acos(std::clamp(up.z(), -1.0, 1.0)) > maxTilt_) continue;
      parts.push_back(part);
    }
    std::stable_sort(parts.begin(), parts.end(), [this](const ObjectPose& a, const ObjectPose& b) {
      return byHeight_ ? a.pose.translation().z() > b.pose.translation().z() : a.score > b.score;
    });

    std::vector<Grasp> grasps;
    for (const auto& part : parts) {
      if (static_cast<int>(grasps.size()) >= maxGrasps_) break;
      // Jaw direction: the part's X axis projected on the horizontal plane.
      const Eigen::Vector3d x = part.pose.linear().col(0);
      const double yaw = std::atan2(x.y(), x.x());
      Grasp grasp;
      grasp.objectId = part.id;
      grasp.graspPointIndex = 0;
      grasp.tcpPose = Pose::Identity();
      grasp.tcpPose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
      grasp.tcpPose.translation() = part.pose.translation() + Eigen::Vector3d(0, 0, gripHeight_);
      grasp.partInTcp = grasp.tcpPose.inverse() * part.pose;
      grasp.approachDistance = approach_;
      grasp.score = part.score;
      grasps.push_back(grasp);
    }
    return grasps;
  }

 private:
  double approach_ = 0.08;
  double gripHeight_ = 0;
  double maxTilt_ = std::numbers::pi / 6;
  bool byHeight_ = false;
  int maxGrasps_ = 5;
};

}  // namespace

PDK_REGISTER_PLUGIN(example_top_down_grasping, "1.0.0", registrar) {
  registrar.add<pdk::Grasping, TopDownGrasping>("ExampleTopDownGrasping",
                                                "Straight-down grasps on upright parts");
}
