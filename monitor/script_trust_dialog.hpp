#pragma once
// The question the monitor asks before an archive's pipeline script (pipeline.py) runs: the
// script itself and its SHA-256, with Trust and Cancel.

#include <QDialog>
#include <QString>

class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace pdk::monitor {

/// Shows an archive's pipeline script and its SHA-256; accepted only by the Trust button.
class ScriptTrustDialog : public QDialog {
  Q_OBJECT

 public:
  ScriptTrustDialog(const QString& archive, const QString& script, const QString& sha256,
                    QWidget* parent = nullptr);

  QString shownScript() const;
  QString shownSha256() const;
  QPushButton* trustButton() const { return trust_; }
  QPushButton* cancelButton() const { return cancel_; }

 private:
  QPlainTextEdit* script_ = nullptr;
  QLabel* sha_ = nullptr;
  QPushButton* trust_ = nullptr;
  QPushButton* cancel_ = nullptr;
};

}  // namespace pdk::monitor
