#pragma once
// MonitorModel: what the monitor shows, kept from the engine's events and cycle reports: the cycle
// state, the activity, the counters, the per-cycle statistics, the event log and the last fault.
// No widget here, so tests check it directly.

#include <deque>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "engine/pipeline/events.hpp"
#include "engine/pipeline/reports.hpp"
#include "monitor/fault_advice.hpp"

namespace pdk::monitor {

/// One line of the event log.
struct LogEntry {
  pipeline::EventType type = pipeline::EventType::Log;
  int cycle = 0;
  double simTime = 0;
  QString text;
};

/// Totals over the cycles seen.
struct Counters {
  int cycles = 0;  ///< cycles finished
  int picks = 0;
  int failures = 0;  ///< NoGrasp and PickFailed cycles
  int faults = 0;    ///< Fault events
  int framesCaptured = 0;
  int posesFound = 0;  ///< sum over cycles
};

/// The monitor's state, fed with events (onEvent) and cycle reports (onCycle) in engine order.
class MonitorModel : public QObject {
  Q_OBJECT

 public:
  explicit MonitorModel(QObject* parent = nullptr) : QObject(parent) {}

  void onEvent(const pipeline::Event& event);
  void onCycle(const pipeline::CycleReport& report);
  /// Forgets everything (a new archive).
  void clear();
  /// Clears the fault banner (after reset, skip or stop).
  void acknowledgeFault();

  pipeline::CycleState state() const { return state_; }
  pipeline::Activity activity() const { return activity_; }
  /// The top bar's word: capturing, localizing, grasping, planning, moving, picking, dropping,
  /// fault, paused, stopping or idle.
  QString stateText() const;
  /// Cycle number the engine is in (or last finished).
  int currentCycle() const { return currentCycle_; }
  const Counters& counters() const { return counters_; }
  const std::vector<pipeline::CycleReport>& cycles() const { return cycles_; }
  const std::deque<LogEntry>& log() const { return log_; }
  const std::optional<FaultAdvice>& fault() const { return fault_; }
  /// Mean cycle time (cell clock) over the picked cycles, 0 without any.
  double meanPickCycleSeconds() const;

  /// Most log lines kept.
  static constexpr std::size_t kMaxLog = 20000;

 signals:
  void stateChanged();
  void cycleAdded(const pdk::pipeline::CycleReport& report);
  void logAdded(const pdk::monitor::LogEntry& entry);
  void faultRaised(const pdk::monitor::FaultAdvice& advice);
  void faultCleared();

 private:
  void addLog(const pipeline::Event& event, QString text);

  pipeline::CycleState state_ = pipeline::CycleState::Idle;
  pipeline::Activity activity_ = pipeline::Activity::None;
  int currentCycle_ = 0;
  Counters counters_;
  std::vector<pipeline::CycleReport> cycles_;
  std::deque<LogEntry> log_;
  std::optional<FaultAdvice> fault_;
};

/// Text of an event for the log.
QString describe(const pipeline::Event& event);

}  // namespace pdk::monitor

Q_DECLARE_METATYPE(pdk::monitor::LogEntry)
