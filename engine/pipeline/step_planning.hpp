#pragma once
// Planning the action steps of one cycle for a chosen grasp: the goal of each step and its
// trajectory. The runner and pipeline scripts (the Python module's ScriptCell) share it.

#include <memory>
#include <stop_token>
#include <variant>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/joint.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/services/path_planning.hpp"

namespace pdk::pipeline {

/// Where `step` moves the TCP or the joints for `grasp` in `cell`: home and drop joints, the
/// grasp, the pre-pick pose (backed off along the approach), the above-pick pose (pre-pick raised
/// to `cycle.binClearance` above the bin's rim).
std::variant<std::vector<double>, Pose> stepGoal(const ActionStep& step, const Grasp& grasp,
                                                 const cell::Cell& cell,
                                                 const CycleSettings& cycle);

/// One planned step: the step and the trajectory that reaches its goal.
struct PlannedStep {
  const ActionStep* step = nullptr;
  std::shared_ptr<const JointTrajectory> trajectory;
};

/// Plans every step of `steps` for `grasp` from `start` before anything moves: each from where
/// the last ends, the part attached after a grip (and the scene cloud, world frame, left out
/// while it is carried), the planning budget of `cycle`. The first step that cannot be planned
/// fails the whole sequence, its error naming the step. `planSeconds` grows by the time spent.
Result<std::vector<PlannedStep>> planSteps(PathPlanning& planner,
                                           const std::vector<ActionStep>& steps,
                                           const Grasp& grasp, const std::vector<double>& start,
                                           const cell::Cell& cell, const CycleSettings& cycle,
                                           const PointCloud* sceneCloud, std::stop_token stop,
                                           double& planSeconds);

}  // namespace pdk::pipeline
