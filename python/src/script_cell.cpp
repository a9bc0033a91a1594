// pickingdk.ScriptCell: what a pipeline script (an archive's pipeline.py) drives the cell with.
// The services are the archive's own (pipeline.json's bindings, configured in its cell, one
// simulated cell they share); the steps are the runner's vocabulary: capture, localize, grasp,
// plan (every action step of pipeline.json for one grasp, engine/pipeline/step_planning), move,
// tool, and cycle events. Every engine call releases the GIL.

#include <chrono>

#include <pybind11/stl.h>

#include "engine/cell/cell_json.hpp"
#include "engine/pipeline/events.hpp"
#include "engine/pipeline/reports.hpp"
#include "engine/pipeline/step_planning.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/services.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"
#include "python/src/script_cell.hpp"

namespace pdk::python {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The scene cloud in the world frame, for the planner's obstacles.
PointCloud toWorld(const Frame& frame) {
  PointCloud world;
  const Eigen::Isometry3f t = frame.worldFromCamera.cast<float>();
  for (const auto& p : frame.cloud.points)
    if (p.allFinite()) world.points.push_back(t * p);
  world.width = world.points.size();
  world.height = 1;
  return world;
}

py::dict graspDict(const Grasp& g) {
  py::dict d;
  d["object_id"] = g.objectId;
  d["grasp_point"] = g.graspPointIndex;
  d["tcp_pose"] = poseToArray(g.tcpPose);
  d["part_in_tcp"] = poseToArray(g.partInTcp);
  d["approach_distance"] = g.approachDistance;
  d["score"] = g.score;
  return d;
}

Grasp graspFrom(const py::handle& object) {
  if (!py::isinstance<py::dict>(object))
    raise({ErrorCode::InvalidInput, "a grasp is a dict as grasp() returns it"});
  const auto d = object.cast<py::dict>();
  for (const auto* key : {"tcp_pose", "part_in_tcp", "object_id"})
    if (!d.contains(key))
      raise({ErrorCode::InvalidInput,
             std::string("a grasp needs '") + key + "' (use a grasp as grasp() returns it)"});
  Grasp g;
  g.tcpPose = poseFromArray(d["tcp_pose"], "tcp_pose");
  g.partInTcp = poseFromArray(d["part_in_tcp"], "part_in_tcp");
  g.objectId = d["object_id"].cast<std::int64_t>();
  if (d.contains("approach_distance")) g.approachDistance = d["approach_distance"].cast<double>();
  if (d.contains("score")) g.score = d["score"].cast<double>();
  if (d.contains("grasp_point")) g.graspPointIndex = d["grasp_point"].cast<int>();
  return g;
}

}  // namespace

ScriptCell::ScriptCell(std::shared_ptr<ArchiveHandle> archive, std::optional<std::uint64_t> seed,
                       py::object onEvent)
    : archive_(std::move(archive)), spec_(archive_->loaded.pipeline), onEvent_(std::move(onEvent)) {
  if (seed) spec_.cycle.seed = *seed;
  cell_ = std::make_shared<cell::Cell>(archive_->loaded.cell);
  context_.cell = cell_.get();
  context_.dataDir = archive_->loaded.dataDir;
  context_.simulation = archive_->simulation;
  context_.seed = spec_.cycle.seed;
  context_.log = [log = log_](LogLevel level, const std::string& line) { log->add(level, line); };
  if (!cell_->robot.urdf.empty())
    robot_ = unwrap(withoutGil([&] { return robot::loadRobotModel(*cell_, context_.dataDir); }));
  context_.robot = robot_;

  for (const auto& [type, binding] : spec_.services) {
    // One camera implementation bound to both captures is one device, as in the runner.
    if (type == ServiceType::Capture2D) {
      const auto& b3 = spec_.services.at(ServiceType::Capture3D);
      if (b3.plugin == binding.plugin && b3.params == binding.params) continue;
    }
    const auto* impl = registry()->find(type, binding.plugin);
    if (!impl)
      raise({ErrorCode::NotFound, "pipeline.json binds " + std::string(toKey(type)) + " to '" +
                                      binding.plugin + "', which is not loaded"});
    auto handle = std::make_shared<ServiceHandle>();
    handle->type = type;
    handle->name = binding.plugin;
    handle->archive = archive_;
    handle->cell = cell_;
    handle->robot = robot_;
    handle->log = log_;
    handle->service = unwrap(registry()->create(type, binding.plugin));
    const auto params = params::withDefaults(impl->schema, binding.params);
    auto configured = withoutGil([&] { return handle->service->configure(params, context_); });
    if (!configured)
      raise({configured.error().code, "configuring " + std::string(toKey(type)) + " '" +
                                          binding.plugin + "' failed: " +
                                          configured.error().message});
    std::stop_source stop;
    unwrap(withoutGil([&] { return handle->service->connect(stop.get_token()); }));
    handle->connected = true;
    services_[type] = handle;
  }
  if (spec_.services.contains(ServiceType::Capture2D) && !services_.contains(ServiceType::Capture2D))
    services_[ServiceType::Capture2D] = services_.at(ServiceType::Capture3D);
}

