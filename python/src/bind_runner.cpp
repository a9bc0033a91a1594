// The pipeline runner from Python: load an archive's pipeline, run N cycles or until the bin is
// empty with a Python callback per event, pause, stop, emergency stop. The GIL is released while
// cycles run; Ctrl-C during run() emergency-stops the cell (robot and tool halted at once),
// resets the runner to idle and raises KeyboardInterrupt.

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include <pybind11/stl.h>

#include "engine/pipeline/runner.hpp"
#include "python/src/convert.hpp"
#include "python/src/handles.hpp"

namespace pdk::python {

namespace {

/// Set by the SIGINT handler that run() installs; read by its watcher thread.
std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int) { interrupted.store(true); }

py::dict eventToDict(const pipeline::Event& e) {
  py::dict d;
  d["type"] = std::string(toString(e.type));
  d["cycle"] = e.cycle;
  d["sim_time"] = e.simTime;
  d["state"] = std::string(toString(e.state));
  d["activity"] = std::string(toString(e.activity));
  d["message"] = e.message;
  d["step"] = e.step;
  d["seconds"] = e.seconds;
  // The event's frame, shared with the runner (read-only arrays, no copy).
  d["frame"] = e.frame ? py::cast(std::const_pointer_cast<Frame>(e.frame)) : py::none();
  py::list poses;
  for (const auto& p : e.poses) poses.append(objectPoseToDict(p));
  d["poses"] = poses;
  if (e.grasp) {
    py::dict g;
    g["object_id"] = e.grasp->objectId;
    g["tcp_pose"] = poseToArray(e.grasp->tcpPose);
    g["score"] = e.grasp->score;
    d["grasp"] = g;
  } else {
    d["grasp"] = py::none();
  }
  if (e.error) {
    py::dict err;
    err["code"] = std::string(toString(e.error->code));
    err["message"] = e.error->message;
    d["error"] = err;
  } else {
    d["error"] = py::none();
  }
  return d;
}

class RunnerHandle {
 public:
  explicit RunnerHandle(std::shared_ptr<ArchiveHandle> archive, bool connect)
      : archive_(std::move(archive)), runner_(std::make_unique<pipeline::PipelineRunner>(registry())) {
    runner_->addObserver([this](const pipeline::Event& event) { forward(event); });
    const auto& loaded = archive_->loaded;
    unwrap(withoutGil([&] { return runner_->load(loaded.cell, loaded.pipeline, loaded.dataDir); }));
    if (connect) unwrap(withoutGil([&] { return runner_->connect(); }));
  }
  ~RunnerHandle() {
    py::gil_scoped_release release;
    runner_->disconnect();
  }

  void connect() { unwrap(withoutGil([&] { return runner_->connect(); })); }
  void disconnect() { withoutGil([&] { runner_->disconnect(); return 0; }); }

  py::object run(int cycles, const py::object& onEvent) {
    if (cycles < 0)
      raise({ErrorCode::InvalidParameter, "cycles must be 0 (until the bin is empty) or more"});
    return guarded(onEvent, [&] { return pipeline::toJson(runner_->run(cycles)); });
  }
  py::object runCycle(const py::object& onEvent) {
    return guarded(onEvent, [&] { return pipeline::toJson(runner_->runCycle()); });
  }

  void pause() { runner_->pause(); }
  void resume() { runner_->resume(); }
  void stop() { runner_->requestStop(); }
  void emergencyStop() { withoutGil([&] { runner_->emergencyStop(); return 0; }); }
  void reset() { unwrap(withoutGil([&] { return runner_->reset(); })); }
  void setSpeedOverride(double percent) { unwrap(runner_->setSpeedOverride(percent)); }
  std::string state() const { return std::string(toString(runner_->state())); }
  double cellClock() const { return runner_->cellClock(); }
  std::vector<double> robotJoints() const {
    const auto sim = runner_->simulation();
    return sim ? sim->joints() : std::vector<double>{};
  }
  std::size_t partsInBin() const {
    const auto sim = runner_->simulation();
    return sim ? sim->partsInBin() : 0;
  }

