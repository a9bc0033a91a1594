#pragma once
// The statistics panel: totals, a table with one row per cycle (cycle time and compute time per
// stage) and the cycle-time chart.

#include <QWidget>

#include "monitor/monitor_model.hpp"

class QLabel;
class QTableWidget;

namespace pdk::monitor {

class CycleChart;

/// Follows a MonitorModel.
class StatisticsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StatisticsPanel(const MonitorModel& model, QWidget* parent = nullptr);
  /// Rows in the cycle table (for tests).
  int rowCount() const;
  /// Text of the totals line.
  QString totalsText() const;

 private:
  void addCycle(const pipeline::CycleReport& report);
  void updateTotals();

  const MonitorModel& model_;
  QLabel* totals_ = nullptr;
  QTableWidget* table_ = nullptr;
  CycleChart* chart_ = nullptr;
};

}  // namespace pdk::monitor
