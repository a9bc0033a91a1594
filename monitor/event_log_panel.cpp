#include "monitor/event_log_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace pdk::monitor {

using pipeline::EventType;

bool passes(const LogEntry& e, LogFilter filter, const QString& text) {
  bool kind = true;
  switch (filter) {
    case LogFilter::All:
      break;
    case LogFilter::Faults:
      kind =
          e.type == EventType::Fault || e.text.startsWith("error") || e.text.startsWith("warning");
      break;
    case LogFilter::Cycles:
      kind = e.type == EventType::CycleStarted || e.type == EventType::CycleFinished ||
             e.type == EventType::StateChanged;
      break;
    case LogFilter::Motion:
      kind = e.type == EventType::TrajectoryPlanned || e.type == EventType::StepExecuted ||
             e.type == EventType::GraspChosen;
      break;
    case LogFilter::Perception:
      kind = e.type == EventType::FrameCaptured || e.type == EventType::PosesFound;
      break;
    case LogFilter::EngineLog:
      kind = e.type == EventType::Log;
      break;
  }
  return kind && (text.isEmpty() || e.text.contains(text, Qt::CaseInsensitive));
}

EventLogPanel::EventLogPanel(const MonitorModel& model, QWidget* parent)
    : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  kind_ = new QComboBox(this);
  kind_->setObjectName("logKind");
  kind_->addItems({tr("All events"), tr("Faults and warnings"), tr("Cycles and states"),
                   tr("Grasps and motion"), tr("Frames and poses"), tr("Engine log")});
  text_ = new QLineEdit(this);
  text_->setObjectName("logText");
  text_->setPlaceholderText(tr("Filter text"));
  text_->setClearButtonEnabled(true);
  bar->addWidget(kind_);
  bar->addWidget(text_, 1);
  layout->addLayout(bar);
  view_ = new QPlainTextEdit(this);
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(5000);
  view_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono("monospace");
  mono.setStyleHint(QFont::Monospace);
  view_->setFont(mono);
  layout->addWidget(view_, 1);
  connect(kind_, &QComboBox::currentIndexChanged, this, &EventLogPanel::rebuild);
  connect(text_, &QLineEdit::textChanged, this, &EventLogPanel::rebuild);
  connect(&model_, &MonitorModel::logAdded, this, &EventLogPanel::append);
}

void EventLogPanel::setFilter(LogFilter filter, const QString& text) {
  kind_->setCurrentIndex(static_cast<int>(filter));
  text_->setText(text);
  rebuild();
}

int EventLogPanel::visibleLines() const {
  return view_->document()->isEmpty() ? 0 : view_->document()->blockCount();
}

namespace {

QString line(const LogEntry& e) {
  return QStringLiteral("%1 s  #%2  %3").arg(e.simTime, 8, 'f', 2).arg(e.cycle, 3).arg(e.text);
}

}  // namespace

void EventLogPanel::append(const LogEntry& entry) {
  if (passes(entry, static_cast<LogFilter>(kind_->currentIndex()), text_->text()))
    view_->appendPlainText(line(entry));
}

void EventLogPanel::rebuild() {
  view_->clear();
  const auto filter = static_cast<LogFilter>(kind_->currentIndex());
  QStringList lines;
  for (const auto& e : model_.log())
    if (passes(e, filter, text_->text())) lines << line(e);
  if (lines.size() > 5000) lines = lines.mid(lines.size() - 5000);
  if (!lines.isEmpty()) view_->setPlainText(lines.join('\n'));
}

}  // namespace pdk::monitor
