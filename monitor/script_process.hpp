#pragma once
// Runs an archive's trusted pipeline script for the monitor: `pdk run ARCHIVE --trust-script
// SHA256` in its own process (the script needs Python; the monitor does not embed it), its
// output forwarded line by line.

#include <QObject>
#include <QProcess>
#include <QString>

namespace pdk::monitor {

class ScriptProcess : public QObject {
  Q_OBJECT

 public:
  explicit ScriptProcess(QObject* parent = nullptr);
  ~ScriptProcess() override;

  /// Starts `pdk` on the archive's script, trusting `sha256`; `cycles` 0 lets the script decide.
  /// False (and `failed`) when the process cannot start.
  bool start(const QString& pdk, const QString& archive, const QString& sha256, int cycles);
  bool running() const { return process_.state() != QProcess::NotRunning; }
  /// Ends the script as Ctrl-C does (it halts robot and tool, then exits).
  void interrupt();

 signals:
  /// One line the script's process printed (stdout and stderr).
  void line(const QString& text);
  /// The process ended: its exit code (128 + signal when a signal ended it).
  void finished(int exitCode);
  void failed(const QString& why);

 private:
  void readLines();

  QProcess process_;
  QString pending_;
};

}  // namespace pdk::monitor
