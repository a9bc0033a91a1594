#pragma once
// The pipeline as data (pipeline.json): which implementation serves each service, with what
// parameters, and the action steps of one picking cycle.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/services/path_planning.hpp"
#include "engine/services/service.hpp"

namespace pdk::pipeline {

/// pipeline.json format this engine writes and reads.
inline constexpr int kPipelineFormat = 1;

/// Which implementation serves a service, with its parameters.
struct ServiceBinding {
  std::string plugin;            ///< implementation name, e.g. "VirtualCapture"
  nlohmann::json params = nlohmann::json::object();
};

/// Where an action step moves the robot.
enum class StepTarget {
  Home,       ///< the cell's home joints
  AbovePick,  ///< straight above the pre-pick pose, clear of the bin's rim
  PrePick,    ///< the chosen grasp backed off along its approach axis
  Pick,      ///< the chosen grasp
  PostPick,  ///< back to the pre-pick pose, carrying the part
  Drop       ///< the cell's drop joints
};

/// What the tool does once a step's motion is done.
enum class StepTool { None, Grip, Release };

/// One action step: a motion, then a tool command.
struct ActionStep {
  std::string name;
  StepTarget target = StepTarget::Home;
  MotionType motion = MotionType::Free;
  StepTool tool = StepTool::None;
  /// Once this step's motion ends the robot is out of the camera's view: with
  /// cycle.capture_ahead the next cycle's capture and localization start then, behind the rest
  /// of the cycle's motion.
  bool viewClear = false;
};

/// Cycle-level settings.
struct CycleSettings {
  int maxGraspAttempts = 24;        ///< grasps tried for planning before the cycle gives up
  int maxConsecutiveFailures = 4;   ///< failed cycles in a row before the run faults
  double speedOverride = 100;       ///< percent of the robot's limits
  int planningBudgetMs = 2000;      ///< per motion
  double binClearance = 0.15;       ///< m above the bin's rim for the above-pick pose
  std::uint64_t seed = 1;           ///< for every random choice of virtual services
  /// Capture and localize the next frame while the robot finishes the cycle out of the camera's
  /// view (from the end of the step marked view_clear), so that perception hides behind motion.
  bool captureAhead = false;
};

/// What the cell does when parts are found but none has a grasp left: it shakes the bin (a
/// vibrator on a robot controller output) and looks again, as cells whose parts can stand on
/// edge or nest do.
struct BinAgitation {
  std::string output = "bin_vibrator";  ///< the RobotControl output wired to the vibrator
  double pulseSeconds = 1.5;            ///< how long the output stays on
  int maxAttempts = 3;                  ///< shakes in a row without a pick before the run ends
};

/// What the cell does when localization finds no part but the bin floor check sees parts (or
/// cannot see the bin at all): such a frame never ends a run as "bin empty".
enum class UnrecognisedAction {
  Shake,         ///< shake the bin (recovery.agitate_bin) and capture again
  CaptureAgain,  ///< capture and localize again as the pile is
  Stop           ///< stop for the operator at once
};

struct UnrecognisedParts {
  UnrecognisedAction action = UnrecognisedAction::CaptureAgain;
  int maxAttempts = 2;  ///< such cycles in a row before the run stops for the operator
  double minAreaCm2 = 4;  ///< raised surface in the bin that means "not empty"
};

/// The whole pipeline description.
struct PipelineSpec {
  std::string name;
  std::map<ServiceType, ServiceBinding> services;
  std::vector<ActionStep> steps;
  CycleSettings cycle;
  std::optional<BinAgitation> agitation;  ///< "recovery.agitate_bin"; none: the run ends
  /// "recovery.unrecognised_parts"; when absent the action is shake with agitate_bin set, else
  /// capture again.
  UnrecognisedParts unrecognised;
};

/// The standard cycle: home, above-pick, pre-pick, pick (grip), post-pick, above-pick (lift out
/// of the bin), drop (release; the view is clear once the robot is over the drop), home.
std::vector<ActionStep> standardSteps();

std::string_view toString(StepTarget target);
std::string_view toString(StepTool tool);
std::string_view toString(MotionType motion);
std::string_view toString(UnrecognisedAction action);

/// Parses pipeline.json; the error names the dotted path of the first bad field.
Result<PipelineSpec> pipelineFromJson(const nlohmann::json& json);
nlohmann::json toJson(const PipelineSpec& spec);

}  // namespace pdk::pipeline
