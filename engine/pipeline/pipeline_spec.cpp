#include "engine/pipeline/pipeline_spec.hpp"

#include "engine/core/json_io.hpp"

namespace pdk::pipeline {

using json_io::Json;
using json_io::Reader;

std::vector<ActionStep> standardSteps() {
  return {{"home", StepTarget::Home, MotionType::Free, StepTool::None},
          {"above-pick", StepTarget::AbovePick, MotionType::Free, StepTool::None},
          {"pre-pick", StepTarget::PrePick, MotionType::Linear, StepTool::None},
          {"pick", StepTarget::Pick, MotionType::Linear, StepTool::Grip},
          {"post-pick", StepTarget::PostPick, MotionType::Linear, StepTool::None},
          {"lift", StepTarget::AbovePick, MotionType::Linear, StepTool::None},
          {"drop", StepTarget::Drop, MotionType::Free, StepTool::Release, true},
          {"home", StepTarget::Home, MotionType::Free, StepTool::None}};
}

std::string_view toString(StepTarget target) {
  switch (target) {
    case StepTarget::Home:
      return "home";
    case StepTarget::AbovePick:
      return "above_pick";
    case StepTarget::PrePick:
      return "pre_pick";
    case StepTarget::Pick:
      return "pick";
    case StepTarget::PostPick:
      return "post_pick";
    case StepTarget::Drop:
      return "drop";
  }
  return "home";
}

std::string_view toString(StepTool tool) {
  switch (tool) {
    case StepTool::None:
      return "none";
    case StepTool::Grip:
      return "grip";
    case StepTool::Release:
      return "release";
  }
  return "none";
}

std::string_view toString(MotionType motion) {
  return motion == MotionType::Free ? "free" : "linear";
}

std::string_view toString(UnrecognisedAction action) {
  switch (action) {
    case UnrecognisedAction::Shake: return "shake";
    case UnrecognisedAction::CaptureAgain: return "capture_again";
    case UnrecognisedAction::Stop: return "stop";
  }
  return "stop";
}

namespace {

template <class Enum, std::size_t N>
Enum enumFrom(Reader r, const std::array<Enum, N>& values, Enum fallback) {
  if (r.isNull()) return fallback;
  const auto s = r.string();
  std::string all;
  for (auto v : values) {
    if (toString(v) == s) return v;
    all += (all.empty() ? "" : ", ") + std::string(toString(v));
  }
  r.error("'" + s + "' is not one of: " + all);
  return fallback;
}

}  // namespace

Result<PipelineSpec> pipelineFromJson(const Json& json) {
  Reader root(json, "");
  PipelineSpec spec;
  const int format = root.at("format").integer(0);
  if (root.status() && format != kPipelineFormat)
    return fail(ErrorCode::FormatError, "format: pipeline format " + std::to_string(format) +
                                            " is not supported (this engine reads format " +
                                            std::to_string(kPipelineFormat) + ")");
  spec.name = root.optional("name").string("pipeline");

  auto services = root.at("services");
  if (services.json().is_object()) {
    for (const auto& [key, value] : services.json().items()) {
      auto type = serviceTypeFromKey(key);
      auto entry = services.at(key);
      if (!type) {
        entry.error(type.error().message);
        continue;
      }
      ServiceBinding binding;
      binding.plugin = entry.at("plugin").string();
      auto params = entry.optional("params");
      if (!params.isNull()) {
        if (!params.json().is_object())
          params.error("must be an object");
        else
          binding.params = params.json();
      }
      spec.services[*type] = binding;
    }
  } else if (!services.isNull()) {
    services.error("must be an object keyed by service type");
  }

  auto steps = root.optional("steps");
  if (steps.isNull()) {
    spec.steps = standardSteps();
  } else {
    constexpr std::array targets{StepTarget::Home, StepTarget::AbovePick, StepTarget::PrePick,
                                 StepTarget::Pick, StepTarget::PostPick,  StepTarget::Drop};
    constexpr std::array tools{StepTool::None, StepTool::Grip, StepTool::Release};
    constexpr std::array motions{MotionType::Free, MotionType::Linear};
    for (auto s : steps.elements()) {
      ActionStep step;
      step.target = enumFrom(s.at("target"), targets, StepTarget::Home);
      step.name = s.optional("name").string(std::string(toString(step.target)));
      step.motion = enumFrom(s.optional("motion"), motions, MotionType::Free);
      step.tool = enumFrom(s.optional("tool"), tools, StepTool::None);
      step.viewClear = s.optional("view_clear").boolean(false);
      spec.steps.push_back(step);
    }
  }

  auto cycle = root.optional("cycle");
  spec.cycle.maxGraspAttempts = cycle.optional("max_grasp_attempts").integer(spec.cycle.maxGraspAttempts);
  spec.cycle.maxConsecutiveFailures = cycle.optional("max_consecutive_failures").integer(spec.cycle.maxConsecutiveFailures);
  spec.cycle.speedOverride = cycle.optional("speed_override").number(100);
  spec.cycle.planningBudgetMs = cycle.optional("planning_budget_ms").integer(2000);
  spec.cycle.binClearance = cycle.optional("bin_clearance").number(0.15);
  spec.cycle.seed = static_cast<std::uint64_t>(cycle.optional("seed").integer(1));
  spec.cycle.captureAhead = cycle.optional("capture_ahead").boolean(false);
  auto recovery = root.optional("recovery");
  if (recovery.has("agitate_bin")) {
    auto a = recovery.at("agitate_bin");
    BinAgitation agitation;
    agitation.output = a.optional("output").string(agitation.output);
    agitation.pulseSeconds = a.optional("pulse_seconds").number(agitation.pulseSeconds);
    agitation.maxAttempts = a.optional("max_attempts").integer(agitation.maxAttempts);
    spec.agitation = agitation;
  }
  spec.unrecognised.action =
      spec.agitation ? UnrecognisedAction::Shake : UnrecognisedAction::CaptureAgain;
  if (recovery.has("unrecognised_parts")) {
    auto u = recovery.at("unrecognised_parts");
    constexpr std::array actions{UnrecognisedAction::Shake, UnrecognisedAction::CaptureAgain,
                                 UnrecognisedAction::Stop};
    spec.unrecognised.action = enumFrom(u.optional("action"), actions, spec.unrecognised.action);
    spec.unrecognised.maxAttempts = u.optional("max_attempts").integer(spec.unrecognised.maxAttempts);
    spec.unrecognised.minAreaCm2 = u.optional("min_area_cm2").number(spec.unrecognised.minAreaCm2);
  }

  if (auto status = root.status(); !status) return std::unexpected(status.error());
  return spec;
}

Json toJson(const PipelineSpec& spec) {
  Json services = Json::object();
  for (const auto& [type, binding] : spec.services)
    services[std::string(toKey(type))] = {{"plugin", binding.plugin}, {"params", binding.params}};
  Json steps = Json::array();
  for (const auto& s : spec.steps) {
    Json step{{"name", s.name},
              {"target", std::string(toString(s.target))},
              {"motion", std::string(toString(s.motion))},
              {"tool", std::string(toString(s.tool))}};
    if (s.viewClear) step["view_clear"] = true;
    steps.push_back(step);
  }
  Json out{{"format", kPipelineFormat},
           {"name", spec.name},
           {"services", services},
           {"steps", steps},
           {"cycle",
            {{"max_grasp_attempts", spec.cycle.maxGraspAttempts},
             {"max_consecutive_failures", spec.cycle.maxConsecutiveFailures},
             {"speed_override", spec.cycle.speedOverride},
             {"planning_budget_ms", spec.cycle.planningBudgetMs},
             {"bin_clearance", spec.cycle.binClearance},
             {"seed", spec.cycle.seed},
             {"capture_ahead", spec.cycle.captureAhead}}}};
  if (spec.agitation)
    out["recovery"] = {{"agitate_bin",
                        {{"output", spec.agitation->output},
                         {"pulse_seconds", spec.agitation->pulseSeconds},
                         {"max_attempts", spec.agitation->maxAttempts}}}};
  out["recovery"]["unrecognised_parts"] = {
      {"action", std::string(toString(spec.unrecognised.action))},
      {"max_attempts", spec.unrecognised.maxAttempts},
      {"min_area_cm2", spec.unrecognised.minAreaCm2}};
  return out;
}

}  // namespace pdk::pipeline
