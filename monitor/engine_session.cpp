// runner.hpp first: it declares a method named emit, which Qt's `emit` macro would erase.
#include "engine/pipeline/runner.hpp"
#include "engine/archive/script_trust.hpp"

#include "monitor/engine_session.hpp"

#include <QCoreApplication>
#include <QMetaObject>
#include "monitor/engine_worker.hpp"

namespace pdk::monitor {

namespace {

void registerTypes() {
  static const bool done = [] {
    qRegisterMetaType<pipeline::Event>();
    qRegisterMetaType<pipeline::CycleReport>();
    qRegisterMetaType<pipeline::RunReport>();
    return true;
  }();
  (void)done;
}

}  // namespace

void EngineWorker::load() {
  auto& s = session_;
  const auto& a = *s.archive_;
  auto status = s.runner_->load(a.cell, a.pipeline, a.dataDir);
  if (status) status = s.runner_->connect();
  s.ready_ = status.has_value();
  emit loaded(status.has_value(),
              status ? QString() : QString::fromStdString(status.error().describe()));
}

void EngineWorker::run(int maxCycles) {
  auto report = session_.runner_->run(
      maxCycles, [this](const pipeline::CycleReport& cycle) { emit cycleFinished(cycle); });
  session_.busy_ = false;
  emit runFinished(report);
}

void EngineWorker::step() {
  pipeline::RunReport run;
  auto cycle = session_.runner_->runCycle();
  emit cycleFinished(cycle);
  run.cycles.push_back(cycle);
  if (cycle.outcome == pipeline::CycleOutcome::Picked) run.picks = 1;
  if (cycle.outcome == pipeline::CycleOutcome::NoGrasp ||
      cycle.outcome == pipeline::CycleOutcome::PickFailed)
    run.failedCycles = 1;
  run.binEmpty = cycle.outcome == pipeline::CycleOutcome::BinEmpty;
  run.endReason = "one cycle (step)";
  session_.busy_ = false;
  emit runFinished(run);
}

EngineSession::EngineSession(std::shared_ptr<const plugin::Registry> registry, QObject* parent)
    : QObject(parent), registry_(std::move(registry)) {
  registerTypes();
  thread_.setObjectName("pdk-engine");
  worker_ = new EngineWorker(*this);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &EngineWorker::event, this, &EngineSession::onEngineEvent, Qt::QueuedConnection);
  connect(worker_, &EngineWorker::cycleFinished, this, &EngineSession::cycleFinished,
          Qt::QueuedConnection);
  connect(
      worker_, &EngineWorker::runFinished, this,
      [this](const pipeline::RunReport& r) {
        emit busyChanged(false);
        emit runFinished(r);
      },
      Qt::QueuedConnection);
  connect(
      worker_, &EngineWorker::loaded, this,
      [this](bool ok, const QString& message) {
        busy_ = false;
        emit busyChanged(false);
        emit loaded(ok, message);
      },
      Qt::QueuedConnection);
  thread_.start();
}

EngineSession::~EngineSession() {
  if (runner_ && busy_) {
    // Leaving while a cycle runs: stop it the fastest safe way.
    runner_->requestStop();
    runner_->emergencyStop();
  }
  thread_.quit();
  thread_.wait();
  (void)stopRecording();
  runner_.reset();
}

