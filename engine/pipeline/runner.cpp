#include "engine/pipeline/runner.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "engine/core/text.hpp"
#include "engine/perception/bin_floor.hpp"
#include "engine/plugin/device_info.hpp"
#include "engine/pipeline/step_planning.hpp"
#include "engine/pipeline/validation.hpp"
#include "engine/services/explanation.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::pipeline {

namespace {

using Clock = std::chrono::steady_clock;

/// Set on the thread of a capture ahead, whose log lines wait for the worker.
thread_local bool onCaptureAheadThread = false;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The scene cloud in the world frame, for the planner's octree.
PointCloud toWorld(const Frame& frame) {
  PointCloud world;
  world.points.reserve(frame.cloud.validCount());
  const Eigen::Isometry3f t = frame.worldFromCamera.cast<float>();
  for (const auto& p : frame.cloud.points)
    if (p.allFinite()) world.points.push_back(t * p);
  world.width = world.points.size();
  world.height = 1;
  return world;
}

}  // namespace

struct PipelineRunner::PlannedStep {
  const ActionStep* step = nullptr;
  std::shared_ptr<const JointTrajectory> trajectory;
};

struct PipelineRunner::CycleContext {
  CycleReport report;
  /// Poses localized ahead on this cycle's frame (capture ahead), consumed by localize().
  std::optional<Result<std::vector<ObjectPose>>> aheadPoses;
  double aheadLocalizationSeconds = 0;
  double viewClearedAt = -1;  ///< motion + tool seconds of this cycle when the view cleared
  std::shared_ptr<const Frame> frame;
  PointCloud worldCloud;
  std::vector<ObjectPose> poses;
  std::optional<Grasp> grasp;
  std::vector<PlannedStep> plan;
};

PipelineRunner::PipelineRunner(std::shared_ptr<const plugin::Registry> registry)
    : registry_(std::move(registry)) {}

PipelineRunner::~PipelineRunner() {
  stopSource_.request_stop();
  discardCaptureAhead();
  observers_.clear();  // the observers' owners may be gone already: the last events go nowhere
  disconnect();
}

void PipelineRunner::addObserver(EventObserver observer) { observers_.push_back(std::move(observer)); }

void PipelineRunner::emit(Event event) {
  event.cycle = cycle_;
  event.simTime = clock_;
  if (event.type != EventType::StateChanged) event.state = state_.load();
  for (const auto& observer : observers_) observer(event);
}

void PipelineRunner::setState(CycleState state) {
  if (state_.exchange(state) == state) return;
  Event e;
  e.type = EventType::StateChanged;
  e.state = state;
  e.message = std::string(toString(state));
  emit(std::move(e));
}

void PipelineRunner::setActivity(Activity activity) {
  Event e;
  e.type = EventType::ActivityChanged;
  e.activity = activity;
  e.message = std::string(toString(activity));
  emit(std::move(e));
}

void PipelineRunner::log(LogLevel level, const std::string& message) {
  // Observers run on the worker: lines from the capture-ahead thread wait for it.
  if (onCaptureAheadThread) {
    std::lock_guard lock(deferredMutex_);
    deferredLogs_.emplace_back(level, message);
    return;
  }
  if (level == LogLevel::Warning) lastWarning_ = message;
  if (auto explanation = parseExplanationLine(message); explanation && explanation->contains("summary"))
    lastExplanation_ = message.substr(0, message.find(kExplanationMarker)) + ": " +
                       explanation->value("summary", std::string());
  Event e;
  e.type = EventType::Log;
  e.message = (level == LogLevel::Warning ? "warning: " : level == LogLevel::Error ? "error: " : "") + message;
  emit(std::move(e));
}

