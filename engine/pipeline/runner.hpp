#pragma once
// Runs a picking pipeline: perception -> cognition -> action, cycle after cycle.

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <set>
#include <stop_token>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/pipeline/events.hpp"
#include "engine/pipeline/pick_truth.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/pipeline/reports.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/services/services.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace pdk::pipeline {

/// Loads a validated pipeline into service instances and runs its cycles.
///
/// Threading: load/connect/run* are called from one worker thread; pause, resume, requestStop,
/// emergencyStop and state may be called from any thread. Observers are called on the worker.
///
/// Fault reactions (see docs/architecture.md): a failed plan tries the next grasp; a part the
/// gripper did not get or lost is put on the avoid list and the next cycle goes on; capture
/// time-outs are retried once; robot and other hardware faults fault the run (operator reset).
class PipelineRunner {
 public:
  explicit PipelineRunner(std::shared_ptr<const plugin::Registry> registry);
  ~PipelineRunner();

  /// Validates the pipeline as a whole, creates and configures every service. The data folder
  /// holds the files the cell refers to. Any problem comes back with every issue listed.
  Status load(const cell::Cell& cell, const PipelineSpec& spec, const std::filesystem::path& dataDir);
  /// Connects every service (hardware links, simulations).
  Status connect();
  /// Disconnects every service; safe to call twice.
  void disconnect();

  /// Runs one cycle (the monitor's Step).
  CycleReport runCycle();
  /// Runs cycles until `maxCycles` (0: until the bin is empty), a stop, or a fault;
  /// `onCycle` (optional) sees each cycle's report as soon as it ends.
  RunReport run(int maxCycles, const std::function<void(const CycleReport&)>& onCycle = {});

  /// Pauses at the next step boundary.
  void pause();
  void resume();
  /// Cycle stop: the current cycle finishes, then the run ends.
  void requestStop();
  /// Halts robot and tool at once, aborts the cycle and faults the run.
  void emergencyStop();
  /// Leaves Faulted (after an emergency stop or a fault) so the run can start again. A tool still
  /// holding a part is commanded to release it (logged as a warning); when that fails the run
  /// stays faulted.
  Status reset();
  /// Speed override in percent (1..100) for the motions that follow; any thread (the monitor's
  /// slider). NotConnected before load().
  Status setSpeedOverride(double percent);

  CycleState state() const { return state_.load(); }
  /// Adds an observer; call before running.
  void addObserver(EventObserver observer);

  const cell::Cell& cell() const { return cell_; }
  const PipelineSpec& spec() const { return spec_; }
  std::shared_ptr<sim::SimulatedCell> simulation() const { return simulation_; }
  /// Cell clock: sum of sensor, compute, motion and tool time so far.
  double cellClock() const { return clock_; }

 private:
  struct PlannedStep;
  struct CycleContext;
  /// What a capture ahead brings back to the next cycle.
  struct AheadPerception {
    Result<Frame> frame;
    Result<std::vector<ObjectPose>> poses;
    double captureSeconds = 0, localizationSeconds = 0;
  };

  void setState(CycleState state);
  void emit(Event event);
  void setActivity(Activity activity);
  void log(LogLevel level, const std::string& message);
  /// Blocks while paused; false when the cycle must end (stop or emergency stop).
  bool waitIfPaused();
  void fault(CycleReport& report, const Error& error, const std::string& whatToDo);

  /// A service that talks to hardware (plugin::isDevice) and the state of its link, which the
  /// runner reports in DeviceState events.
  struct Device {
    ServiceType type = ServiceType::RobotControl;
    std::shared_ptr<Service> instance;
    std::string plugin;
    std::string address;
    DeviceLink link = DeviceLink::NotConnected;
  };
  void setDeviceLink(Device& device, DeviceLink link, std::string message,
                     std::optional<Error> error = {});
  /// A device call failed: a link error (not connected, time-out, not found) marks the device
  /// whose name the error gives (else the one serving `type`) lost.
  void noteLinkError(ServiceType type, const Error& error);
  /// Connects the devices whose link was lost again (a cycle after the operator's reset).
  Status reconnectLostDevices();