ScriptCell::~ScriptCell() { close(); }

void ScriptCell::close() {
  for (auto& [type, handle] : services_)
    if (handle && handle->connected) {
      withoutGil([&] { handle->service->disconnect(); return 0; });
      handle->connected = false;
    }
}

void ScriptCell::halt() {
  if (auto* robot = find<RobotControl>(ServiceType::RobotControl))
    withoutGil([&] { robot->halt(); return 0; });
  if (auto* tool = find<GripperControl>(ServiceType::GripperControl))
    withoutGil([&] { tool->halt(); return 0; });
}

template <class Interface>
Interface* ScriptCell::find(ServiceType type) {
  const auto it = services_.find(type);
  if (it == services_.end() || !it->second->connected) return nullptr;
  return dynamic_cast<Interface*>(it->second->service.get());
}

template <class Interface>
Interface& ScriptCell::need(ServiceType type, const char* step) {
  auto* service = find<Interface>(type);
  if (!service)
    raise({ErrorCode::NotConnected, std::string(step) + "() needs the " +
                                        std::string(toKey(type)) +
                                        " service: bind it in pipeline.json (or the cell was "
                                        "closed)"});
  return *service;
}

std::shared_ptr<ServiceHandle> ScriptCell::service(const std::string& key) {
  const auto type = unwrap(serviceTypeFromKey(key));
  const auto it = services_.find(type);
  if (it == services_.end())
    raise({ErrorCode::NotFound, "pipeline.json binds no " + key + " service"});
  return it->second;
}

void ScriptCell::emit(const std::string& type, const std::string& message, py::dict extra) {
  flushLog();
  if (onEvent_.is_none()) return;
  extra["type"] = type;
  extra["cycle"] = cycle_;
  extra["sim_time"] = clock_;
  extra["message"] = message;
  onEvent_(extra);
}

void ScriptCell::flushLog() {
  if (onEvent_.is_none()) {
    (void)log_->take();
    return;
  }
  for (const auto& [level, line] : log_->take()) {
    py::dict d;
    d["type"] = "log";
    d["cycle"] = cycle_;
    d["sim_time"] = clock_;
    d["level"] = levelName(level);
    d["message"] = line;
    onEvent_(d);
  }
}

void ScriptCell::beginCycle() {
  if (inCycle_) endCycle("aborted", "a new cycle began before this one ended");
  ++cycle_;
  inCycle_ = true;
  emit("cycle_started", "", {});
}

void ScriptCell::endCycle(const std::string& outcome, const std::string& message) {
  std::optional<pipeline::CycleOutcome> known;
  std::string names;
  for (auto o : {pipeline::CycleOutcome::Picked, pipeline::CycleOutcome::BinEmpty,
                 pipeline::CycleOutcome::PartsUnrecognised, pipeline::CycleOutcome::NoGrasp,
                 pipeline::CycleOutcome::PickFailed, pipeline::CycleOutcome::Aborted,
                 pipeline::CycleOutcome::Faulted}) {
    names += (names.empty() ? "" : ", ") + std::string(pipeline::toString(o));
    if (pipeline::toString(o) == outcome) known = o;
  }
  if (!known)
    raise({ErrorCode::InvalidInput, "end_cycle: '" + outcome + "' is no cycle outcome; use one of " +
                                        names});
  if (!inCycle_) raise({ErrorCode::InvalidInput, "end_cycle: no cycle began (call begin_cycle())"});
  inCycle_ = false;
  outcomes_.push_back(outcome);
  if (*known == pipeline::CycleOutcome::Picked) ++picks_;
  emit("cycle_finished", outcome + (message.empty() ? "" : ": " + message), {});
}

std::shared_ptr<Frame> ScriptCell::capture() {
  auto& camera = need<Capture3D>(ServiceType::Capture3D, "capture");
  std::stop_source stop;
  const auto start = Clock::now();
  auto frame = withoutGil([&] { return camera.capture3D(stop.get_token()); });
  if (!frame) raise(frame.error());
  // A separate 2D camera adds its image, as the runner's capture does.
  auto* camera2d = find<Capture2D>(ServiceType::Capture2D);
  if (camera2d && services_.at(ServiceType::Capture2D) != services_.at(ServiceType::Capture3D)) {
    auto image = withoutGil([&] { return camera2d->capture2D(stop.get_token()); });
    if (!image) raise(image.error());
    frame->gray = std::move(image->gray);
  }
  computeSeconds_ += secondsSince(start);
  clock_ += frame->acquisitionSeconds;
  auto shared = std::make_shared<Frame>(std::move(*frame));
  lastFrame_ = shared;
  py::dict extra;
  extra["frame"] = py::cast(shared);
  emit("frame_captured", "", extra);
  return shared;
}

