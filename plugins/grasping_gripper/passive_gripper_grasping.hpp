#pragma once
// PassiveGripperGrasping: grasps for a vacuum cup or a magnet. The contact face must rest on the
// part's surface (its CAD model) over enough of its area, with a closed rim for a vacuum seal;
// the cup and the tool body behind it must stay clear of the bin and of neighbouring parts along
// the approach; pick and pre-pick must be reachable.

#include "plugins/grasping_gripper/gripper_grasping.hpp"

namespace pdk::plugins::gripper {

class PassiveGripperGrasping : public GripperGrasping {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;

 protected:
  ToolFit fitTool(const Pose& partFromTcp, int pointIndex) const override;
  /// The face's seal angle: the tilt at which its rim leaves a flat surface by most of the
  /// surface tolerance.
  double maxToolTilt() const override;

 private:
  bool vacuum_ = true;
  double cupRadius_ = 0.015;
  double cupHeight_ = 0.02;
  double bodyRadius_ = 0.015;
  double minContactFraction_ = 0.9;
  double minContactArea_ = 0;
  double surfaceTolerance_ = 0.002;
  double contactDepth_ = 0.003;
};

}  // namespace pdk::plugins::gripper
