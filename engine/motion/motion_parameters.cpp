#include "engine/motion/motion_parameters.hpp"

#include <numbers>

#include "engine/core/text.hpp"

namespace pdk::motion {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

params::Schema motionParameters() {
  using namespace params;
  return {
      real("linear_step")
          .withLabel("Linear step")
          .withUnit("mm")
          .range(0.01, 100)
          .defaults(5.0)
          .withDoc("TCP distance between inverse-kinematics solutions along a linear motion."),
      real("linear_angle_step")
          .withLabel("Linear angle step")
          .withUnit("deg")
          .range(0.01, 45)
          .defaults(2.0)
          .withDoc("TCP rotation between solutions along a linear motion."),
      real("max_joint_jump")
          .withLabel("Largest joint jump")
          .withUnit("deg")
          .range(0.1, 180)
          .defaults(10.0)
          .withDoc("A joint moving more than this in one linear step means a singularity or a "
                   "change of IK branch: the motion is refused."),
      real("sample_period")
          .withLabel("Sample period")
          .withUnit("ms")
          .range(1, 1000)
          .defaults(10.0)
          .withDoc("Time between the points of the output trajectory."),
  };
}

LinearOptions linearOptionsFrom(const params::Json& values) {
  LinearOptions options;
  options.step = values.at("linear_step").get<double>() * 1e-3;
  options.angleStep = values.at("linear_angle_step").get<double>() * kDeg;
  options.maxJointJump = values.at("max_joint_jump").get<double>() * kDeg;
  return options;
}

double samplePeriodFrom(const params::Json& values) {
  return values.at("sample_period").get<double>() * 1e-3;
}

Status withinPlanningBudget(const std::stop_token& stop,
                            std::chrono::steady_clock::time_point deadline,
                            std::chrono::milliseconds budget, const char* advice) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "planning cancelled");
  if (std::chrono::steady_clock::now() > deadline)
    return fail(ErrorCode::PlanningFailed,
                formatText("planning time-out after %lld ms%s", static_cast<long long>(budget.count()),
                           advice));
  return {};
}

}  // namespace pdk::motion