py::list ScriptCell::localize(const std::shared_ptr<Frame>& frame) {
  auto& localizer = need<Localization>(ServiceType::Localization, "localize");
  std::stop_source stop;
  const auto start = Clock::now();
  auto poses = withoutGil([&] { return localizer.localize(*frame, stop.get_token()); });
  computeSeconds_ += secondsSince(start);
  if (!poses) raise(poses.error());
  py::list list;
  for (const auto& p : *poses) list.append(objectPoseToDict(p));
  py::dict extra;
  extra["poses"] = list;
  emit("poses_found", std::to_string(poses->size()) + " poses", extra);
  return list;
}

py::list ScriptCell::grasp(const std::shared_ptr<Frame>& frame, const py::list& poses,
                           const std::vector<std::int64_t>& avoid) {
  auto& grasping = need<Grasping>(ServiceType::Grasping, "grasp");
  GraspRequest request;
  request.frame = frame.get();
  for (const auto& p : poses) request.objects.push_back(objectPoseFromDict(p));
  request.avoidObjectIds.insert(avoid.begin(), avoid.end());
  if (auto* robot = find<RobotControl>(ServiceType::RobotControl)) {
    auto state = withoutGil([&] { return robot->jointState(); });
    if (!state) raise(state.error());
    request.robotState = *state;
  }
  std::stop_source stop;
  const auto start = Clock::now();
  auto grasps = withoutGil([&] { return grasping.computeGrasps(request, stop.get_token()); });
  computeSeconds_ += secondsSince(start);
  if (!grasps) raise(grasps.error());
  py::list list;
  for (const auto& g : *grasps) list.append(graspDict(g));
  return list;
}

std::vector<std::shared_ptr<ScriptStep>> ScriptCell::plan(const py::object& graspObject,
                                                          const std::shared_ptr<Frame>& frame) {
  auto& planner = need<PathPlanning>(ServiceType::PathPlanning, "plan");
  auto& robot = need<RobotControl>(ServiceType::RobotControl, "plan");
  const Grasp grasp = graspFrom(graspObject);
  const auto scene = frame ? frame : lastFrame_;
  auto state = withoutGil([&] { return robot.jointState(); });
  if (!state) raise(state.error());
  const PointCloud world = scene ? toWorld(*scene) : PointCloud{};
  std::stop_source stop;
  double seconds = 0;
  auto planned = withoutGil([&] {
    return pipeline::planSteps(planner, spec_.steps, grasp, state->positions, *cell_, spec_.cycle,
                               scene ? &world : nullptr, stop.get_token(), seconds);
  });
  computeSeconds_ += seconds;
  if (!planned) raise(planned.error());
  std::vector<std::shared_ptr<ScriptStep>> steps;
  for (auto& p : *planned) {
    auto step = std::make_shared<ScriptStep>();
    step->step = *p.step;
    step->trajectory = p.trajectory;
    step->objectId = grasp.objectId;
    steps.push_back(step);
  }
  py::dict extra;
  extra["grasp"] = graspDict(grasp);
  emit("grasp_chosen", "part " + std::to_string(grasp.objectId), extra);
  return steps;
}

py::dict ScriptCell::move(const ScriptStep& step) {
  auto& robot = need<RobotControl>(ServiceType::RobotControl, "move");
  std::stop_source stop;
  auto executed = withoutGil([&] { return robot.execute(*step.trajectory, stop.get_token()); });
  if (!executed)
    raise({executed.error().code, "step '" + step.step.name + "': " + executed.error().message});
  clock_ += executed->durationSeconds;
  py::dict d;
  d["seconds"] = executed->durationSeconds;
  d["joints"] = executed->finalState.positions;
  py::dict extra;
  extra["step"] = step.step.name;
  extra["seconds"] = executed->durationSeconds;
  emit("step_executed", step.step.name, extra);
  return d;
}

py::object ScriptCell::tool(const ScriptStep& step) {
  if (step.step.tool == pipeline::StepTool::None) return py::none();
  auto& gripper = need<GripperControl>(ServiceType::GripperControl, "tool");
  ToolCommand command;
  command.action = step.step.tool == pipeline::StepTool::Grip ? ToolAction::Grip : ToolAction::Release;
  std::stop_source stop;
  auto result = withoutGil([&] { return gripper.command(command, stop.get_token()); });
  if (!result)
    raise({result.error().code, "step '" + step.step.name + "': " + result.error().message});
  clock_ += result->durationSeconds;
  py::dict d;
  d["holding"] = result->state.holding;
  d["held_object"] = result->state.heldObjectId;
  d["seconds"] = result->durationSeconds;
  return d;
}

