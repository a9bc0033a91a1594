#include "monitor/script_process.hpp"

#include <csignal>

#include <unistd.h>

namespace pdk::monitor {

ScriptProcess::ScriptProcess(QObject* parent) : QObject(parent) {
  process_.setProcessChannelMode(QProcess::MergedChannels);
  // A process group of its own: interrupt() reaches pdk and the script's Python process, as
  // Ctrl-C in a terminal does.
  process_.setChildProcessModifier([] { ::setpgid(0, 0); });
  connect(&process_, &QProcess::readyRead, this, &ScriptProcess::readLines);
  connect(&process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
    readLines();
    if (!pending_.isEmpty()) emit line(std::exchange(pending_, QString()));
    emit finished(status == QProcess::CrashExit ? 128 + SIGKILL : code);
  });
}

ScriptProcess::~ScriptProcess() {
  if (running()) {
    interrupt();
    if (!process_.waitForFinished(10000)) process_.kill();
    process_.waitForFinished(2000);
  }
}

bool ScriptProcess::start(const QString& pdk, const QString& archive, const QString& sha256,
                          int cycles) {
  if (running()) {
    emit failed(tr("a pipeline script is running already"));
    return false;
  }
  pending_.clear();
  process_.start(pdk, {QStringLiteral("run"), archive, QStringLiteral("--trust-script"), sha256,
                       QStringLiteral("--cycles"), QString::number(cycles)});
  if (!process_.waitForStarted(10000)) {
    emit failed(tr("cannot start '%1' for the pipeline script: %2").arg(pdk, process_.errorString()));
    return false;
  }
  return true;
}

void ScriptProcess::interrupt() {
  if (running()) ::kill(-static_cast<pid_t>(process_.processId()), SIGINT);
}

void ScriptProcess::readLines() {
  pending_ += QString::fromUtf8(process_.readAll());
  for (qsizetype end = pending_.indexOf('\n'); end >= 0; end = pending_.indexOf('\n')) {
    emit line(pending_.left(end));
    pending_.remove(0, end + 1);
  }
}

}  // namespace pdk::monitor