Status PipelineRunner::load(const cell::Cell& cell, const PipelineSpec& spec,
                            const std::filesystem::path& dataDir) {
  if (state_ == CycleState::Running || state_ == CycleState::Paused)
    return fail(ErrorCode::InvalidInput, "cannot load a pipeline while one is running; stop it first");
  discardCaptureAhead();
  disconnect();
  loaded_ = false;
  services_.clear();
  devices_.clear();

  const auto issues = validatePipeline(spec, *registry_, cell);
  if (!issues.empty())
    return fail(ErrorCode::InvalidParameter, "the pipeline is not valid:\n" + params::describe(issues));
  cell_ = cell;
  spec_ = spec;
  simulation_ = std::make_shared<sim::SimulatedCell>();
  context_ = ServiceContext{};
  context_.cell = &cell_;
  context_.dataDir = dataDir;
  context_.simulation = simulation_;
  context_.seed = spec.cycle.seed;
  context_.log = [this](LogLevel level, const std::string& message) { log(level, message); };
  if (!cell_.robot.urdf.empty()) {
    auto model = robot::loadRobotModel(cell_, dataDir);
    if (!model)
      return fail(model.error().code, "loading the robot model from '" + cell_.robot.urdf +
                                          "' failed: " + model.error().message);
    context_.robot = *model;
  }

  // One instance per binding, except that one camera implementation bound to both capture
  // services is one device and gets one instance.
  std::map<ServiceType, std::shared_ptr<Service>> instances;
  for (const auto& [type, binding] : spec.services) {
    if (type == ServiceType::Capture2D) {
      const auto& b3 = spec.services.at(ServiceType::Capture3D);
      if (b3.plugin == binding.plugin && b3.params == binding.params) continue;
    }
    auto instance = registry_->create(type, binding.plugin);
    if (!instance) return std::unexpected(instance.error());
    const auto* impl = registry_->find(type, binding.plugin);
    const auto params = params::withDefaults(impl->schema, binding.params);
    if (auto status = (*instance)->configure(params, context_); !status)
      return fail(status.error().code, "configuring " + std::string(toKey(type)) + " '" +
                                           binding.plugin + "' failed: " + status.error().message);
    instances[type] = *instance;
    services_.push_back(*instance);
    if (plugin::isDevice(*impl))
      devices_.push_back({type, *instance, binding.plugin, plugin::deviceAddress(*impl, params)});
  }
  if (!instances.contains(ServiceType::Capture2D) && spec.services.contains(ServiceType::Capture2D))
    instances[ServiceType::Capture2D] = instances[ServiceType::Capture3D];

  auto cast = [&]<class T>(std::shared_ptr<T>& out, ServiceType type) -> Status {
    if (!instances.contains(type)) return {};
    out = std::dynamic_pointer_cast<T>(instances[type]);
    if (!out)
      return fail(ErrorCode::PluginError, "'" + spec.services.at(type).plugin + "' does not implement " +
                                              std::string(toKey(type)));
    return {};
  };
  for (auto status : {cast(capture3d_, ServiceType::Capture3D), cast(capture2d_, ServiceType::Capture2D),
                      cast(localization_, ServiceType::Localization), cast(grasping_, ServiceType::Grasping),
                      cast(planner_, ServiceType::PathPlanning), cast(robot_, ServiceType::RobotControl),
                      cast(gripper_, ServiceType::GripperControl)})
    if (!status) return status;

  truth_.reset();
  if (!cell_.part.mesh.empty()) {
    // The part model judges picks where frames carry ground truth (simulated cells) and, in any
    // cell, gives the part's size for the avoid radius below.
    if (auto truth = PickTruth::fromCell(cell_, dataDir)) truth_ = std::move(*truth);
    else log(LogLevel::Info, "picks are not judged against ground truth: " + truth.error().message);
  }
  // A tenth of the part's size tells one part from its neighbours (centres of touching parts lie
  // half a part apart or more) and keeps a part that did not move.
  avoidRadius_ = truth_ ? 0.1 * truth_->partDiameter() : 0.02;

  avoid_.clear();
  cycle_ = 0;
  consecutiveFailures_ = 0;
  agitationsWithoutPick_ = 0;
  unrecognisedInARow_ = 0;
  clock_ = 0;
  loaded_ = true;
  setState(CycleState::Idle);
  for (auto& device : devices_) setDeviceLink(device, DeviceLink::NotConnected, "not connected yet");
  return {};
}

Status PipelineRunner::connect() {
  if (!loaded_) return fail(ErrorCode::InvalidInput, "no pipeline is loaded");
  if (connected_) return {};
  for (const auto& service : services_) {
    auto device = std::find_if(devices_.begin(), devices_.end(),
                               [&](const Device& d) { return d.instance == service; });
    if (device != devices_.end()) setDeviceLink(*device, DeviceLink::Connecting, "connecting");
    if (auto status = service->connect(stopSource_.get_token()); !status) {
      if (device != devices_.end())
        setDeviceLink(*device, DeviceLink::NotConnected, status.error().message, status.error());
      disconnect();
      return status;
    }
    if (device != devices_.end()) setDeviceLink(*device, DeviceLink::Connected, "connected");
  }
  connected_ = true;
  if (auto status = robot_->setSpeedOverride(spec_.cycle.speedOverride); !status) return status;
  return {};
}

void PipelineRunner::disconnect() {
  discardCaptureAhead();
  if (!connected_) return;
  for (auto it = services_.rbegin(); it != services_.rend(); ++it) (*it)->disconnect();
  connected_ = false;
  for (auto& device : devices_)
    if (device.link != DeviceLink::NotConnected)
      setDeviceLink(device, DeviceLink::NotConnected, "disconnected");
}

void PipelineRunner::setDeviceLink(Device& device, DeviceLink link, std::string message,
                                   std::optional<Error> error) {
  device.link = link;
  Event e;
  e.type = EventType::DeviceState;
  e.device = std::string(toKey(device.type));
  e.link = link;
  e.deviceName = device.plugin + " at " + device.address;
  e.message = std::move(message);
  e.error = std::move(error);
  emit(std::move(e));
}