void ScriptCell::log(const std::string& message) { emit("log", message, {}); }

py::dict ScriptCell::report() const {
  py::dict d;
  d["cycles"] = outcomes_.size();
  d["picks"] = picks_;
  d["outcomes"] = outcomes_;
  d["cell_seconds"] = clock_;
  d["compute_seconds"] = computeSeconds_;
  return d;
}

py::dict ScriptCell::cellDict() const { return toPython(cell::toJson(*cell_)).cast<py::dict>(); }

void bindScriptCell(py::module_& m) {
  py::class_<ScriptStep, std::shared_ptr<ScriptStep>>(m, "Step",
      "One planned action step of pipeline.json (as ScriptCell.plan() returns them).")
      .def_property_readonly("name", [](const ScriptStep& s) { return s.step.name; })
      .def_property_readonly("target", [](const ScriptStep& s) {
        return std::string(pipeline::toString(s.step.target));
      })
      .def_property_readonly("motion", [](const ScriptStep& s) {
        return std::string(pipeline::toString(s.step.motion));
      })
      .def_property_readonly("tool", [](const ScriptStep& s) {
        return std::string(pipeline::toString(s.step.tool));
      })
      .def_property_readonly("object_id", [](const ScriptStep& s) { return s.objectId; })
      .def_property_readonly("duration", [](const ScriptStep& s) {
        return s.trajectory->empty() ? 0.0 : s.trajectory->points.back().timeFromStart;
      }, "Seconds the motion takes at full speed.")
      .def("__repr__", [](const ScriptStep& s) {
        return "<pickingdk.Step " + s.step.name + ">";
      });

  py::class_<ScriptCell, std::shared_ptr<ScriptCell>>(m, "ScriptCell",
      "The archive's configured services and the cycle's steps, for pipeline scripts: "
      "capture() -> frame, localize(frame) -> poses, grasp(frame, poses) -> grasps, "
      "plan(grasp) -> steps (every action step of pipeline.json, planned before anything moves), "
      "move(step), tool(step), begin_cycle() / end_cycle(outcome), log(message).")
      .def(py::init<std::shared_ptr<ArchiveHandle>, std::optional<std::uint64_t>, py::object>(),
           py::arg("archive"), py::arg("seed") = py::none(), py::arg("on_event") = py::none(),
           "Creates, configures and connects every service pipeline.json binds, in the "
           "archive's cell.")
      .def("capture", &ScriptCell::capture, "One frame of the 3D camera (plus the 2D image of a "
                                            "separate 2D camera).")
      .def("localize", &ScriptCell::localize, py::arg("frame"),
           "World poses of the parts found, best first.")
      .def("grasp", &ScriptCell::grasp, py::arg("frame"), py::arg("poses"),
           py::arg("avoid") = std::vector<std::int64_t>{},
           "Grasps for the poses, best first, seeded with the robot's joints; `avoid` lists part "
           "ids to leave out.")
      .def("plan", &ScriptCell::plan, py::arg("grasp"), py::arg("frame") = nullptr,
           "Plans every action step of pipeline.json for `grasp` from the robot's joints (the "
           "frame's cloud, else the last capture's, as obstacles); raises the planner's error "
           "naming the step that fails.")
      .def("move", &ScriptCell::move, py::arg("step"), "Executes a planned step's motion.")
      .def("tool", &ScriptCell::tool, py::arg("step"),
           "The step's tool command (grip or release), None for a step without one; a grip "
           "that gets no part raises LostPartError.")
      .def("begin_cycle", &ScriptCell::beginCycle)
      .def("end_cycle", &ScriptCell::endCycle, py::arg("outcome"), py::arg("message") = "",
           "Ends the cycle with a runner outcome: picked, bin_empty, parts_unrecognised, "
           "no_grasp, pick_failed, aborted or faulted.")
      .def("log", &ScriptCell::log, py::arg("message"), "A log event.")
      .def("service", &ScriptCell::service, py::arg("service"),
           "The configured service bound to `service` (e.g. 'robot_control'), as a pickingdk.Service.")
      .def("halt", &ScriptCell::halt, "Halts robot and tool at once.")
      .def("close", &ScriptCell::close, "Disconnects every service.")
      .def("report", &ScriptCell::report, "Cycles, picks, outcomes, cell and compute seconds.")
      .def_property_readonly("cell", &ScriptCell::cellDict, "The cell, as cell.json.")
      .def_property_readonly("cycle", [](const ScriptCell& c) { return c.cycleNumber(); })
      .def_property_readonly("pipeline", [](const ScriptCell& c) {
        return toPython(pipeline::toJson(c.spec()));
      }, "pipeline.json (with the seed given).");
}

}  // namespace pdk::python