Status EngineSession::open(const std::filesystem::path& file, const SessionOptions& options) {
  if (busy_)
    return fail(ErrorCode::InvalidInput,
                "the cell is running; stop it before opening another archive");
  auto loaded = archive::openArchive(file);
  if (!loaded) return std::unexpected(loaded.error());
  // Its pipeline.json would run instead of the script the archive means: refused. The window
  // asks whether to trust the script and runs it in its own process (MonitorWindow::openScript).
  if (const auto sha = archive::scriptSha256(loaded->manifest))
    return fail(ErrorCode::Unsupported,
                file.string() + " holds a pipeline script, pipeline.py (SHA-256 " + *sha +
                    "), which the engine session does not run: open it in the monitor window, "
                    "which shows the script to trust, or run it with pdk run " + file.string() +
                    " --trust-script " + *sha);
  auto& spec = loaded->pipeline;
  if (options.speedOverride) spec.cycle.speedOverride = *options.speedOverride;
  if (options.seed) spec.cycle.seed = *options.seed;
  if (auto it = spec.services.find(ServiceType::RobotControl);
      it != spec.services.end() && it->second.plugin == "VirtualRobotControl" &&
      !it->second.params.contains("real_time_factor"))
    it->second.params["real_time_factor"] = options.realTimeFactor;

  ready_ = false;
  runner_ = std::make_unique<pipeline::PipelineRunner>(registry_);
  runner_->addObserver([this](const pipeline::Event& e) {
    emit worker_->event(e);
    std::shared_ptr<io::RunRecorder> recorder;
    bool pauseNow = false;
    {
      std::lock_guard lock(recorderMutex_);
      recorder = recorder_;
      if (pauseWhen_ && pauseWhen_(e)) {
        pauseNow = true;
        pauseWhen_ = nullptr;
      }
    }
    if (recorder) recorder->onEvent(e);
    if (pauseNow) runner_->pause();
  });
  archive_ = std::move(*loaded);
  busy_ = true;
  emit busyChanged(true);
  QMetaObject::invokeMethod(worker_, &EngineWorker::load, Qt::QueuedConnection);
  return {};
}

void EngineSession::start(int maxCycles) {
  if (!runner_ || !ready_ || busy_.exchange(true)) return;
  emit busyChanged(true);
  QMetaObject::invokeMethod(
      worker_, [w = worker_, maxCycles] { w->run(maxCycles); }, Qt::QueuedConnection);
}

void EngineSession::step() {
  if (!runner_ || !ready_ || busy_.exchange(true)) return;
  emit busyChanged(true);
  QMetaObject::invokeMethod(worker_, &EngineWorker::step, Qt::QueuedConnection);
}

void EngineSession::pause() {
  if (runner_) runner_->pause();
}

void EngineSession::resume() {
  if (runner_) runner_->resume();
}

void EngineSession::stop() {
  if (runner_) runner_->requestStop();
}

void EngineSession::emergencyStop() {
  if (runner_) runner_->emergencyStop();
}

Status EngineSession::reset() {
  if (!runner_) return fail(ErrorCode::InvalidInput, "no archive is open; open one first");
  if (busy_)
    return fail(ErrorCode::InvalidInput,
                "the cell is still ending its cycle; wait until it stops, then reset");
  return runner_->reset();
}

Status EngineSession::setSpeedOverride(double percent) {
  if (!runner_ || !ready_) return fail(ErrorCode::NotConnected, "no pipeline is loaded yet");
  return runner_->setSpeedOverride(percent);
}

void EngineSession::pauseWhen(std::function<bool(const pipeline::Event&)> when) {
  std::lock_guard lock(recorderMutex_);
  pauseWhen_ = std::move(when);
}

Status EngineSession::startRecording(const std::filesystem::path& dir) {
  auto recorder = io::RunRecorder::open(dir);
  if (!recorder) return std::unexpected(recorder.error());
  std::lock_guard lock(recorderMutex_);
  recorder_ = *recorder;
  return {};
}

Status EngineSession::stopRecording() {
  std::shared_ptr<io::RunRecorder> recorder;
  {
    std::lock_guard lock(recorderMutex_);
    recorder.swap(recorder_);
  }
  if (!recorder) return {};
  recorder->flush();
  if (auto error = recorder->error()) return std::unexpected(*error);
  return {};
}

bool EngineSession::recording() const {
  std::lock_guard lock(recorderMutex_);
  return recorder_ != nullptr;
}

pipeline::CycleState EngineSession::state() const {
  return runner_ ? runner_->state() : pipeline::CycleState::Idle;
}

std::shared_ptr<sim::SimulatedCell> EngineSession::simulation() const {
  return runner_ && ready_ ? runner_->simulation() : nullptr;
}

void EngineSession::waitIdle() {
  while (busy_) QThread::msleep(5);
}

void EngineSession::onEngineEvent(const pipeline::Event& event) { emit engineEvent(event); }

}  // namespace pdk::monitor
