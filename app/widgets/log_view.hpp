#pragma once
// A log panel: lines with time and level, filterable by lowest level and by text.

#include <vector>

#include <QDateTime>
#include <QString>
#include <QWidget>

#include "engine/services/service.hpp"

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

namespace pdk::gui {

/// Shows log lines (engine, plugins, the GUI itself) with a level filter and a text filter.
class LogView : public QWidget {
  Q_OBJECT

 public:
  explicit LogView(QWidget* parent = nullptr);

  /// Adds a line; shown at once when it passes the filters.
  void append(LogLevel level, const QString& text,
              const QDateTime& time = QDateTime::currentDateTime());
  /// Removes every line.
  void clear();

  /// Shows only lines at `level` or above.
  void setMinimumLevel(LogLevel level);
  /// Shows only lines that contain `text` (case-insensitive); empty shows all.
  void setFilterText(const QString& text);

  /// Lines held, and lines that pass the filters.
  int lineCount() const { return static_cast<int>(lines_.size()); }
  int visibleCount() const;
  /// The visible text, one line per entry.
  QString visibleText() const;

  /// Translated name of a level ("Warning", "Warnung", ...).
  static QString levelName(LogLevel level);

 private:
  struct Line {
    LogLevel level;
    QString text;
    QDateTime time;
  };
  bool passes(const Line& line) const;
  QString format(const Line& line) const;
  void refilter();

  std::vector<Line> lines_;
  LogLevel minimum_ = LogLevel::Debug;
  QString filter_;
  QComboBox* levelBox_ = nullptr;
  QLineEdit* filterEdit_ = nullptr;
  QPlainTextEdit* text_ = nullptr;
};

}  // namespace pdk::gui
