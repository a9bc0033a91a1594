#pragma once
// The event log: every engine event as a line, filtered by kind and by text.

#include <QWidget>

#include "monitor/monitor_model.hpp"

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

namespace pdk::monitor {

/// Kinds of line the filter offers.
enum class LogFilter { All, Faults, Cycles, Motion, Perception, EngineLog };

/// Whether an entry passes a filter kind and a text (case-insensitive substring; empty: any).
bool passes(const LogEntry& entry, LogFilter filter, const QString& text);

/// Follows a MonitorModel's log.
class EventLogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EventLogPanel(const MonitorModel& model, QWidget* parent = nullptr);
  void setFilter(LogFilter filter, const QString& text = {});
  /// Lines shown now.
  int visibleLines() const;

 private:
  void append(const LogEntry& entry);
  void rebuild();

  const MonitorModel& model_;
  QComboBox* kind_ = nullptr;
  QLineEdit* text_ = nullptr;
  QPlainTextEdit* view_ = nullptr;
};

}  // namespace pdk::monitor