  /// Captures a frame (3D, plus 2D from a second device), retrying a time-out once.
  Result<Frame> captureFrame(std::stop_token stop);
  bool perceive(CycleContext& ctx);
  /// Starts the next cycle's capture and localization on a second thread (capture ahead).
  void startCaptureAhead();
  /// Waits for a capture ahead still running and drops its result.
  void discardCaptureAhead();
  /// Emits the log lines that services wrote from the capture-ahead thread.
  void flushDeferredLogs();
  bool localize(CycleContext& ctx);
  /// After an empty localization: the bin floor check decides between "bin empty" and "parts
  /// present but not recognised".
  void classifyEmptyFrame(CycleContext& ctx);
  /// The recovery policy for a cycle that ended PartsUnrecognised: shake, capture again, or
  /// stop for the operator (a fault) once the attempts are used up.
  void recoverUnrecognised(CycleReport& report);
  /// Simulated cells: judges the grip of this cycle against the frame's ground truth.
  void judgePick(CycleContext& ctx, std::optional<std::int64_t> gripped);
  bool chooseGrasp(CycleContext& ctx);
  Result<std::vector<PlannedStep>> planSequence(const Grasp& grasp, const std::vector<double>& start,
                                                const PointCloud* sceneCloud, double& planSeconds);
  bool act(CycleContext& ctx);
  /// After a cycle whose parts had no grasp left: shakes the bin when the pipeline says so and
  /// attempts remain, so the next cycle sees a new pile.
  void agitateBin(CycleReport& report);

  std::shared_ptr<const plugin::Registry> registry_;
  cell::Cell cell_;
  PipelineSpec spec_;
  ServiceContext context_;
  std::shared_ptr<sim::SimulatedCell> simulation_;

  std::shared_ptr<Capture3D> capture3d_;
  std::shared_ptr<Capture2D> capture2d_;
  std::shared_ptr<Localization> localization_;
  std::shared_ptr<Grasping> grasping_;
  std::shared_ptr<PathPlanning> planner_;
  std::shared_ptr<RobotControl> robot_;
  std::shared_ptr<GripperControl> gripper_;
  std::vector<std::shared_ptr<Service>> services_;  ///< unique instances, in connect order
  std::vector<Device> devices_;  ///< the services of services_ that are devices

  std::vector<EventObserver> observers_;
  std::atomic<CycleState> state_{CycleState::Idle};
  std::atomic<bool> pauseRequested_{false};
  std::atomic<bool> stopRequested_{false};
  std::mutex pauseMutex_;
  std::condition_variable pauseChanged_;
  std::stop_source stopSource_;
  /// Where the parts lie that failed in this run (world positions of their localized poses). A
  /// localizer numbers its poses anew in every frame, so a failed part is recognised in the next
  /// frame by where it lies, not by its id.
  std::vector<Eigen::Vector3d> avoid_;
  double avoidRadius_ = 0.02;  ///< m: a pose this close to an avoided one is the same part
  /// Marks the part of pose `id` in this cycle's poses as failed.
  void avoidPart(const CycleContext& ctx, std::int64_t id);
  /// The ids of `poses` that lie where a failed part lies.
  std::set<std::int64_t> avoidedIds(const std::vector<ObjectPose>& poses) const;
  int cycle_ = 0;
  int consecutiveFailures_ = 0;
  int agitationsWithoutPick_ = 0;
  int unrecognisedInARow_ = 0;
  // Capture ahead: the next cycle's perception, started when the view cleared, and the cell
  // time this cycle spent after that (what the perception hides behind).
  bool captureAheadActive_ = false;  ///< inside run() with cycle.capture_ahead
  std::future<AheadPerception> ahead_;
  double aheadOverlapSeconds_ = 0;
  std::mutex deferredMutex_;
  std::vector<std::pair<LogLevel, std::string>> deferredLogs_;
  /// The last warning a service logged on the worker: the cause of an empty answer, which the
  /// cycle's one-line outcome then names.
  std::string lastWarning_;
  /// "<Plugin>: <summary>" of the localizer's last explanation (engine/services/explanation.hpp)
  /// on this cycle's frame, for the outcome of a frame where it found nothing.
  std::string lastExplanation_;
  std::optional<PickTruth> truth_;  ///< judges picks where frames carry ground truth
  double clock_ = 0;
  bool loaded_ = false;
  bool connected_ = false;
};

}  // namespace pdk::pipeline