void PipelineRunner::noteLinkError(ServiceType type, const Error& error) {
  if (error.code != ErrorCode::NotConnected && error.code != ErrorCode::Timeout &&
      error.code != ErrorCode::NotFound)
    return;
  auto device = std::find_if(devices_.begin(), devices_.end(), [&](const Device& d) {
    return error.message.find(d.plugin) != std::string::npos;
  });
  if (device == devices_.end())
    device = std::find_if(devices_.begin(), devices_.end(),
                          [&](const Device& d) { return d.type == type; });
  if (device == devices_.end() || device->link == DeviceLink::Lost) return;
  const std::string where = device->plugin + " at " + device->address;
  std::string message;
  switch (device->type) {
    case ServiceType::RobotControl:
      message = "Robot link lost: " + where +
                " stopped answering. Check the cable and the robot program, then reset and press Start.";
      break;
    case ServiceType::GripperControl:
      message = "Gripper link lost: " + where +
                " stopped answering. Check the cable and the PLC or bus coupler, then reset and "
                "press Start.";
      break;
    default:
      message = "Camera link lost: " + where +
                " stopped answering. Check the camera's cable and power, then reset and press Start.";
      break;
  }
  setDeviceLink(*device, DeviceLink::Lost, std::move(message), error);
}

Status PipelineRunner::reconnectLostDevices() {
  for (auto& device : devices_) {
    if (device.link != DeviceLink::Lost) continue;
    setDeviceLink(device, DeviceLink::Connecting, "connecting again");
    if (auto status = device.instance->connect(stopSource_.get_token()); !status) {
      setDeviceLink(device, DeviceLink::Lost,
                    device.plugin + " at " + device.address + " still does not answer (" +
                        status.error().message + ")",
                    status.error());
      return status;
    }
    setDeviceLink(device, DeviceLink::Connected, "connected again");
  }
  return {};
}

void PipelineRunner::pause() {
  if (state_ != CycleState::Running) return;
  pauseRequested_ = true;
  setState(CycleState::Paused);
}

void PipelineRunner::resume() {
  {
    std::lock_guard lock(pauseMutex_);
    pauseRequested_ = false;
  }
  pauseChanged_.notify_all();
  if (state_ == CycleState::Paused) setState(CycleState::Running);
}

void PipelineRunner::requestStop() {
  stopRequested_ = true;
  resume();
  if (state_ == CycleState::Running) setState(CycleState::Stopping);
}

void PipelineRunner::emergencyStop() {
  stopSource_.request_stop();
  if (robot_) robot_->halt();
  if (gripper_) gripper_->halt();
  stopRequested_ = true;
  resume();
  setState(CycleState::Faulted);
  Event e;
  e.type = EventType::Fault;
  e.error = Error{ErrorCode::Aborted, "emergency stop"};
  e.message = "Emergency stop: robot and tool halted. Check the cell, then reset to continue.";
  emit(std::move(e));
}

Status PipelineRunner::reset() {
  if (state_ == CycleState::Running || state_ == CycleState::Paused)
    return fail(ErrorCode::InvalidInput, "the cell is running; stop it before a reset");
  discardCaptureAhead();  // stopped by the fault's stop token or not, it belongs to the old run
  stopSource_ = std::stop_source();
  stopRequested_ = false;
  consecutiveFailures_ = 0;
  unrecognisedInARow_ = 0;
  // A stop or fault can leave the tool holding a part (halt keeps vacuum, magnet and jaws in
  // their safe, holding state). The next cycle's grip needs an empty tool, so the operator's
  // reset releases it where the robot stands, and says so.
  if (connected_ && gripper_) {
    if (auto tool = gripper_->state(); tool && tool->holding) {
      const std::string part =
          tool->heldObjectId >= 0 ? "part " + std::to_string(tool->heldObjectId) : "a part";
      auto released = gripper_->command({ToolAction::Release}, stopSource_.get_token());
      if (!released) {
        const std::string message = "the tool still holds " + part +
                                    " after the stop and could not release it (" +
                                    released.error().message +
                                    "); take the part off the tool by hand, then reset again";
        log(LogLevel::Error, message);
        return fail(released.error().code, message);
      }
      clock_ += released->durationSeconds;
      log(LogLevel::Warning, "reset: the tool held " + part +
                                 " when the cell stopped; it was released where the robot stands."
                                 " Check that it fell clear before the next cycle");
    }
  }
  setState(CycleState::Idle);
  return {};
}

Status PipelineRunner::setSpeedOverride(double percent) {
  if (!robot_) return fail(ErrorCode::NotConnected, "no pipeline is loaded; load one before setting the speed");
  return robot_->setSpeedOverride(percent);
}

bool PipelineRunner::waitIfPaused() {
  std::unique_lock lock(pauseMutex_);
  pauseChanged_.wait(lock, [&] { return !pauseRequested_.load() || stopSource_.stop_requested(); });
  return !stopSource_.stop_requested();
}

