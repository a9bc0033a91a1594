#include "engine/pipeline/reports.hpp"

namespace pdk::pipeline {

std::string_view toString(CycleOutcome outcome) {
  switch (outcome) {
    case CycleOutcome::Picked: return "picked";
    case CycleOutcome::BinEmpty: return "bin_empty";
    case CycleOutcome::PartsUnrecognised: return "parts_unrecognised";
    case CycleOutcome::NoGrasp: return "no_grasp";
    case CycleOutcome::PickFailed: return "pick_failed";
    case CycleOutcome::Aborted: return "aborted";
    case CycleOutcome::Faulted: return "faulted";
  }
  return "faulted";
}

double RunReport::totalCycleSeconds() const {
  double sum = 0;
  for (const auto& c : cycles) sum += c.cycleSeconds();
  return sum;
}

double RunReport::totalComputeSeconds() const {
  double sum = 0;
  for (const auto& c : cycles) sum += c.compute.total();
  return sum;
}

nlohmann::json toJson(const CycleReport& r) {
  return {{"cycle", r.cycle},
          {"outcome", std::string(toString(r.outcome))},
          {"picked_object", r.pickedObject},
          {"poses_found", r.posesFound},
          {"grasps_considered", r.graspsConsidered},
          {"cycle_seconds", r.cycleSeconds()},
          {"acquisition_seconds", r.acquisitionSeconds},
          {"motion_seconds", r.motionSeconds},
          {"tool_seconds", r.toolSeconds},
          {"agitation_seconds", r.agitationSeconds},
          {"agitated", r.agitated},
          {"captured_ahead", r.capturedAhead},
          {"hidden_perception_seconds", r.hiddenPerceptionSeconds},
          {"wrong_pick", r.wrongPick},
          {"truth", r.judged ? nlohmann::json(r.truth) : nlohmann::json()},
          {"compute_seconds",
           {{"capture", r.compute.capture},
            {"localization", r.compute.localization},
            {"grasping", r.compute.grasping},
            {"planning", r.compute.planning},
            {"total", r.compute.total()}}},
          {"message", r.message}};
}

nlohmann::json toJson(const RunReport& r) {
  nlohmann::json cycles = nlohmann::json::array();
  for (const auto& c : r.cycles) cycles.push_back(toJson(c));
  return {{"picks", r.picks},
          {"failed_cycles", r.failedCycles},
          {"bin_agitations", r.agitations},
          {"unrecognised_cycles", r.unrecognisedCycles},
          {"wrong_picks", r.wrongPicks},
          {"parts_left", r.partsLeft ? nlohmann::json(*r.partsLeft) : nlohmann::json()},
          {"bin_empty", r.binEmpty},
          {"end_reason", r.endReason},
          {"total_cycle_seconds", r.totalCycleSeconds()},
          {"total_compute_seconds", r.totalComputeSeconds()},
          {"cycles", cycles}};
}

}  // namespace pdk::pipeline
