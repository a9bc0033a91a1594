#include "app/widgets/log_view.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace pdk::gui {

LogView::LogView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QHBoxLayout;
  levelBox_ = new QComboBox;
  levelBox_->setObjectName("levelFilter");
  for (auto level : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error})
    levelBox_->addItem(levelName(level), static_cast<int>(level));
  filterEdit_ = new QLineEdit;
  filterEdit_->setObjectName("textFilter");
  filterEdit_->setPlaceholderText(tr("Filter text"));
  filterEdit_->setClearButtonEnabled(true);
  bar->addWidget(new QLabel(tr("Level:")));
  bar->addWidget(levelBox_);
  bar->addWidget(filterEdit_, 1);
  layout->addLayout(bar);
  text_ = new QPlainTextEdit;
  text_->setReadOnly(true);
  text_->setMaximumBlockCount(20000);
  text_->setLineWrapMode(QPlainTextEdit::NoWrap);
  layout->addWidget(text_, 1);
  connect(levelBox_, &QComboBox::currentIndexChanged, this,
          [this] { setMinimumLevel(static_cast<LogLevel>(levelBox_->currentData().toInt())); });
  connect(filterEdit_, &QLineEdit::textChanged, this, &LogView::setFilterText);
}

QString LogView::levelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return tr("Debug");
    case LogLevel::Info: return tr("Info");
    case LogLevel::Warning: return tr("Warning");
    case LogLevel::Error: return tr("Error");
  }
  return {};
}

void LogView::append(LogLevel level, const QString& text, const QDateTime& time) {
  lines_.push_back({level, text, time});
  if (passes(lines_.back())) text_->appendPlainText(format(lines_.back()));
}

void LogView::clear() {
  lines_.clear();
  text_->clear();
}

void LogView::setMinimumLevel(LogLevel level) {
  minimum_ = level;
  const int index = levelBox_->findData(static_cast<int>(level));
  if (index != levelBox_->currentIndex()) levelBox_->setCurrentIndex(index);
  refilter();
}

void LogView::setFilterText(const QString& text) {
  filter_ = text;
  if (filterEdit_->text() != text) filterEdit_->setText(text);
  refilter();
}

bool LogView::passes(const Line& line) const {
  return static_cast<int>(line.level) >= static_cast<int>(minimum_) &&
         (filter_.isEmpty() || line.text.contains(filter_, Qt::CaseInsensitive));
}

QString LogView::format(const Line& line) const {
  return QStringLiteral("%1  %2  %3")
      .arg(line.time.toString("HH:mm:ss.zzz"), levelName(line.level).leftJustified(8), line.text);
}

int LogView::visibleCount() const {
  int n = 0;
  for (const auto& line : lines_) n += passes(line) ? 1 : 0;
  return n;
}

QString LogView::visibleText() const { return text_->toPlainText(); }

void LogView::refilter() {
  text_->clear();
  QStringList shown;
  for (const auto& line : lines_)
    if (passes(line)) shown << format(line);
  if (!shown.isEmpty()) text_->setPlainText(shown.join('\n'));
}

}  // namespace pdk::gui