void PipelineRunner::fault(CycleReport& report, const Error& error, const std::string& whatToDo) {
  report.outcome = CycleOutcome::Faulted;
  report.message = error.describe();
  Event e;
  e.type = EventType::Fault;
  e.error = error;
  e.message = error.message + ". " + whatToDo;
  setState(CycleState::Faulted);
  emit(std::move(e));
}

Result<Frame> PipelineRunner::captureFrame(std::stop_token stop) {
  auto frame = capture3d_->capture3D(stop);
  if (!frame && frame.error().code == ErrorCode::Timeout) {
    log(LogLevel::Warning, "capture timed out, retrying once: " + frame.error().message);
    frame = capture3d_->capture3D(stop);
  }
  if (frame && capture2d_ && capture2d_.get() != dynamic_cast<Capture2D*>(capture3d_.get())) {
    auto image = capture2d_->capture2D(stop);
    if (!image) return std::unexpected(image.error());
    frame->gray = std::move(image->gray);
    frame->acquisitionSeconds += image->acquisitionSeconds;
  }
  return frame;
}

void PipelineRunner::startCaptureAhead() {
  discardCaptureAhead();
  ahead_ = std::async(std::launch::async, [this, stop = stopSource_.get_token()] {
    onCaptureAheadThread = true;
    AheadPerception ahead;
    auto start = Clock::now();
    ahead.frame = captureFrame(stop);
    ahead.captureSeconds = secondsSince(start);
    if (ahead.frame) {
      start = Clock::now();
      ahead.poses = localization_->localize(*ahead.frame, stop);
      ahead.localizationSeconds = secondsSince(start);
    }
    return ahead;
  });
}

void PipelineRunner::discardCaptureAhead() {
  if (ahead_.valid()) ahead_.get();
  flushDeferredLogs();
}

void PipelineRunner::flushDeferredLogs() {
  std::vector<std::pair<LogLevel, std::string>> lines;
  {
    std::lock_guard lock(deferredMutex_);
    lines.swap(deferredLogs_);
  }
  for (const auto& [level, message] : lines) log(level, message);
}

bool PipelineRunner::perceive(CycleContext& ctx) {
  setActivity(Activity::Capturing);
  lastExplanation_.clear();  // the ahead localization's lines are flushed below
  Result<Frame> frame = fail(ErrorCode::Internal, "no capture");
  if (ahead_.valid()) {
    auto ahead = ahead_.get();
    flushDeferredLogs();
    // An ahead capture that a stop cut short is no frame of this cycle: capture anew.
    if (ahead.frame || ahead.frame.error().code != ErrorCode::Aborted) {
      frame = std::move(ahead.frame);
      ctx.report.capturedAhead = true;
      ctx.report.compute.capture = ahead.captureSeconds;
      ctx.aheadPoses = std::move(ahead.poses);
      ctx.aheadLocalizationSeconds = ahead.localizationSeconds;
    }
  }
  if (!ctx.report.capturedAhead) {
    const auto start = Clock::now();
    frame = captureFrame(stopSource_.get_token());
    ctx.report.compute.capture = secondsSince(start);
  }
  if (!frame) {
    if (frame.error().code == ErrorCode::Aborted) {
      ctx.report.outcome = CycleOutcome::Aborted;
      return false;
    }
    noteLinkError(ServiceType::Capture3D, frame.error());
    fault(ctx.report, frame.error(), "Check the camera's connection and trigger, then reset.");
    return false;
  }
  ctx.report.acquisitionSeconds = frame->acquisitionSeconds;
  ctx.frame = std::make_shared<const Frame>(std::move(*frame));
  Event e;
  e.type = EventType::FrameCaptured;
  e.frame = ctx.frame;
  emit(std::move(e));
  return true;
}

bool PipelineRunner::localize(CycleContext& ctx) {
  setActivity(Activity::Localizing);
  Result<std::vector<ObjectPose>> poses;
  if (ctx.aheadPoses) {
    poses = std::move(*ctx.aheadPoses);
    ctx.report.compute.localization = ctx.aheadLocalizationSeconds;
    // The perception ran while the previous cycle's robot finished out of view.
    ctx.report.hiddenPerceptionSeconds =
        std::min(aheadOverlapSeconds_, ctx.report.acquisitionSeconds + ctx.report.compute.capture +
                                           ctx.report.compute.localization);
  } else {
    const auto start = Clock::now();
    poses = localization_->localize(*ctx.frame, stopSource_.get_token());
    ctx.report.compute.localization = secondsSince(start);
  }
  if (!poses) {
    if (poses.error().code == ErrorCode::Aborted) {
      ctx.report.outcome = CycleOutcome::Aborted;
      return false;
    }
    fault(ctx.report, poses.error(), "Check the localization parameters and the captured frame.");
    return false;
  }
  ctx.poses = std::move(*poses);
  ctx.report.posesFound = static_cast<int>(ctx.poses.size());
  Event e;
  e.type = EventType::PosesFound;
  e.poses = ctx.poses;
  e.frame = ctx.frame;
  emit(std::move(e));
  if (ctx.poses.empty()) {
    classifyEmptyFrame(ctx);
    return false;
  }
  return true;
}

