#pragma once
// The parameters every planner that follows straight TCP lines and samples its trajectory
// shares, declared once so that their names, units, ranges and defaults agree between plugins.

#include <chrono>
#include <stop_token>

#include "engine/motion/linear_motion.hpp"
#include "engine/params/schema.hpp"

namespace pdk::motion {

/// linear_step (mm), linear_angle_step (deg), max_joint_jump (deg) and sample_period (ms).
params::Schema motionParameters();

/// The straight-line options from parameters validated against motionParameters().
LinearOptions linearOptionsFrom(const params::Json& values);

/// The trajectory's sample period in seconds from the same parameters.
double samplePeriodFrom(const params::Json& values);

/// What a planner asks between steps: Aborted when `stop` is requested, PlanningFailed naming the
/// `budget` and the planner's `advice` once `deadline` has passed, success otherwise.
Status withinPlanningBudget(const std::stop_token& stop,
                            std::chrono::steady_clock::time_point deadline,
                            std::chrono::milliseconds budget, const char* advice);

}  // namespace pdk::motion
