#pragma once
// Private to the monitor: the object on the worker thread that calls the blocking runner methods.

#include <QObject>

#include "engine/pipeline/events.hpp"
#include "engine/pipeline/reports.hpp"

namespace pdk::monitor {

class EngineSession;

/// Lives on EngineSession's thread; each slot runs there and reports through signals.
class EngineWorker : public QObject {
  Q_OBJECT

 public:
  explicit EngineWorker(EngineSession& session) : session_(session) {}

 public slots:
  /// Loads and connects the session's pipeline.
  void load();
  /// Runs cycles (0: until the bin is empty).
  void run(int maxCycles);
  /// Runs one cycle.
  void step();

 signals:
  void event(const pdk::pipeline::Event& event);
  void cycleFinished(const pdk::pipeline::CycleReport& report);
  void runFinished(const pdk::pipeline::RunReport& report);
  void loaded(bool ok, const QString& message);

 private:
  EngineSession& session_;
};

}  // namespace pdk::monitor