void PipelineRunner::classifyEmptyFrame(CycleContext& ctx) {
  if (!(cell_.bin.innerSize.minCoeff() > 0)) {
    ctx.report.outcome = CycleOutcome::BinEmpty;
    ctx.report.message = "no part found (the cell has no bin to check the frame against)";
    return;
  }
  perception::OccupancyOptions options;
  options.minArea = spec_.unrecognised.minAreaCm2 * 1e-4;
  const auto occupancy = perception::measureBinOccupancy(*ctx.frame, cell_.bin, options);
  if (occupancy.measured && !occupancy.occupied) {
    ctx.report.outcome = CycleOutcome::BinEmpty;
    ctx.report.message = "no part found and the bin floor is clear: " + occupancy.describe();
    return;
  }
  ctx.report.outcome = CycleOutcome::PartsUnrecognised;
  ctx.report.message =
      occupancy.measured
          ? "parts present but not recognised: the localizer found none, yet " + occupancy.describe()
          : "parts present or not, the frame cannot tell: " + occupancy.describe() +
                " (check the camera's exposure and the camera and bin poses)";
  // What the localizer says of its empty answer: which check rejected its best pose.
  if (!lastExplanation_.empty()) ctx.report.message += "; " + lastExplanation_;
  log(LogLevel::Warning, ctx.report.message);
}

void PipelineRunner::recoverUnrecognised(CycleReport& report) {
  const auto& policy = spec_.unrecognised;
  ++unrecognisedInARow_;
  const bool attemptsLeft = unrecognisedInARow_ <= policy.maxAttempts;
  if (attemptsLeft && policy.action == UnrecognisedAction::Shake) agitateBin(report);
  if (attemptsLeft && policy.action == UnrecognisedAction::CaptureAgain) {
    report.message += formatText("; capturing again (%d of %d)", unrecognisedInARow_, policy.maxAttempts);
    return;
  }
  if (report.agitated) return;
  const std::string why =
      policy.action == UnrecognisedAction::Stop
          ? "recovery.unrecognised_parts.action is 'stop'"
          : formatText("%d cycles in a row saw parts that the localizer did not find",
                       unrecognisedInARow_);
  fault(report, {ErrorCode::NotFound, report.message + " (" + why + ")"},
        "Look at the bin: replay the recorded frame to tune the localization, or take the parts "
        "out by hand, then reset.");
}

void PipelineRunner::avoidPart(const CycleContext& ctx, std::int64_t id) {
  for (const auto& pose : ctx.poses)
    if (pose.id == id) avoid_.push_back(pose.pose.translation());
}

std::set<std::int64_t> PipelineRunner::avoidedIds(const std::vector<ObjectPose>& poses) const {
  std::set<std::int64_t> ids;
  for (const auto& pose : poses)
    if (std::any_of(avoid_.begin(), avoid_.end(), [&](const Eigen::Vector3d& p) {
          return (p - pose.pose.translation()).norm() < avoidRadius_;
        }))
      ids.insert(pose.id);
  return ids;
}

void PipelineRunner::judgePick(CycleContext& ctx, std::optional<std::int64_t> gripped) {
  if (!truth_) return;
  const auto localized = std::find_if(ctx.poses.begin(), ctx.poses.end(), [&](const ObjectPose& o) {
    return o.id == ctx.grasp->objectId;
  });
  if (localized == ctx.poses.end()) return;
  const auto verdict = truth_->judge(*ctx.frame, localized->pose, gripped);
  if (!verdict) return;
  ctx.report.judged = true;
  ctx.report.wrongPick = verdict->wrong;
  ctx.report.truth = verdict->why;
  if (verdict->wrong) log(LogLevel::Warning, "wrong pick: " + verdict->why);
}

Result<std::vector<PipelineRunner::PlannedStep>> PipelineRunner::planSequence(
    const Grasp& grasp, const std::vector<double>& start, const PointCloud* sceneCloud,
    double& planSeconds) {
  // The steps' goals and requests are pipeline scripts' too (engine/pipeline/step_planning).
  auto planned = planSteps(*planner_, spec_.steps, grasp, start, cell_, spec_.cycle, sceneCloud,
                           stopSource_.get_token(), planSeconds);
  if (!planned) return std::unexpected(planned.error());
  std::vector<PlannedStep> plan;
  for (auto& p : *planned) plan.push_back({p.step, std::move(p.trajectory)});
  return plan;
}

