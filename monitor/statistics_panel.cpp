#include "monitor/statistics_panel.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "monitor/cycle_chart.hpp"

namespace pdk::monitor {

StatisticsPanel::StatisticsPanel(const MonitorModel& model, QWidget* parent)
    : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);
  totals_ = new QLabel(this);
  totals_->setObjectName("totals");
  totals_->setWordWrap(true);
  layout->addWidget(totals_);
  chart_ = new CycleChart(this);
  layout->addWidget(chart_);
  table_ = new QTableWidget(0, 9, this);
  table_->setObjectName("cycleTable");
  table_->setHorizontalHeaderLabels({tr("Cycle"), tr("Outcome"), tr("Cycle s"), tr("Capture s"),
                                     tr("Localize s"), tr("Grasp s"), tr("Plan s"), tr("Motion s"),
                                     tr("Poses")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  connect(&model_, &MonitorModel::cycleAdded, this, &StatisticsPanel::addCycle);
  connect(&model_, &MonitorModel::stateChanged, this, &StatisticsPanel::updateTotals);
  updateTotals();
}

int StatisticsPanel::rowCount() const { return table_->rowCount(); }

QString StatisticsPanel::totalsText() const { return totals_->text(); }

void StatisticsPanel::addCycle(const pipeline::CycleReport& r) {
  if (model_.cycles().empty()) {
    table_->setRowCount(0);
    chart_->clear();
  }
  const int row = table_->rowCount();
  table_->insertRow(row);
  auto num = [](double v, int digits = 3) { return QString::number(v, 'f', digits); };
  const auto outcome = pipeline::toString(r.outcome);
  const QStringList cells = {QString::number(r.cycle),
                             QString::fromUtf8(outcome.data(), static_cast<int>(outcome.size())),
                             num(r.cycleSeconds(), 2),
                             num(r.compute.capture),
                             num(r.compute.localization),
                             num(r.compute.grasping),
                             num(r.compute.planning),
                             num(r.motionSeconds, 2),
                             QString::number(r.posesFound)};
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    if (r.outcome != pipeline::CycleOutcome::Picked && c == 1)
      item->setForeground(QColor(220, 60, 60));
    table_->setItem(row, c, item);
  }
  table_->scrollToBottom();
  chart_->addCycle(r);
  updateTotals();
}

void StatisticsPanel::updateTotals() {
  const auto& c = model_.counters();
  if (c.cycles == 0) {
    table_->setRowCount(0);
    chart_->clear();
  }
  double compute = 0, cell = 0;
  for (const auto& r : model_.cycles()) compute += r.compute.total(), cell += r.cycleSeconds();
  QString text = tr("%1 cycles, %2 picks, %3 failed, %4 faults")
                     .arg(c.cycles)
                     .arg(c.picks)
                     .arg(c.failures)
                     .arg(c.faults);
  if (c.picks > 0)
    text += tr(" | %1 s per pick, %2 picks/h")
                .arg(model_.meanPickCycleSeconds(), 0, 'f', 2)
                .arg(3600.0 * c.picks / cell, 0, 'f', 0);
  text += tr(" | compute %1 s").arg(compute, 0, 'f', 2);
  totals_->setText(text);
}

}  // namespace pdk::monitor
