#pragma once
// ActiveGripperGrasping: grasps for a parallel-jaw gripper closing along the TCP's x axis. The
// part's width between the fingers (from its CAD model) plus the clearance on both sides must
// fit the jaw's opening, the palm must not sit on the part, and the open fingers and the palm
// must stay clear of the bin and of neighbouring parts along the approach; pick and pre-pick
// must be reachable.

#include "plugins/grasping_gripper/gripper_grasping.hpp"

namespace pdk::plugins::gripper {

class ActiveGripperGrasping : public GripperGrasping {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;

 protected:
  ToolFit fitTool(const Pose& partFromTcp, int pointIndex) const override;

 private:
  double maxOpening_ = 0.08;
  double minWidth_ = 0.002;
  double clearance_ = 0.005;
  double fingerThickness_ = 0.01;
  double fingerWidth_ = 0.02;
  double fingerLength_ = 0.05;
  double palmRadius_ = 0.04;
};

}  // namespace pdk::plugins::gripper