bool PipelineRunner::chooseGrasp(CycleContext& ctx) {
  setActivity(Activity::Grasping);
  auto state = robot_->jointState();
  if (!state) {
    noteLinkError(ServiceType::RobotControl, state.error());
    fault(ctx.report, state.error(), "Check the robot controller link, then reset.");
    return false;
  }
  GraspRequest request;
  request.frame = ctx.frame.get();
  request.objects = ctx.poses;
  const auto avoided = avoidedIds(ctx.poses);
  request.avoidObjectIds = avoided;
  request.robotState = *state;
  const auto start = Clock::now();
  lastWarning_.clear();
  auto grasps = grasping_->computeGrasps(request, stopSource_.get_token());
  ctx.report.compute.grasping = secondsSince(start);
  if (!grasps) {
    if (grasps.error().code == ErrorCode::Aborted) {
      ctx.report.outcome = CycleOutcome::Aborted;
      return false;
    }
    fault(ctx.report, grasps.error(), "Check the grasping parameters and the part's grasp points.");
    return false;
  }

  setActivity(Activity::Planning);
  ctx.worldCloud = toWorld(*ctx.frame);
  std::set<std::int64_t> tried;
  // An empty answer: the grasping service's own warning says which check rejected what.
  std::string lastFailure = lastWarning_.empty() ? "no grasp candidate for the found parts"
                                                 : lastWarning_;
  for (const auto& grasp : *grasps) {
    if (ctx.report.graspsConsidered >= spec_.cycle.maxGraspAttempts) break;
    if (avoided.contains(grasp.objectId)) continue;
    ++ctx.report.graspsConsidered;
    tried.insert(grasp.objectId);
    auto plan = planSequence(grasp, state->positions, &ctx.worldCloud, ctx.report.compute.planning);
    if (plan) {
      ctx.grasp = grasp;
      ctx.plan = std::move(*plan);
      Event e;
      e.type = EventType::GraspChosen;
      e.grasp = grasp;
      emit(std::move(e));
      for (const auto& planned : ctx.plan) {
        Event t;
        t.type = EventType::TrajectoryPlanned;
        t.step = planned.step->name;
        t.trajectory = planned.trajectory;
        emit(std::move(t));
      }
      return true;
    }
    if (plan.error().code == ErrorCode::Aborted) {
      ctx.report.outcome = CycleOutcome::Aborted;
      return false;
    }
    lastFailure = "part " + std::to_string(grasp.objectId) + ": " + plan.error().describe();
    log(LogLevel::Info, "grasp rejected by planning, " + lastFailure);
  }
  // Parts none of whose grasps could be planned are not tried again in this run.
  for (const auto id : tried) avoidPart(ctx, id);
  ctx.report.outcome = CycleOutcome::NoGrasp;
  ctx.report.message = "no plannable grasp (" + std::to_string(ctx.report.graspsConsidered) +
                       " tried); last: " + lastFailure;
  return false;
}

bool PipelineRunner::act(CycleContext& ctx) {
  const auto objectId = ctx.grasp->objectId;
  bool carrying = false;
  for (const auto& planned : ctx.plan) {
    if (!waitIfPaused()) {
      ctx.report.outcome = CycleOutcome::Aborted;
      ctx.report.message = "aborted during step '" + planned.step->name + "'";
      return false;
    }
    const auto& step = *planned.step;
    setActivity(step.target == StepTarget::Pick ? Activity::Picking
                : step.target == StepTarget::Drop ? Activity::Dropping
                                                  : Activity::Moving);
    auto executed = robot_->execute(*planned.trajectory, stopSource_.get_token());
    if (!executed) {
      if (executed.error().code == ErrorCode::Aborted) {
        ctx.report.outcome = CycleOutcome::Aborted;
        ctx.report.message = "aborted during step '" + step.name + "'";
        return false;
      }
      noteLinkError(ServiceType::RobotControl, executed.error());
      fault(ctx.report, executed.error(),
            "The robot stopped during '" + step.name + "'. Check the robot, move it clear, then reset.");
      return false;
    }
    ctx.report.motionSeconds += executed->durationSeconds;
    clock_ += executed->durationSeconds;

    // While carrying, check after every motion that the part is still there.
    if (carrying) {
      auto tool = gripper_->state();
      if (tool && !tool->holding) {
        avoidPart(ctx, objectId);
        ctx.report.outcome = CycleOutcome::PickFailed;
        ctx.report.message = "part " + std::to_string(objectId) + " was lost during '" + step.name + "'";
        Event e;
        e.type = EventType::Fault;
        e.error = Error{ErrorCode::LostPart, ctx.report.message};
        e.message = ctx.report.message + ". It fell back; the cell goes on with the next cycle.";
        emit(std::move(e));
        return false;
      }
    }

    if (step.viewClear && captureAheadActive_ && !stopRequested_ && ctx.viewClearedAt < 0) {
      ctx.viewClearedAt = ctx.report.motionSeconds + ctx.report.toolSeconds;
      startCaptureAhead();
    }

    double toolSeconds = 0;
    if (step.tool != StepTool::None) {
      ToolCommand command;
      command.action = step.tool == StepTool::Grip ? ToolAction::Grip : ToolAction::Release;
      auto result = gripper_->command(command, stopSource_.get_token());
      if (!result) {
        if (result.error().code == ErrorCode::LostPart) {
          if (step.tool == StepTool::Grip) judgePick(ctx, std::nullopt);
          // Nothing was gripped: release to be safe, avoid this part, go on next cycle.
          (void)gripper_->command({ToolAction::Release}, stopSource_.get_token());
          avoidPart(ctx, objectId);
          ctx.report.outcome = CycleOutcome::PickFailed;
          ctx.report.message = "grip failed on part " + std::to_string(objectId) + ": " + result.error().message;
          Event e;
          e.type = EventType::Fault;
          e.error = result.error();
          e.message = result.error().message + ". The part is skipped; the cell goes on.";
          emit(std::move(e));
          return false;
        }
        noteLinkError(ServiceType::GripperControl, result.error());
        fault(ctx.report, result.error(), "Check the gripper's supply and connection, then reset.");
        return false;
      }
      toolSeconds = result->durationSeconds;
      carrying = step.tool == StepTool::Grip;
      if (carrying)
        judgePick(ctx, result->state.holding && result->state.heldObjectId >= 0
                           ? std::optional<std::int64_t>(result->state.heldObjectId)
                           : std::nullopt);
    }
    ctx.report.toolSeconds += toolSeconds;
    clock_ += toolSeconds;

    Event e;
    e.type = EventType::StepExecuted;
    e.step = step.name;
    e.seconds = executed->durationSeconds + toolSeconds;
    emit(std::move(e));
  }
  if (ctx.viewClearedAt >= 0)
    aheadOverlapSeconds_ = ctx.report.motionSeconds + ctx.report.toolSeconds - ctx.viewClearedAt;
  ctx.report.outcome = CycleOutcome::Picked;
  ctx.report.pickedObject = objectId;
  ctx.report.message = "picked part " + std::to_string(objectId);
  return true;
}

