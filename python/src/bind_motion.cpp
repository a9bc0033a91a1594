// The motion services from Python: plan (PathPlanning), joint_state / execute / halt /
// set_speed_override / set_output (RobotControl), grip / release / tool_state / halt_tool
// (GripperControl). Trajectories are dicts of numpy arrays:
//   {"joint_names": [...], "time": (n,), "positions": (n, dof), "velocities": (n, dof)}

#include <pybind11/stl.h>

#include "engine/services/services.hpp"
#include "python/src/handles.hpp"

namespace pdk::python {

namespace {

py::dict trajectoryToDict(const JointTrajectory& t) {
  const auto n = static_cast<py::ssize_t>(t.points.size());
  const auto dof = static_cast<py::ssize_t>(t.points.empty() ? t.jointNames.size()
                                                               : t.points.front().positions.size());
  py::array_t<double> time(n), positions({n, dof}), velocities({n, dof});
  auto tm = time.mutable_unchecked<1>();
  auto pm = positions.mutable_unchecked<2>();
  auto vm = velocities.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& p = t.points[static_cast<std::size_t>(i)];
    tm(i) = p.timeFromStart;
    for (py::ssize_t j = 0; j < dof; ++j) {
      pm(i, j) = j < py::ssize_t(p.positions.size()) ? p.positions[std::size_t(j)] : 0.0;
      vm(i, j) = j < py::ssize_t(p.velocities.size()) ? p.velocities[std::size_t(j)] : 0.0;
    }
  }
  py::dict d;
  d["joint_names"] = t.jointNames;
  d["time"] = time;
  d["positions"] = positions;
  d["velocities"] = velocities;
  return d;
}

JointTrajectory trajectoryFromDict(const py::dict& d) {
  for (const auto* key : {"time", "positions"})
    if (!d.contains(key))
      raise({ErrorCode::InvalidInput, std::string("a trajectory needs '") + key +
                                          "' (as plan() returns it)"});
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto time = Array::ensure(d["time"]);
  const auto positions = Array::ensure(d["positions"]);
  if (!time || !positions || time.ndim() != 1 || positions.ndim() != 2 ||
      positions.shape(0) != time.shape(0))
    raise({ErrorCode::InvalidInput, "a trajectory's 'time' is (n,) and its 'positions' (n, dof)"});
  Array velocities;
  if (d.contains("velocities")) velocities = Array::ensure(d["velocities"]);
  JointTrajectory t;
  if (d.contains("joint_names")) t.jointNames = d["joint_names"].cast<std::vector<std::string>>();
  const auto tv = time.unchecked<1>();
  const auto pv = positions.unchecked<2>();
  for (py::ssize_t i = 0; i < time.shape(0); ++i) {
    TrajectoryPoint point;
    point.timeFromStart = tv(i);
    for (py::ssize_t j = 0; j < positions.shape(1); ++j) {
      point.positions.push_back(pv(i, j));
      if (velocities && velocities.ndim() == 2 && velocities.shape(0) == time.shape(0) &&
          velocities.shape(1) == positions.shape(1))
        point.velocities.push_back(*velocities.data(i, j));
    }
    t.points.push_back(std::move(point));
  }
  return t;
}

py::dict toolStateToDict(const ToolState& s) {
  py::dict d;
  d["holding"] = s.holding;
  d["held_object"] = s.heldObjectId;
  d["vacuum_kpa"] = s.vacuumKpa;
  d["opening"] = s.opening;
  return d;
}

py::dict toolCommand(ServiceHandle& h, ToolAction action, double opening, double force) {
  auto& gripper = as<GripperControl>(h, action == ToolAction::Grip ? "grip" : "release");
  ToolCommand command{action, opening, force};
  std::stop_source stop;
  const auto result = withoutGil([&] { return gripper.command(command, stop.get_token()); });
  if (!result) raise(result.error());
  py::dict d = toolStateToDict(result->state);
  d["seconds"] = result->durationSeconds;
  return d;
}

}  // namespace

