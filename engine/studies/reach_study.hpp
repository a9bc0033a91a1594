#pragma once
// The reachability study of `pdk reach` (the paper's use case 3): grasp poses sampled uniformly
// in the bin, the basic cycle home -> pick -> drop planned for each through a PathPlanning
// service (home -> pre-pick free, pre-pick -> pick -> pre-pick linear along the approach, then
// free to the drop; the pre-pick pose lies on the approach line above the bin's rim), for several
// cell variants (robot on the floor or the ceiling, straight or angled tool). Success ratios per
// variant and the planning times of the successful plans.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/services/path_planning.hpp"

namespace pdk::studies::reach {

/// One cell variant: where the robot is mounted and how the tool is angled.
struct Scenario {
  std::string name;  ///< e.g. "floor, straight tool"
  cell::Mounting mounting = cell::Mounting::Floor;
  Pose basePose = Pose::Identity();  ///< world pose of the robot base
  double toolAngle = 0;              ///< rad the TCP axis is turned from the flange axis
  std::optional<std::vector<double>> homeJoints;  ///< else found by IK above the bin
  std::optional<std::vector<double>> dropJoints;  ///< else found by IK at the cell's drop place
};

/// How the study samples and plans.
struct StudyOptions {
  std::size_t samples = 1000;  ///< grasp poses per scenario (the same poses for all)
  std::uint64_t seed = 1;      ///< of the samples (and of the planners)
  double maxTilt = 0.5236;     ///< rad: approach within this cone around the vertical
  double fillHeight = 0.5;     ///< fraction of the bin's inner height sampled from its floor
  double wallMargin = 0.02;    ///< m kept from the walls and floor
  double rimClearance = 0.05;  ///< m the pre-pick pose stays above the bin's rim
  std::chrono::milliseconds budget{1000};  ///< per planned motion
  unsigned threads = 2;                    ///< workers, each with its own planner instance
};

/// Why a sample failed (or Success).
enum class Outcome { Success, Unreachable, Collision, PlanningFailed, Other };

/// Stable name: success, unreachable, collision, planning_failed, other.
std::string_view toString(Outcome outcome);

/// One sampled grasp pose and how planning it went.
struct SampleResult {
  Pose pick = Pose::Identity();  ///< world TCP pose
  double tilt = 0;               ///< rad from the vertical
  Outcome outcome = Outcome::Other;
  std::string stage;       ///< the motion that failed, e.g. "home->pre-pick"
  std::string message;     ///< the planner's error
  double planSeconds = 0;  ///< wall time of the cycle's plans (successes are plotted)
};

/// The results of one scenario.
struct ScenarioResult {
  Scenario scenario;
  std::optional<Error> setupError;  ///< home or drop unreachable, planner not configurable
  std::vector<SampleResult> samples;
  std::size_t count(Outcome outcome) const;
  /// Planning times (s) of the successful samples, in sample order.
  std::vector<double> successTimes() const;
};

/// The whole study.
struct StudyResult {
  std::vector<ScenarioResult> scenarios;
  double wallSeconds = 0;
  std::string planner;
};

/// Creates and configures a planner instance for a scenario's cell (context.cell, .robot set).
using PlannerFactory =
    std::function<Result<std::shared_ptr<PathPlanning>>(const ServiceContext& context)>;

/// The paper's four variants: floor and ceiling mounting, straight tool and one turned by
/// `toolAngle` rad. The ceiling robot hangs at `ceilingHeight` m above the floor robot's place
/// (default: 1.2 m above the bin's rim). The floor, straight-tool variant uses the cell's home
/// and drop joints.
std::vector<Scenario> defaultScenarios(const cell::Cell& cell, double toolAngle,
                                       std::optional<double> ceilingHeight = {});

/// Scenarios from JSON: {"scenarios": [{"name", "mounting", "base_pose", "tool_angle_deg",
/// "home_joints", "drop_joints"}]}; errors name the field.
Result<std::vector<Scenario>> scenariosFromJson(const nlohmann::json& json);

/// The cell of a scenario: robot base pose and mounting, the tool turned by the scenario's
/// angle (checked as a cylinder of the contact radius from flange to TCP in every variant, so
/// that variants compare alike).
cell::Cell scenarioCell(const cell::Cell& cell, const Scenario& scenario);

/// `count` TCP poses uniformly in the bin's inner volume (within the margins and fill height),
/// the approach uniformly in the tilt cone, a uniform turn about it. Same seed, same poses.
std::vector<std::pair<Pose, double>> sampleGraspPoses(const cell::Bin& bin,
                                                      const StudyOptions& options);

/// Runs the study. `progress(done, total)` is called from the calling thread.
Result<StudyResult> runStudy(const cell::Cell& cell, const std::filesystem::path& dataDir,
                             const std::vector<Scenario>& scenarios, const StudyOptions& options,
                             const PlannerFactory& planner,
                             const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The success-ratio table (one row per scenario), like the paper's Table 4.
std::string formatTable(const StudyResult& result);

/// One row per sample: scenario, sample, x, y, z, tilt_deg, outcome, stage, message, plan_ms
/// (the only column that changes between runs of the same seed comes last).
std::string toCsv(const StudyResult& result);

}  // namespace pdk::studies::reach