CycleReport PipelineRunner::runCycle() {
  CycleContext ctx;
  if (!loaded_) {
    ctx.report.message = "no pipeline is loaded";
    return ctx.report;
  }
  if (state_ == CycleState::Faulted) {
    ctx.report.message = "the cell is faulted; reset it first";
    return ctx.report;
  }
  if (!connected_) {
    if (auto status = connect(); !status) {
      fault(ctx.report, status.error(), "Check the service connections, then reset.");
      return ctx.report;
    }
  } else if (auto status = reconnectLostDevices(); !status) {
    fault(ctx.report, status.error(), "Check the device's cable and power, then reset and press Start.");
    return ctx.report;
  }
  ++cycle_;
  ctx.report.cycle = cycle_;
  if (state_ == CycleState::Idle) setState(CycleState::Running);
  Event started;
  started.type = EventType::CycleStarted;
  emit(std::move(started));

  const bool picked = waitIfPaused() && perceive(ctx) && localize(ctx) && chooseGrasp(ctx) && act(ctx);
  if (!picked && ctx.report.outcome == CycleOutcome::Picked) ctx.report.outcome = CycleOutcome::Aborted;
  // A capture ahead started in a cycle that then failed would show a pile the failure may
  // have changed (a part fallen back): only a picked cycle hands its capture on.
  if (!picked) discardCaptureAhead();
  // Sensor and compute time not hidden behind the previous cycle's motion.
  const double sensorAndComputeSeconds = ctx.report.acquisitionSeconds +
                                         ctx.report.compute.total() -
                                         ctx.report.hiddenPerceptionSeconds;
  clock_ += sensorAndComputeSeconds;
  if (simulation_) simulation_->advanceClock(sensorAndComputeSeconds);

  if (ctx.report.outcome == CycleOutcome::NoGrasp && ctx.report.graspsConsidered == 0)
    agitateBin(ctx.report);
  if (ctx.report.outcome == CycleOutcome::PartsUnrecognised) recoverUnrecognised(ctx.report);

  if (ctx.report.outcome == CycleOutcome::Picked || ctx.report.outcome == CycleOutcome::BinEmpty) {
    consecutiveFailures_ = 0;
    agitationsWithoutPick_ = 0;
    unrecognisedInARow_ = 0;
  } else if (!ctx.report.agitated && (ctx.report.outcome == CycleOutcome::NoGrasp ||
                                      ctx.report.outcome == CycleOutcome::PickFailed)) {
    ++consecutiveFailures_;  // a shake is a recovery with its own limit, not a failure
  }
  setActivity(Activity::None);
  Event finished;
  finished.type = EventType::CycleFinished;
  finished.message = std::string(toString(ctx.report.outcome)) +
                     (ctx.report.message.empty() ? "" : ": " + ctx.report.message);
  emit(std::move(finished));
  if (consecutiveFailures_ >= spec_.cycle.maxConsecutiveFailures && state_ != CycleState::Faulted) {
    fault(ctx.report,
          {ErrorCode::PlanningFailed, std::to_string(consecutiveFailures_) +
                                          " cycles in a row failed; the last: " +
                                          std::string(toString(ctx.report.outcome)) +
                                          (ctx.report.message.empty() ? "" : ", " + ctx.report.message)},
          "Check the grasp points, the bin position and the robot's reach, then reset.");
  }
  return ctx.report;
}

