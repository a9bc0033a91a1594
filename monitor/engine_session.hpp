#pragma once
// EngineSession: the monitor's handle on the embedded engine. The PipelineRunner lives on a
// worker QThread; its events come back to the GUI thread through queued signals, so the GUI
// never waits for a cycle. Pause, stop and emergency stop go straight to the runner (it is
// thread-safe for those) and act at once, even while a cycle is running.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <QObject>
#include <QThread>

#include "engine/archive/archive.hpp"
#include "engine/io/run_recorder.hpp"
#include "engine/pipeline/events.hpp"
#include "engine/pipeline/reports.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::sim {
class SimulatedCell;
}
namespace pdk::pipeline {
class PipelineRunner;
}

namespace pdk::monitor {

class EngineWorker;

/// How the monitor runs an archive.
struct SessionOptions {
  /// Wall-clock seconds per simulated second of the virtual robot (1: real time, so the twin
  /// moves as the robot would; 0: as fast as possible). Only set where the pipeline leaves the
  /// VirtualRobotControl's real_time_factor unset.
  double realTimeFactor = 1.0;
  std::optional<double> speedOverride;  ///< percent, replaces the pipeline's
  std::optional<std::uint64_t> seed;
};

/// Owns the worker thread and the runner. All methods are called on the GUI thread.
class EngineSession : public QObject {
  Q_OBJECT

 public:
  explicit EngineSession(std::shared_ptr<const plugin::Registry> registry,
                         QObject* parent = nullptr);
  ~EngineSession() override;

  /// Opens and validates the archive, then loads and connects the pipeline on the worker;
  /// ends with loaded(). The archive itself is read here, so a broken one fails at once.
  Status open(const std::filesystem::path& archive, const SessionOptions& options = {});
  /// Runs cycles until `maxCycles` (0: until the bin is empty), a stop or a fault.
  void start(int maxCycles = 0);
  /// Runs exactly one cycle.
  void step();
  /// Pauses at the next step boundary / resumes.
  void pause();
  void resume();
  /// Cycle stop: the current cycle ends, then the run.
  void stop();
  /// Halts robot and tool at once and faults the run.
  void emergencyStop();
  /// Leaves the fault state so the cell can run again.
  Status reset();
  /// Speed override in percent for the following motions.
  Status setSpeedOverride(double percent);
  /// Pauses the engine from its own thread at the first event for which `when` is true (once):
  /// the step under way ends, the next waits. For the headless screenshots of a given moment.
  void pauseWhen(std::function<bool(const pipeline::Event&)> when);

  /// Records every following frame and event into `dir` (created) until stopRecording().
  Status startRecording(const std::filesystem::path& dir);
  /// Ends the recording, waiting until everything is on disk; the recorder's first error if any.
  Status stopRecording();
  bool recording() const;

  /// True while the worker runs cycles.
  bool busy() const { return busy_.load(); }
  /// True once a pipeline is loaded and connected.
  bool ready() const { return ready_.load(); }
  pipeline::CycleState state() const;
  /// The opened archive (cell, pipeline, data folder); null before open().
  const archive::LoadedArchive* archive() const { return archive_ ? &*archive_ : nullptr; }
  /// Shared state of the virtual cell (thread-safe), null before loading.
  std::shared_ptr<sim::SimulatedCell> simulation() const;
  std::shared_ptr<const plugin::Registry> registry() const { return registry_; }
  /// Waits (processing nothing) until the worker is idle; for tests and the headless mode.
  void waitIdle();

 signals:
  /// An engine event, on the GUI thread, in the order the engine emitted them.
  void engineEvent(const pdk::pipeline::Event& event);
  /// A cycle ended.
  void cycleFinished(const pdk::pipeline::CycleReport& report);
  /// A run (start() or step()) ended.
  void runFinished(const pdk::pipeline::RunReport& report);
  /// open() finished loading: ok, or what went wrong.
  void loaded(bool ok, const QString& message);
  void busyChanged(bool busy);

 private:
  friend class EngineWorker;
  void onEngineEvent(const pipeline::Event& event);

  std::shared_ptr<const plugin::Registry> registry_;
  std::unique_ptr<pipeline::PipelineRunner> runner_;
  std::optional<archive::LoadedArchive> archive_;
  QThread thread_;
  EngineWorker* worker_ = nullptr;
  std::atomic<bool> busy_{false};
  std::atomic<bool> ready_{false};
  mutable std::mutex recorderMutex_;
  std::shared_ptr<io::RunRecorder> recorder_;
  std::function<bool(const pipeline::Event&)> pauseWhen_;  ///< guarded by recorderMutex_
};

}  // namespace pdk::monitor

Q_DECLARE_METATYPE(pdk::pipeline::Event)
Q_DECLARE_METATYPE(pdk::pipeline::CycleReport)
Q_DECLARE_METATYPE(pdk::pipeline::RunReport)
