// pdk-monitor ARCHIVE: the operator's screen. Runs the archive's pipeline in the embedded engine
// and shows the cell as a 3D digital twin; replays recorded frames offline.
//
//   pdk-monitor ARCHIVE [--cycles N] [--no-start] [--exit-when-done] [--record DIR]
//               [--replay DIR] [--headless-screenshots DIR] [--plugin-dir DIR]...

#include <cstdio>
#include <exception>
#include <iostream>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QTemporaryDir>
#include <QTimer>

#include "app/view/scene_view.hpp"
#include "engine/plugin/registry.hpp"
#include "monitor/monitor_window.hpp"
#include "monitor/replay_panel.hpp"
#include "monitor/twin_controller.hpp"

namespace {

using namespace pdk;
using namespace pdk::monitor;

/// Catches what a slot throws, so nothing the operator does ends the program.
class SafeApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    try {
      return QApplication::notify(receiver, event);
    } catch (const std::exception& e) {
      std::cerr << "pdk-monitor: internal error handled: " << e.what() << "\n";
    } catch (...) {
      std::cerr << "pdk-monitor: unknown internal error handled\n";
    }
    return false;
  }
};

std::shared_ptr<plugin::Registry> loadPlugins(const QStringList& dirs) {
  auto registry = std::make_shared<plugin::Registry>();
  std::vector<std::filesystem::path> paths;
  for (const auto& d : dirs) paths.emplace_back(d.toStdString());
  if (paths.empty()) paths = plugin::Registry::defaultPluginDirs();
  for (const auto& dir : paths) {
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& error : registry->loadDirectory(dir))
      std::cerr << "pdk-monitor: warning: " << error.describe() << "\n";
  }
  return registry;
}

void printCycle(const pipeline::CycleReport& r) {
  std::printf("cycle %d: %s | cycle time %.2f s | compute %.3f s | %d poses%s%s\n", r.cycle,
              std::string(pipeline::toString(r.outcome)).c_str(), r.cycleSeconds(),
              r.compute.total(), r.posesFound, r.message.empty() ? "" : " | ", r.message.c_str());
  std::fflush(stdout);
}

/// The headless screenshot script: a live run with a mid-cycle picture, then the replay view.
class ScreenshotScript : public QObject {
 public:
  ScreenshotScript(MonitorWindow& window, QString dir, QString replayDir, int cycles)
      : window_(window), dir_(std::move(dir)), replayDir_(std::move(replayDir)), cycles_(cycles) {
    QDir().mkpath(dir_);
    connect(&window_.session(), &EngineSession::loaded, this, [this](bool ok, const QString& text) {
      if (!ok) return fail("loading failed: " + text);
      if (replayDir_.isEmpty()) {
        recording_ = std::make_unique<QTemporaryDir>();
        replayDir_ = recording_->path();
        window_.setRecordFolder(replayDir_.toStdString());
        window_.toggleRecording();
      }
      window_.setMaxCycles(cycles_);
      // Mid-cycle: hold the cell once the robot has reached into the bin for its first pick.
      window_.session().pauseWhen([](const pipeline::Event& e) {
        return e.type == pipeline::EventType::ActivityChanged &&
               e.activity == pipeline::Activity::Picking;
      });
      window_.start();
    });
    connect(&window_.session(), &EngineSession::engineEvent, this,
            [this](const pipeline::Event& e) {
              // Paused mid-cycle (pauseWhen above): picture once the robot stands still, then go
              // on.
              if (!liveShot_ && e.type == pipeline::EventType::StateChanged &&
                  e.state == pipeline::CycleState::Paused) {
                liveShot_ = true;
                QTimer::singleShot(2500, this, [this] {
                  shoot("monitor_live.png", "statistics");
                  shoot("monitor_live_image.png", "image");
                  window_.start();  // resume
                });
              }
            });
    connect(&window_.session(), &EngineSession::runFinished, this,
            [this](const pipeline::RunReport&) {
              if (!liveShot_) shoot("monitor_live.png", "statistics");
              shoot("monitor_log.png", "log");
              window_.toggleRecording();  // ends the recording
              window_.showPanel("replay");
              if (!window_.replay().openRecording(replayDir_))
                return fail(window_.replay().statusText());
              window_.replay().showFrame(0);
              connect(&window_.replay(), &ReplayPanel::finishedRun, this, [this] {
                shoot("monitor_replay.png", "replay");
                std::cout << "replay: " << window_.replay().statusText().toStdString() << "\n";
                QApplication::exit(window_.replay().lastResult() ? 0 : 1);
              });
              window_.replay().runOnFrame();
            });
  }