void PipelineRunner::agitateBin(CycleReport& report) {
  if (!spec_.agitation || state_ == CycleState::Faulted || stopRequested_) return;
  const auto& agitation = *spec_.agitation;
  if (agitationsWithoutPick_ >= agitation.maxAttempts) {
    report.message += "; the bin was shaken " + std::to_string(agitationsWithoutPick_) +
                      " times without a pick: take the parts out by hand";
    return;
  }
  if (auto on = robot_->setOutput(agitation.output, true); !on) {
    log(LogLevel::Warning, "cannot shake the bin: " + on.error().describe() +
                               ". Check recovery.agitate_bin.output against the robot controller.");
    return;
  }
  // The vibrator runs for the pulse on the cell's clock: simulated in a virtual cell, waited
  // out (stop honoured) with real hardware.
  if (simulation_) {
    simulation_->advanceClock(agitation.pulseSeconds);
  } else {
    const auto until = Clock::now() + std::chrono::duration<double>(agitation.pulseSeconds);
    while (Clock::now() < until && !stopSource_.stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (auto off = robot_->setOutput(agitation.output, false); !off)
    log(LogLevel::Warning, "the bin vibrator output '" + agitation.output +
                               "' did not switch off: " + off.error().describe());
  ++agitationsWithoutPick_;
  consecutiveFailures_ = 0;  // a new pile; the shakes have their own limit
  clock_ += agitation.pulseSeconds;
  report.agitationSeconds = agitation.pulseSeconds;
  report.agitated = true;
  avoid_.clear();  // the parts moved: the ones that failed may be pickable now
  report.message += "; shook the bin (" + std::to_string(agitationsWithoutPick_) + " of " +
                    std::to_string(agitation.maxAttempts) + ")";
  log(LogLevel::Info, "no part had a grasp left: shook the bin for " +
                          formatText("%.1f s", agitation.pulseSeconds) + " through output '" +
                          agitation.output + "'");
}

RunReport PipelineRunner::run(int maxCycles, const std::function<void(const CycleReport&)>& onCycle) {
  RunReport run;
  stopRequested_ = false;
  captureAheadActive_ = spec_.cycle.captureAhead;
  while (maxCycles <= 0 || static_cast<int>(run.cycles.size()) < maxCycles) {
    if (stopRequested_) {
      run.endReason = "stopped by the operator";
      break;
    }
    auto report = runCycle();
    if (onCycle) onCycle(report);
    run.cycles.push_back(report);
    if (report.outcome == CycleOutcome::Picked) ++run.picks;
    if (report.outcome == CycleOutcome::PartsUnrecognised) ++run.unrecognisedCycles;
    if (report.wrongPick) ++run.wrongPicks;
    if (report.agitated)
      ++run.agitations;
    else if (report.outcome == CycleOutcome::NoGrasp || report.outcome == CycleOutcome::PickFailed)
      ++run.failedCycles;
    if (report.outcome == CycleOutcome::BinEmpty) {
      run.binEmpty = true;
      run.endReason = "the bin is empty";
      break;
    }
    if (report.outcome == CycleOutcome::NoGrasp && report.graspsConsidered == 0 &&
        !report.agitated) {
      // Every part found failed before: another cycle would see the same pile.
      run.endReason = "no pickable part left: " + std::to_string(report.posesFound) +
                      " part(s) remain, all failed earlier in this run";
      break;
    }
    if (report.outcome == CycleOutcome::Aborted) {
      run.endReason = "aborted: " + report.message;
      break;
    }
    if (state_ == CycleState::Faulted) {
      run.endReason = "faulted: " + report.message;
      break;
    }
  }
  // A frame captured ahead for a cycle that will not run now would be stale by the next start.
  captureAheadActive_ = false;
  discardCaptureAhead();
  if (run.endReason.empty()) run.endReason = "cycle limit reached";
  if (simulation_ && !simulation_->parts().empty()) {
    run.partsLeft = static_cast<int>(simulation_->partsInBin());
    if (run.binEmpty && *run.partsLeft > 0)
      run.endReason += formatText(" (yet the simulation has %d part(s) in the bin that neither the "
                                  "localizer nor the floor check saw)",
                                  *run.partsLeft);
  }
  if (state_ != CycleState::Faulted) setState(CycleState::Idle);
  return run;
}

}  // namespace pdk::pipeline
