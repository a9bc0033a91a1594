#include "monitor/cycle_chart.hpp"

#include <algorithm>
#include <cmath>

#include <QPainter>

namespace pdk::monitor {

CycleChart::CycleChart(QWidget* parent) : QWidget(parent) { setMinimumHeight(140); }

void CycleChart::addCycle(const pipeline::CycleReport& report) {
  cycles_.push_back(report);
  if (cycles_.size() > kMaxBars) cycles_.erase(cycles_.begin());
  update();
}

void CycleChart::clear() {
  cycles_.clear();
  update();
}

void CycleChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(30, 32, 36));
  const QRect plot = rect().adjusted(44, 22, -10, -22);
  p.setPen(QColor(200, 200, 200));
  p.drawText(QRect(0, 2, width(), 18), Qt::AlignHCenter,
             tr("Cycle time per cycle (cell clock, s)"));
  double top = 1.0;
  for (const auto& c : cycles_) top = std::max(top, c.cycleSeconds());
  top = std::ceil(top);
  // Axis and grid.
  p.setPen(QColor(80, 84, 90));
  for (int i = 0; i <= 4; ++i) {
    const int y = plot.bottom() - i * plot.height() / 4;
    p.drawLine(plot.left(), y, plot.right(), y);
    p.drawText(QRect(0, y - 8, 40, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(top * i / 4, 'f', 1));
  }
  if (cycles_.empty()) {
    p.setPen(QColor(150, 150, 150));
    p.drawText(plot, Qt::AlignCenter, tr("no cycle yet"));
    return;
  }
  const QColor colors[4] = {QColor(90, 160, 230), QColor(240, 190, 60), QColor(110, 200, 110),
                            QColor(200, 120, 220)};
  const double slot = static_cast<double>(plot.width()) / static_cast<double>(kMaxBars);
  const double scale = plot.height() / top;
  for (std::size_t i = 0; i < cycles_.size(); ++i) {
    const auto& c = cycles_[i];
    const double parts[4] = {c.acquisitionSeconds, c.compute.total(), c.motionSeconds,
                             c.toolSeconds};
    double y = plot.bottom();
    const double x = plot.left() + i * slot + 1;
    for (int k = 0; k < 4; ++k) {
      const double h = parts[k] * scale;
      p.fillRect(QRectF(x, y - h, std::max(1.0, slot - 2), h), colors[k]);
      y -= h;
    }
    if (c.outcome != pipeline::CycleOutcome::Picked)
      p.fillRect(QRectF(x, plot.bottom() + 2, std::max(1.0, slot - 2), 4), QColor(230, 60, 60));
  }
  // Legend.
  const char* names[4] = {"sensor", "compute", "motion", "tool"};
  int lx = plot.left();
  for (int k = 0; k < 4; ++k) {
    p.fillRect(lx, height() - 15, 10, 10, colors[k]);
    p.setPen(QColor(200, 200, 200));
    p.drawText(lx + 14, height() - 5, tr(names[k]));
    lx += 80;
  }
}

}  // namespace pdk::monitor
