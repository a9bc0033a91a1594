#pragma once
// What a cycle and a run report: the figures `pdk run` prints and writes as JSON.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pdk::pipeline {

/// How a cycle ended.
enum class CycleOutcome {
  Picked,      ///< a part was picked and dropped
  BinEmpty,    ///< localization found no part and the bin floor check saw none
  /// Localization found no part, but the frame shows surface standing in the bin (or shows no
  /// point of the bin at all): never "bin empty"; the recovery policy decides what follows.
  PartsUnrecognised,
  NoGrasp,     ///< parts were found but no grasp could be planned
  PickFailed,  ///< the gripper got no part or lost it; the cell can go on
  Aborted,     ///< stopped or emergency-stopped
  Faulted      ///< a fault that needs the operator
};

std::string_view toString(CycleOutcome outcome);

/// Wall-clock compute time per stage, seconds.
struct StageTimes {
  double capture = 0, localization = 0, grasping = 0, planning = 0;
  double total() const { return capture + localization + grasping + planning; }
};

/// One cycle's figures.
struct CycleReport {
  int cycle = 0;
  CycleOutcome outcome = CycleOutcome::Faulted;
  std::int64_t pickedObject = -1;
  int posesFound = 0;
  int graspsConsidered = 0;
  double acquisitionSeconds = 0;  ///< sensor time (cell clock)
  double motionSeconds = 0;       ///< robot time (cell clock)
  double toolSeconds = 0;         ///< gripper time (cell clock)
  double agitationSeconds = 0;    ///< bin vibrator time after a cycle without grasps (cell clock)
  bool agitated = false;          ///< the bin was shaken at the end of this cycle
  /// Simulated cells: the pick was judged against the frame's ground truth (`truth` says how).
  bool judged = false;
  bool wrongPick = false;  ///< gripped a part far from the localized pose, or a grip on no part
  std::string truth;       ///< the verdict in words; empty when not judged
  StageTimes compute;             ///< wall-clock compute
  /// Capture ahead: the share of this cycle's sensor, capture and localization time that ran
  /// while the previous cycle's robot finished out of the camera's view (cell clock).
  double hiddenPerceptionSeconds = 0;
  bool capturedAhead = false;  ///< the frame was captured during the previous cycle
  /// Cycle time on the cell clock: sensor + compute + motion + tool + agitation (in sequence),
  /// less the perception that ran behind the previous cycle's motion.
  double cycleSeconds() const {
    // Never below zero, also where rounding leaves -1e-17 of a cycle that was all hidden.
    return std::max(0.0, acquisitionSeconds + compute.total() + motionSeconds + toolSeconds +
                             agitationSeconds - hiddenPerceptionSeconds);
  }
  std::string message;
};

/// A whole run.
struct RunReport {
  std::vector<CycleReport> cycles;
  int picks = 0;
  int failedCycles = 0;  ///< cycles without a pick that did not end in a bin shake
  int agitations = 0;    ///< cycles that ended in a bin shake
  int unrecognisedCycles = 0;  ///< cycles whose frame showed parts the localizer did not find
  int wrongPicks = 0;    ///< simulated cells: picks the ground truth shows were wrong
  /// Simulated cells: parts still in the bin when the run ended (nullopt with real hardware).
  std::optional<int> partsLeft;
  bool binEmpty = false;
  std::string endReason;
  double totalCycleSeconds() const;
  double totalComputeSeconds() const;
};

nlohmann::json toJson(const CycleReport& report);
nlohmann::json toJson(const RunReport& report);

}  // namespace pdk::pipeline
