#include "engine/pipeline/validation.hpp"

#include <algorithm>

namespace pdk::pipeline {

namespace {

bool isRequired(ServiceType type) { return type != ServiceType::Capture2D; }

void checkSteps(const PipelineSpec& spec, const cell::Cell& cell, std::vector<params::Issue>& out) {
  if (spec.steps.empty()) {
    out.push_back({"steps", "a cycle needs at least one action step"});
    return;
  }
  int grips = 0, releases = 0;
  bool pickSeen = false;
  for (std::size_t i = 0; i < spec.steps.size(); ++i) {
    const auto& step = spec.steps[i];
    const std::string path = "steps[" + std::to_string(i) + "]";
    if (step.tool == StepTool::Grip) {
      ++grips;
      if (step.target != StepTarget::Pick)
        out.push_back({path + ".tool", "grip belongs to the pick step, not '" + step.name + "'"});
    }
    if (step.tool == StepTool::Release) {
      ++releases;
      if (grips == 0) out.push_back({path + ".tool", "releases before any grip"});
    }
    if (step.viewClear && grips == 0)
      out.push_back({path + ".view_clear", "is set on '" + step.name +
                                               "', before the grip: the robot is still over the "
                                               "bin there; mark a step after the pick (the drop)"});
    if (step.target == StepTarget::Pick) pickSeen = true;
    if ((step.target == StepTarget::PostPick || step.target == StepTarget::Drop) && !pickSeen)
      out.push_back({path + ".target", "'" + std::string(toString(step.target)) +
                                           "' comes before the pick step"});
  }
  if (grips != 1) out.push_back({"steps", "a cycle needs exactly one grip (on the pick step)"});
  if (spec.cycle.captureAhead &&
      std::none_of(spec.steps.begin(), spec.steps.end(), [](const ActionStep& s) { return s.viewClear; }))
    out.push_back({"cycle.capture_ahead", "no step says when the camera's view is clear: set "
                                          "view_clear on the step that takes the robot out of "
                                          "view (the drop)"});
  if (releases != 1) out.push_back({"steps", "a cycle needs exactly one release"});

  auto needsJoints = [&](StepTarget target, const std::vector<double>& joints, const char* field) {
    for (const auto& step : spec.steps)
      if (step.target == target && joints.empty()) {
        out.push_back({std::string("cell.") + field, "is empty but step '" + step.name + "' needs it"});
        return;
      }
  };
  needsJoints(StepTarget::Home, cell.homeJoints, "home_joints");
  needsJoints(StepTarget::Drop, cell.dropJoints, "drop_joints");
}

}  // namespace

std::vector<params::Issue> validatePipeline(const PipelineSpec& spec,
                                            const plugin::Registry& registry,
                                            const cell::Cell& cell) {
  std::vector<params::Issue> issues;
  for (const auto type : allServiceTypes()) {
    const std::string path = "services." + std::string(toKey(type));
    const auto binding = spec.services.find(type);
    if (binding == spec.services.end()) {
      if (isRequired(type)) issues.push_back({path, "is required but no implementation is chosen"});
      continue;
    }
    const auto* impl = registry.find(type, binding->second.plugin);
    if (!impl) {
      std::string known;
      for (const auto* other : registry.implementations(type))
        known += (known.empty() ? "" : ", ") + other->name;
      issues.push_back({path + ".plugin", "'" + binding->second.plugin +
                                              "' is not a loaded implementation (available: " +
                                              (known.empty() ? "none" : known) + ")"});
      continue;
    }
    auto paramIssues = params::validate(impl->schema, binding->second.params, path + ".params");
    issues.insert(issues.end(), paramIssues.begin(), paramIssues.end());
  }

  const auto& c = spec.cycle;
  if (c.maxGraspAttempts < 1) issues.push_back({"cycle.max_grasp_attempts", "must be at least 1"});
  if (c.maxConsecutiveFailures < 1)
    issues.push_back({"cycle.max_consecutive_failures", "must be at least 1"});
  if (c.speedOverride < 1 || c.speedOverride > 100)
    issues.push_back({"cycle.speed_override", "must be between 1 and 100 %"});
  if (c.planningBudgetMs < 1) issues.push_back({"cycle.planning_budget_ms", "must be at least 1 ms"});
  if (c.binClearance < 0) issues.push_back({"cycle.bin_clearance", "must not be negative"});
  if (const auto& a = spec.agitation) {
    if (a->output.empty())
      issues.push_back({"recovery.agitate_bin.output", "names no robot controller output"});
    if (!(a->pulseSeconds > 0 && a->pulseSeconds <= 60))
      issues.push_back({"recovery.agitate_bin.pulse_seconds", "must be above 0 and at most 60 s"});
    if (a->maxAttempts < 1)
      issues.push_back({"recovery.agitate_bin.max_attempts", "must be at least 1"});
  }
  const auto& u = spec.unrecognised;
  if (u.action == UnrecognisedAction::Shake && !spec.agitation)
    issues.push_back({"recovery.unrecognised_parts.action",
                      "is 'shake' but no bin vibrator is set: add recovery.agitate_bin or choose "
                      "'capture_again' or 'stop'"});
  if (u.maxAttempts < 1)
    issues.push_back({"recovery.unrecognised_parts.max_attempts", "must be at least 1"});
  if (!(u.minAreaCm2 > 0 && u.minAreaCm2 <= 10000))
    issues.push_back({"recovery.unrecognised_parts.min_area_cm2",
                      "must be above 0 and at most 10000 cm2"});

  checkSteps(spec, cell, issues);
  if (!cell.homeJoints.empty() && !cell.dropJoints.empty() &&
      cell.homeJoints.size() != cell.dropJoints.size())
    issues.push_back({"cell.drop_joints", "has " + std::to_string(cell.dropJoints.size()) +
                                              " values but home_joints has " +
                                              std::to_string(cell.homeJoints.size())});
  if (cell.part.graspPoints.empty())
    issues.push_back({"cell.part.grasp_points", "the part has no grasp points; add at least one"});
  if (!cell.camera.intrinsics.isValid())
    issues.push_back({"cell.camera.intrinsics", "are not valid (width, height, fx, fy > 0)"});
  return issues;
}

}  // namespace pdk::pipeline