 private:
  /// Runs `call` without the GIL, with `onEvent` as the event callback and Ctrl-C turned into an
  /// emergency stop. A callback that raises stops the run (cycle stop); its exception is raised
  /// once the run has ended.
  template <class Call>
  py::object guarded(const py::object& onEvent, Call&& call) {
    if (running_) raise({ErrorCode::InvalidInput, "the runner is already running"});
    callback_ = onEvent.is_none() ? py::object() : onEvent;
    callbackError_.reset();
    const bool mainThread =
        py::module_::import("threading").attr("current_thread")().is(
            py::module_::import("threading").attr("main_thread")());
    interrupted.store(false);
    void (*previous)(int) = SIG_DFL;
    if (mainThread) previous = std::signal(SIGINT, onInterrupt);
    running_ = true;
    std::atomic<bool> done{false};
    std::thread watcher([&] {
      bool stopped = false;
      while (!done.load()) {
        if (!stopped && interrupted.load()) {
          runner_->emergencyStop();  // halts robot and tool at once, aborts the cycle
          stopped = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    // Whatever happens in the run (even an exception): the watcher ends, Python's SIGINT
    // handler comes back.
    struct Restore {
      RunnerHandle& self;
      std::atomic<bool>& done;
      std::thread& watcher;
      bool mainThread;
      void (*previous)(int);
      ~Restore() {
        done.store(true);
        if (watcher.joinable()) watcher.join();
        self.running_ = false;
        if (mainThread) std::signal(SIGINT, previous);
      }
    };
    nlohmann::json report;
    {
      // Released first, restored second: the watcher is joined without the GIL, since an
      // emergency stop it makes may call the Python callback.
      py::gil_scoped_release release;
      Restore restore{*this, done, watcher, mainThread, previous};
      report = call();
    }
    callback_ = py::object();
    if (interrupted.exchange(false)) {
      // The cell is halted; leave it idle and ready, then hand the interrupt to Python.
      withoutGil([&] { return runner_->reset(); });
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
    if (callbackError_) {
      auto error = std::move(*callbackError_);
      callbackError_.reset();
      error.restore();
      throw py::error_already_set();
    }
    return toPython(report);
  }

  void forward(const pipeline::Event& event) {
    if (!running_) return;
    py::gil_scoped_acquire acquire;
    if (!callback_ || callbackError_) return;
    try {
      callback_(eventToDict(event));
    } catch (py::error_already_set& error) {
      callbackError_ = std::move(error);
      runner_->requestStop();
    } catch (const std::exception& error) {  // e.g. an event pybind11 could not convert
      PyErr_SetString(PyExc_RuntimeError, error.what());
      callbackError_ = py::error_already_set();
      runner_->requestStop();
    }
  }

  std::shared_ptr<ArchiveHandle> archive_;
  std::unique_ptr<pipeline::PipelineRunner> runner_;
  py::object callback_;
  std::optional<py::error_already_set> callbackError_;
  std::atomic<bool> running_{false};
};

}  // namespace

void bindRunner(py::module_& m) {
  py::class_<RunnerHandle>(m, "Runner",
      "Runs an archive's pipeline in this process: load (every problem listed), connect, then "
      "run(cycles, on_event). Other Python threads may pause(), resume(), stop() or "
      "emergency_stop() while it runs.")
      .def(py::init<std::shared_ptr<ArchiveHandle>, bool>(), py::arg("archive"),
           py::arg("connect") = true)
      .def("connect", &RunnerHandle::connect)
      .def("disconnect", &RunnerHandle::disconnect)
      .def("run", &RunnerHandle::run, py::arg("cycles") = 0, py::arg("on_event") = py::none(),
           "Runs `cycles` cycles (0: until the bin is empty), a stop or a fault; calls "
           "on_event(dict) for every event; returns the run report as a dict.")
      .def("run_cycle", &RunnerHandle::runCycle, py::arg("on_event") = py::none(),
           "Runs one cycle; returns its report as a dict.")
      .def("pause", &RunnerHandle::pause, "Pauses at the next step boundary.")
      .def("resume", &RunnerHandle::resume)
      .def("stop", &RunnerHandle::stop, "Cycle stop: the current cycle finishes, then the run ends.")
      .def("emergency_stop", &RunnerHandle::emergencyStop,
           "Halts robot and tool at once, aborts the cycle and faults the run (reset() after).")
      .def("reset", &RunnerHandle::reset, "Leaves the faulted state.")
      .def("set_speed_override", &RunnerHandle::setSpeedOverride, py::arg("percent"))
      .def_property_readonly("state", &RunnerHandle::state,
                             "'idle', 'running', 'paused', 'stopping' or 'faulted'.")
      .def_property_readonly("cell_clock", &RunnerHandle::cellClock)
      .def("robot_joints", &RunnerHandle::robotJoints,
           "The virtual robot's joints in the simulated cell ([] without one).")
      .def("parts_in_bin", &RunnerHandle::partsInBin);
}

}  // namespace pdk::python