 private:
  void shoot(const QString& name, const QString& panel) {
    window_.showPanel(panel);
    QApplication::processEvents();
    window_.twin().sample();
    const QString file = dir_ + "/" + name;
    window_.view().snapshot();  // renders the twin now, so the window picture holds this frame
    const bool ok = window_.grab().save(file, "PNG");
    std::cout << (ok ? "wrote " : "could not write ") << file.toStdString() << "\n";
  }
  void fail(const QString& why) {
    std::cerr << "pdk-monitor: " << why.toStdString() << "\n";
    QApplication::exit(1);
  }

  MonitorWindow& window_;
  QString dir_;
  QString replayDir_;
  int cycles_;
  bool liveShot_ = false;
  std::unique_ptr<QTemporaryDir> recording_;
};

}  // namespace

int main(int argc, char** argv) {
  gui::SceneView::prepareSurfaceFormat();
  SafeApplication app(argc, argv);
  QApplication::setApplicationName("pdk-monitor");

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "PickingDK monitor: runs a pipeline archive as a live digital twin");
  parser.addHelpOption();
  parser.addPositionalArgument("archive", "Pipeline archive (.pdk) to run");
  QCommandLineOption cycles("cycles", "Cycles a Start runs; 0 runs until the bin is empty", "N",
                            "0");
  QCommandLineOption noStart("no-start",
                             "Wait for the operator's Start instead of starting at once");
  QCommandLineOption exitWhenDone("exit-when-done",
                                  "Quit when the run ends (exit 0 when the bin is empty)");
  QCommandLineOption record("record", "Record the session's frames and events into DIR", "DIR");
  QCommandLineOption replay("replay", "Open a recording in the replay panel", "DIR");
  QCommandLineOption shots(
      "headless-screenshots",
      "Run --cycles cycles (default 2), write screenshots of the live twin and of "
      "the replay view into DIR, then quit",
      "DIR");
  QCommandLineOption pluginDir("plugin-dir", "Load plugins from DIR instead of the default folders",
                               "DIR");
  QCommandLineOption realTime(
      "real-time-factor",
      "Wall-clock seconds per simulated second of the virtual robot (0: as fast "
      "as possible)",
      "F", "1");
  parser.addOptions({cycles, noStart, exitWhenDone, record, replay, shots, pluginDir, realTime});
  parser.process(app);
  if (parser.positionalArguments().size() != 1) {
    std::cerr
        << "pdk-monitor: give one pipeline archive, e.g. pdk-monitor resources/cells/demo.pdk\n";
    return 2;
  }
  bool ok = true;
  int maxCycles = parser.value(cycles).toInt(&ok);
  if (!ok || maxCycles < 0) {
    std::cerr << "pdk-monitor: --cycles wants a number >= 0\n";
    return 2;
  }
  const double factor = parser.value(realTime).toDouble(&ok);
  if (!ok || factor < 0 || factor > 10) {
    std::cerr << "pdk-monitor: --real-time-factor wants a number in 0..10\n";
    return 2;
  }

  auto registry = loadPlugins(parser.values(pluginDir));
  MonitorWindow window(registry);
  SessionOptions options;
  options.realTimeFactor = factor;
  if (auto status = window.openArchive(parser.positionalArguments().front().toStdString(), options);
      !status) {
    std::cerr << "pdk-monitor: " << status.error().describe() << "\n";
    return 1;
  }
  QObject::connect(&window.session(), &EngineSession::cycleFinished, &printCycle);
  window.show();

  std::unique_ptr<ScreenshotScript> script;
  if (parser.isSet(shots)) {
    if (!parser.isSet(cycles)) maxCycles = 2;
    window.resize(1800, 1000);
    script = std::make_unique<ScreenshotScript>(window, parser.value(shots), parser.value(replay),
                                                maxCycles);
    return app.exec();
  }

  window.setMaxCycles(maxCycles);
  if (parser.isSet(replay)) {
    window.showPanel("replay");
    window.replay().openRecording(parser.value(replay));
  }
  if (parser.isSet(record)) window.setRecordFolder(parser.value(record).toStdString());
  QObject::connect(&window.session(), &EngineSession::loaded, &window,
                   [&](bool loaded, const QString&) {
                     if (!loaded) {
                       if (parser.isSet(exitWhenDone)) QApplication::exit(1);
                       return;
                     }
                     if (parser.isSet(record)) window.toggleRecording();
                     if (!parser.isSet(noStart)) window.start();
                   });
  QObject::connect(
      &window.session(), &EngineSession::runFinished, &window, [&](const pipeline::RunReport& r) {
        std::printf("summary: %d picked, %d failed cycles, %zu cycles, %s; ended: %s\n", r.picks,
                    r.failedCycles, r.cycles.size(), r.binEmpty ? "bin empty" : "bin not empty",
                    r.endReason.c_str());
        std::fflush(stdout);
        if (parser.isSet(exitWhenDone)) {
          if (window.session().recording()) window.toggleRecording();
          QApplication::exit(r.binEmpty ? 0 : 1);
        }
      });
  return app.exec();
}