void bindMotionServices(py::module_& m) {
  auto cls = py::reinterpret_borrow<py::class_<ServiceHandle, std::shared_ptr<ServiceHandle>>>(
      m.attr("Service"));
  cls.def(
      "plan",
      [](ServiceHandle& h, const std::vector<double>& start, const py::object& goal,
         const std::string& motion, int budgetMs, double speedScale,
         const py::object& attachedPartInTcp) {
        auto& planner = as<PathPlanning>(h, "plan");
        MotionRequest request;
        request.start = start;
        if (py::isinstance<py::list>(goal) || py::isinstance<py::tuple>(goal) ||
            (py::hasattr(goal, "ndim") && goal.attr("ndim").cast<int>() == 1))
          request.goal = goal.cast<std::vector<double>>();
        else
          request.goal = poseFromArray(goal, "goal");
        if (motion != "free" && motion != "linear")
          raise({ErrorCode::InvalidParameter, "motion is 'free' or 'linear', not '" + motion + "'"});
        request.type = motion == "linear" ? MotionType::Linear : MotionType::Free;
        request.budget = std::chrono::milliseconds(budgetMs);
        request.speedScale = speedScale;
        if (!attachedPartInTcp.is_none())
          request.attachedPartInTcp = poseFromArray(attachedPartInTcp, "attached_part_in_tcp");
        std::stop_source stop;
        const auto trajectory = withoutGil([&] { return planner.plan(request, stop.get_token()); });
        if (!trajectory) raise(trajectory.error());
        return trajectoryToDict(*trajectory);
      },
      py::arg("start"), py::arg("goal"), py::arg("motion") = "free", py::arg("budget_ms") = 1000,
      py::arg("speed_scale") = 1.0, py::arg("attached_part_in_tcp") = py::none(),
      "A timed joint trajectory from `start` joints to `goal` (joints, or a 4x4 world TCP pose).");
  cls.def("joint_state", [](ServiceHandle& h) {
    auto& robot = as<RobotControl>(h, "joint_state");
    const auto state = robot.jointState();
    if (!state) raise(state.error());
    return state->positions;
  }, "The robot's joint positions (rad or m).");
  cls.def(
      "execute",
      [](ServiceHandle& h, const py::dict& trajectory) {
        auto& robot = as<RobotControl>(h, "execute");
        const auto t = trajectoryFromDict(trajectory);
        std::stop_source stop;
        const auto result = withoutGil([&] { return robot.execute(t, stop.get_token()); });
        if (!result) raise(result.error());
        py::dict d;
        d["seconds"] = result->durationSeconds;
        d["joints"] = result->finalState.positions;
        return d;
      },
      py::arg("trajectory"), "Moves along a trajectory (as plan() returns it) until it ends.");
  cls.def("halt", [](ServiceHandle& h) { withoutGil([&] { as<RobotControl>(h, "halt").halt(); return 0; }); },
          "Emergency stop of the robot: halts the motion at once (any thread).");
  cls.def("set_speed_override", [](ServiceHandle& h, double percent) {
    unwrap(as<RobotControl>(h, "set_speed_override").setSpeedOverride(percent));
  }, py::arg("percent"));
  cls.def("set_output", [](ServiceHandle& h, const std::string& name, bool on) {
    unwrap(as<RobotControl>(h, "set_output").setOutput(name, on));
  }, py::arg("name"), py::arg("on"), "Switches a digital output of the robot controller.");
  cls.def("grip", [](ServiceHandle& h, double opening, double force) {
    return toolCommand(h, ToolAction::Grip, opening, force);
  }, py::arg("opening") = 0.0, py::arg("force") = 0.0,
     "Grips; LostPartError when no part was gripped.");
  cls.def("release", [](ServiceHandle& h) { return toolCommand(h, ToolAction::Release, 0, 0); });
  cls.def("tool_state", [](ServiceHandle& h) {
    const auto state = as<GripperControl>(h, "tool_state").state();
    if (!state) raise(state.error());
    return toolStateToDict(*state);
  });
  cls.def("halt_tool", [](ServiceHandle& h) { as<GripperControl>(h, "halt_tool").halt(); });
}

}  // namespace pdk::python
