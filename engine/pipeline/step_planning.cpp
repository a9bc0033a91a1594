#include "engine/pipeline/step_planning.hpp"

#include <algorithm>
#include <chrono>

namespace pdk::pipeline {

namespace {

Pose prePickPose(const Grasp& grasp) {
  return grasp.tcpPose * Eigen::Translation3d(0, 0, -grasp.approachDistance);
}

/// The pre-pick pose raised along the bin's vertical until the TCP is `clearance` above the rim.
Pose abovePickPose(const Grasp& grasp, const cell::Bin& bin, double clearance) {
  Pose pose = prePickPose(grasp);
  Eigen::Vector3d inBin = bin.pose.inverse() * pose.translation();
  inBin.z() = std::max(inBin.z(), bin.innerSize.z() + clearance);
  pose.translation() = bin.pose * inBin;
  return pose;
}

}  // namespace

std::variant<std::vector<double>, Pose> stepGoal(const ActionStep& step, const Grasp& grasp,
                                                 const cell::Cell& cell,
                                                 const CycleSettings& cycle) {
  switch (step.target) {
    case StepTarget::Home: return cell.homeJoints;
    case StepTarget::Drop: return cell.dropJoints;
    case StepTarget::AbovePick: return abovePickPose(grasp, cell.bin, cycle.binClearance);
    case StepTarget::PrePick:
    case StepTarget::PostPick: return prePickPose(grasp);
    case StepTarget::Pick: return grasp.tcpPose;
  }
  return cell.homeJoints;
}

Result<std::vector<PlannedStep>> planSteps(PathPlanning& planner,
                                           const std::vector<ActionStep>& steps,
                                           const Grasp& grasp, const std::vector<double>& start,
                                           const cell::Cell& cell, const CycleSettings& cycle,
                                           const PointCloud* sceneCloud, std::stop_token stop,
                                           double& planSeconds) {
  std::vector<PlannedStep> plan;
  std::vector<double> from = start;
  bool carrying = false;
  for (const auto& step : steps) {
    MotionRequest request;
    request.start = from;
    request.type = step.motion;
    // The speed override is the controller's (set at connect), as on a teach pendant: plans use
    // the robot's full limits and the controller slows them down.
    request.budget = std::chrono::milliseconds(cycle.planningBudgetMs);
    request.targetObjectId = grasp.objectId;
    request.targetPartPose = grasp.tcpPose * grasp.partInTcp;
    request.sceneCloud = carrying ? nullptr : sceneCloud;
    if (carrying) request.attachedPartInTcp = grasp.partInTcp;
    request.goal = stepGoal(step, grasp, cell, cycle);
    const auto t0 = std::chrono::steady_clock::now();
    auto trajectory = planner.plan(request, stop);
    planSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!trajectory)
      return fail(trajectory.error().code,
                  "step '" + step.name + "': " + trajectory.error().message);
    if (trajectory->empty())
      return fail(ErrorCode::PlanningFailed,
                  "step '" + step.name + "': the planner returned an empty trajectory");
    from = trajectory->points.back().positions;
    plan.push_back({&step, std::make_shared<const JointTrajectory>(std::move(*trajectory))});
    if (step.tool == StepTool::Grip) carrying = true;
    if (step.tool == StepTool::Release) carrying = false;
  }
  return plan;
}

}  // namespace pdk::pipeline
