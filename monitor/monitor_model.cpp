#include "monitor/monitor_model.hpp"

#include <QCoreApplication>

namespace pdk::monitor {

using pipeline::EventType;

QString describe(const pipeline::Event& e) {
  auto str = [](std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<int>(s.size()));
  };
  switch (e.type) {
    case EventType::StateChanged:
      return QStringLiteral("state: %1").arg(str(toString(e.state)));
    case EventType::CycleStarted:
      return QStringLiteral("cycle %1 started").arg(e.cycle);
    case EventType::ActivityChanged:
      return QStringLiteral("activity: %1").arg(str(toString(e.activity)));
    case EventType::FrameCaptured:
      return e.frame ? QStringLiteral("frame %1 captured: %2 points")
                           .arg(e.frame->sequence)
                           .arg(e.frame->cloud.validCount())
                     : QStringLiteral("frame captured");
    case EventType::PosesFound:
      return QStringLiteral("%1 part(s) localized").arg(e.poses.size());
    case EventType::GraspChosen:
      return e.grasp ? QStringLiteral("grasp chosen: part %1, score %2")
                           .arg(e.grasp->objectId)
                           .arg(e.grasp->score, 0, 'f', 3)
                     : QStringLiteral("grasp chosen");
    case EventType::TrajectoryPlanned:
      return QStringLiteral("planned '%1': %2 s")
          .arg(QString::fromStdString(e.step))
          .arg(e.trajectory ? e.trajectory->duration() : 0.0, 0, 'f', 2);
    case EventType::StepExecuted:
      return QStringLiteral("executed '%1' in %2 s")
          .arg(QString::fromStdString(e.step))
          .arg(e.seconds, 0, 'f', 2);
    case EventType::Fault:
      return QStringLiteral("FAULT: %1").arg(QString::fromStdString(e.message));
    case EventType::CycleFinished:
      return QStringLiteral("cycle %1 finished: %2")
          .arg(e.cycle)
          .arg(QString::fromStdString(e.message));
    case EventType::Log:
      return QString::fromStdString(e.message);
    case EventType::DeviceState:
      return QStringLiteral("device %1 (%2): %3")
          .arg(QString::fromStdString(e.deviceName), QString::fromStdString(e.device),
               QString::fromStdString(e.message));
  }
  return {};
}

void MonitorModel::addLog(const pipeline::Event& e, QString text) {
  LogEntry entry{e.type, e.cycle, e.simTime, std::move(text)};
  log_.push_back(entry);
  if (log_.size() > kMaxLog) log_.pop_front();
  emit logAdded(entry);
}

void MonitorModel::onEvent(const pipeline::Event& e) {
  bool changed = false;
  switch (e.type) {
    case EventType::StateChanged:
      changed = state_ != e.state;
      state_ = e.state;
      if (state_ != pipeline::CycleState::Running && state_ != pipeline::CycleState::Paused &&
          state_ != pipeline::CycleState::Stopping)
        activity_ = pipeline::Activity::None;
      break;
    case EventType::CycleStarted:
      currentCycle_ = e.cycle;
      changed = true;
      break;
    case EventType::ActivityChanged:
      changed = activity_ != e.activity;
      activity_ = e.activity;
      break;
    case EventType::FrameCaptured:
      ++counters_.framesCaptured;
      break;
    case EventType::Fault: {
      ++counters_.faults;
      fault_ = adviceFor(e.error.value_or(Error{ErrorCode::Internal, e.message}),
                         QString::fromStdString(e.message));
      emit faultRaised(*fault_);
      changed = true;
      break;
    }
    default:
      break;
  }
  addLog(e, describe(e));
  if (changed) emit stateChanged();
}

void MonitorModel::onCycle(const pipeline::CycleReport& report) {
  cycles_.push_back(report);
  ++counters_.cycles;
  counters_.posesFound += report.posesFound;
  if (report.outcome == pipeline::CycleOutcome::Picked) ++counters_.picks;
  if (report.outcome == pipeline::CycleOutcome::NoGrasp ||
      report.outcome == pipeline::CycleOutcome::PickFailed)
    ++counters_.failures;
  currentCycle_ = std::max(currentCycle_, report.cycle);
  emit cycleAdded(report);
  emit stateChanged();
}

void MonitorModel::clear() {
  state_ = pipeline::CycleState::Idle;
  activity_ = pipeline::Activity::None;
  currentCycle_ = 0;
  counters_ = {};
  cycles_.clear();
  log_.clear();
  fault_.reset();
  emit faultCleared();
  emit stateChanged();
}

void MonitorModel::acknowledgeFault() {
  if (!fault_) return;
  fault_.reset();
  emit faultCleared();
}

QString MonitorModel::stateText() const {
  using pipeline::CycleState;
  if (state_ == CycleState::Faulted) return QStringLiteral("fault");
  if (state_ == CycleState::Paused) return QStringLiteral("paused");
  if (activity_ != pipeline::Activity::None) {
    const auto s = pipeline::toString(activity_);
    return QString::fromUtf8(s.data(), static_cast<int>(s.size())).toLower();
  }
  const auto s = pipeline::toString(state_);
  return QString::fromUtf8(s.data(), static_cast<int>(s.size())).toLower();
}

double MonitorModel::meanPickCycleSeconds() const {
  double sum = 0;
  int n = 0;
  for (const auto& c : cycles_)
    if (c.outcome == pipeline::CycleOutcome::Picked) sum += c.cycleSeconds(), ++n;
  return n ? sum / n : 0.0;
}

}  // namespace pdk::monitor
