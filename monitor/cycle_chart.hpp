#pragma once
// A small bar chart of cycle times: one stacked bar per cycle (sensor, compute, motion, tool).

#include <vector>

#include <QWidget>

#include "engine/pipeline/reports.hpp"

namespace pdk::monitor {

/// Paints the last cycles' times; failed cycles get a red mark.
class CycleChart : public QWidget {
  Q_OBJECT

 public:
  explicit CycleChart(QWidget* parent = nullptr);
  void addCycle(const pipeline::CycleReport& report);
  void clear();
  /// Bars shown at most (the latest).
  static constexpr std::size_t kMaxBars = 60;
  QSize sizeHint() const override { return {420, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<pipeline::CycleReport> cycles_;
};

}  // namespace pdk::monitor
