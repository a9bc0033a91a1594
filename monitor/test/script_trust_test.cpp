// The monitor and an archive's pipeline script: the trust dialog shows the script and its
// SHA-256 (Cancel is the default), an untrusted script runs nothing, a trusted one runs in its own
// process with its output in the Script tab. Runs under xvfb-run (the window renders with VTK).

#include <filesystem>
#include <fstream>
#include <sstream>

#include <QPushButton>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>

#include "app/view/scene_view.hpp"
#include "engine/archive/archive.hpp"
#include "engine/archive/sha256.hpp"
#include "engine/plugin/registry.hpp"
#include "monitor/monitor_window.hpp"
#include "monitor/script_process.hpp"
#include "monitor/script_trust_dialog.hpp"

using namespace pdk;
using namespace pdk::monitor;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<plugin::Registry> registry() {
  static auto r = [] {
    auto reg = std::make_shared<plugin::Registry>();
    for (const auto& dir : plugin::Registry::defaultPluginDirs())
      if (fs::is_directory(dir)) reg->loadDirectory(dir);
    return reg;
  }();
  return r;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const fs::path kScript = fs::path(PDK_SOURCE_DIR) / "examples/python/pipeline_script/pipeline.py";

/// The ground-truth demo archive with the example pipeline script, packed into `dir`.
fs::path scriptArchive(const fs::path& dir) {
  auto loaded = archive::openArchive(PDK_DEMO_GROUND_TRUTH_ARCHIVE);
  if (!loaded) qFatal("%s", loaded.error().describe().c_str());
  const fs::path folder = dir / "cell";
  fs::copy(loaded->dataDir, folder, fs::copy_options::recursive);
  fs::copy_file(kScript, folder / "pipeline.py");
  const fs::path out = dir / "demo_script.pdk";
  if (auto packed = archive::packDirectory(folder, out); !packed)
    qFatal("%s", packed.error().describe().c_str());
  return out;
}

}  // namespace

class ScriptTrustTest : public QObject {
  Q_OBJECT

 private slots:
  void dialogShowsTheScriptAndItsHash() {
    const QString script = "def run(cell, cycles):\n    cell.begin_cycle()\n";
    const QString sha(64, 'c');
    ScriptTrustDialog dialog("cell.pdk", script, sha);
    QCOMPARE(dialog.shownScript(), script);
    QCOMPARE(dialog.shownSha256(), sha);
    QVERIFY(dialog.cancelButton()->isDefault());  // Enter does not run code
    QTimer::singleShot(0, dialog.cancelButton(), &QPushButton::click);
    QCOMPARE(dialog.exec(), int(QDialog::Rejected));
    QTimer::singleShot(0, dialog.trustButton(), &QPushButton::click);
    QCOMPARE(dialog.exec(), int(QDialog::Accepted));
  }

  void anUntrustedScriptRunsNothing() {
    QTemporaryDir dir;
    const auto archive = scriptArchive(dir.path().toStdString());
    MonitorWindow window(registry());
    QString shownScript, shownSha;
    window.setScriptPrompt([&](const QString&, const QString& script, const QString& sha) {
      shownScript = script;
      shownSha = sha;
      return false;
    });
    const auto status = window.openArchive(archive);
    QVERIFY(!status);
    QVERIFY(QString::fromStdString(status.error().message).contains("not trusted"));
    QCOMPARE(shownScript.toStdString(), readText(kScript));
    QCOMPARE(shownSha.toStdString(), archive::sha256Hex(readText(kScript)));
    QVERIFY(!window.scriptProcess().running());
    QVERIFY(window.scriptOutput().isEmpty());
    QVERIFY(!window.session().archive());  // the pipeline.json of the archive did not load either
  }

  void aTrustedScriptRunsInItsOwnProcess() {
    QTemporaryDir dir;
    const auto archive = scriptArchive(dir.path().toStdString());
    MonitorWindow window(registry());
    window.setScriptPrompt([](const QString&, const QString&, const QString&) { return true; });
    window.setMaxCycles(1);
    QSignalSpy finished(&window.scriptProcess(), &ScriptProcess::finished);
    const auto status = window.openArchive(archive);
    QVERIFY2(status, status ? "" : status.error().describe().c_str());
    QVERIFY(finished.wait(240000));
    const QString output = window.scriptOutput().join('\n');
    QVERIFY2(finished.first().first().toInt() == 0, qPrintable(output));
    QVERIFY2(output.contains("cycle 1: picked: part"), qPrintable(output));
    QVERIFY2(output.contains("summary: 1 picked, 1 cycles (pipeline script)"), qPrintable(output));
  }
};

int main(int argc, char** argv) {
  pdk::gui::SceneView::prepareSurfaceFormat();
  QApplication app(argc, argv);
  ScriptTrustTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "script_trust_test.moc"
