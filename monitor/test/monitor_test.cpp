// Drives pdk-monitor's window on the demo archive: the top bar, counters and statistics follow
// the engine's events; Pause, Stop and Emergency stop act at once; a recorded live run replays to
// the same frames and the same localization results. Runs under xvfb-run (VTK needs OpenGL).

#include <set>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/view/scene_view.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "monitor/event_log_panel.hpp"
#include "monitor/frame_image.hpp"
#include "monitor/monitor_window.hpp"
#include "monitor/replay_panel.hpp"
#include "monitor/replay_session.hpp"
#include "monitor/statistics_panel.hpp"
#include "monitor/twin_controller.hpp"

using namespace pdk;
using namespace pdk::monitor;
using pipeline::EventType;

namespace {

std::shared_ptr<plugin::Registry> registry() {
  static auto r = [] {
    auto reg = std::make_shared<plugin::Registry>();
    for (const auto& dir : plugin::Registry::defaultPluginDirs())
      if (std::filesystem::is_directory(dir)) reg->loadDirectory(dir);
    return reg;
  }();
  return r;
}

/// Every event and report the session sends, in order.
struct Recorder {
  std::vector<pipeline::Event> events;
  std::vector<pipeline::CycleReport> cycles;
  std::vector<pipeline::RunReport> runs;
  std::vector<QString> states;  ///< the model's top-bar word after each event
  int count(EventType type) const {
    return static_cast<int>(
        std::count_if(events.begin(), events.end(), [&](const auto& e) { return e.type == type; }));
  }
};

void attach(MonitorWindow& w, Recorder& r) {
  QObject::connect(&w.session(), &EngineSession::engineEvent, &w, [&](const pipeline::Event& e) {
    r.events.push_back(e);
    r.states.push_back(w.model().stateText());
  });
  QObject::connect(&w.session(), &EngineSession::cycleFinished, &w,
                   [&](const pipeline::CycleReport& c) { r.cycles.push_back(c); });
  QObject::connect(&w.session(), &EngineSession::runFinished, &w,
                   [&](const pipeline::RunReport& run) { r.runs.push_back(run); });
}

bool openAndWait(MonitorWindow& w, double realTimeFactor) {
  QSignalSpy loaded(&w.session(), &EngineSession::loaded);
  SessionOptions options;
  options.realTimeFactor = realTimeFactor;
  if (!w.openArchive(PDK_DEMO_ARCHIVE, options)) return false;
  if (!loaded.wait(120000)) return false;
  return loaded.front().at(0).toBool();
}

/// Waits until the model reports `activity` (processing events meanwhile).
bool waitForState(MonitorWindow& w, const QString& state, int timeoutMs = 60000) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < timeoutMs) {
    if (w.model().stateText() == state) return true;
    QTest::qWait(2);
  }
  return false;
}

}  // namespace

class MonitorTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY2(std::filesystem::exists(PDK_DEMO_ARCHIVE),
             "build the demo archive first (target pdk_demo_archive)");
    QVERIFY(registry()->find(ServiceType::Capture3D, "VirtualCapture") != nullptr);
    QVERIFY(recording_.isValid());
  }

  void stateCountersAndStatisticsFollowTheEngine() {
    MonitorWindow w(registry());
    w.show();
    Recorder r;
    attach(w, r);
    QVERIFY(openAndWait(w, 0.0));
    QCOMPARE(w.model().stateText(), QString("idle"));
    w.setRecordFolder(recording_.path().toStdString());
    w.toggleRecording();
    QVERIFY(w.session().recording());
    w.setMaxCycles(3);
    w.start();
    QTRY_VERIFY_WITH_TIMEOUT(!r.runs.empty(), 300000);
    QTRY_VERIFY(!w.session().busy());
    w.toggleRecording();
    QVERIFY(!w.session().recording());

    const auto& run = r.runs.front();
    QCOMPARE(static_cast<int>(run.cycles.size()), 3);
    // Counters follow the cycle reports.
    const auto& c = w.model().counters();
    QCOMPARE(c.cycles, 3);
    QCOMPARE(c.picks, run.picks);
    QCOMPARE(c.failures, run.failedCycles);
    QCOMPARE(c.faults, r.count(EventType::Fault));
    QCOMPARE(c.framesCaptured, r.count(EventType::FrameCaptured));
    QVERIFY(c.picks >= 1);
    QCOMPARE(w.model().currentCycle(), run.cycles.back().cycle);
    // Statistics: one row and one chart bar per cycle, figures equal to the engine's.
    QCOMPARE(w.statistics().rowCount(), 3);
    for (std::size_t i = 0; i < run.cycles.size(); ++i) {
      QCOMPARE(w.model().cycles()[i].cycle, run.cycles[i].cycle);
      QVERIFY(w.model().cycles()[i].outcome == run.cycles[i].outcome);
      QCOMPARE(w.model().cycles()[i].cycleSeconds(), run.cycles[i].cycleSeconds());
      QCOMPARE(w.model().cycles()[i].compute.planning, run.cycles[i].compute.planning);
    }
    QVERIFY(w.statistics().totalsText().contains(QString("%1 picks").arg(run.picks)));
    // The top bar went through the cycle's activities and ends idle with the last cycle number.
    std::set<QString> seen(r.states.begin(), r.states.end());
    for (const char* s :
         {"capturing", "localizing", "grasping", "planning", "moving", "picking", "dropping"})
      QVERIFY2(seen.contains(s), s);
    QCOMPARE(w.model().stateText(), QString("idle"));
    QVERIFY(w.topBarText().contains(QString("cycle %1").arg(run.cycles.back().cycle)));
    // The event log holds every event; the filters pick the right ones.
    QCOMPARE(static_cast<int>(w.model().log().size()), static_cast<int>(r.events.size()));
    w.eventLog().setFilter(LogFilter::All);
    QCOMPARE(w.eventLog().visibleLines(), static_cast<int>(r.events.size()));
    w.eventLog().setFilter(LogFilter::Perception);
    QCOMPARE(w.eventLog().visibleLines(),
             r.count(EventType::FrameCaptured) + r.count(EventType::PosesFound));
    w.eventLog().setFilter(LogFilter::All, "cycle 2 finished");
    QCOMPARE(w.eventLog().visibleLines(), 1);
    // The twin got the cloud and moved the robot; the frame image is shown.
    QVERIFY(w.twin().cloudPointsShown() > 10000);
    QVERIFY(w.twin().robotUpdates() > 0);
    QVERIFY(!w.frameImage().image().isNull());
    const QImage shot = w.view().snapshot();
    QVERIFY(!shot.isNull());
    QVERIFY(shot.width() > 100);

    // Keep what the replay test compares with.
    for (const auto& e : r.events) {
      if (e.type == EventType::FrameCaptured) liveFrames_.push_back(e.frame);
      if (e.type == EventType::PosesFound) livePoses_.push_back(e.poses);
    }
    livePipeline_ = w.session().archive()->pipeline;
  }

  void replayShowsTheSameFramesAndPoses() {
    QVERIFY(!liveFrames_.empty());
    QCOMPARE(livePoses_.size(), liveFrames_.size());
    MonitorWindow w(registry());
    w.show();
    QVERIFY(openAndWait(w, 0.0));
    auto& panel = w.replay();
    QVERIFY2(panel.openRecording(recording_.path()), qPrintable(panel.statusText()));
    const auto& loc = livePipeline_.services.at(ServiceType::Localization);
    for (std::size_t i = 0; i < liveFrames_.size(); ++i) {
      panel.showFrame(static_cast<int>(i));
      QCOMPARE(panel.currentFrame(), static_cast<int>(i));
      panel.choose({loc.plugin, loc.params}, std::nullopt);
      QSignalSpy done(&panel, &ReplayPanel::finishedRun);
      panel.runOnFrame();
      QVERIFY(done.wait(60000));
      QVERIFY2(panel.lastResult().has_value(), qPrintable(panel.statusText()));
      const auto& poses = panel.lastResult()->poses;
      const auto& live = livePoses_[i];
      QCOMPARE(poses.size(), live.size());
      for (std::size_t k = 0; k < poses.size(); ++k) {
        QCOMPARE(poses[k].id, live[k].id);
        QCOMPARE(poses[k].score, live[k].score);
        QVERIFY(poses[k].pose.isApprox(live[k].pose, 1e-12));
      }
    }
    // The frames themselves are the live ones.
    ReplaySession session(registry());
    QVERIFY(session.open(recording_.path().toStdString()));
    QCOMPARE(session.frameCount(), liveFrames_.size());
    for (std::size_t i = 0; i < liveFrames_.size(); ++i) {
      auto frame = session.frame(i);
      QVERIFY(frame.has_value());
      const auto& a = **frame;
      const auto& b = *liveFrames_[i];
      QCOMPARE(a.sequence, b.sequence);
      QCOMPARE(a.cloud.points.size(), b.cloud.points.size());
      QCOMPARE(a.cloud.validCount(), b.cloud.validCount());
      for (std::size_t p = 0; p < a.cloud.points.size(); p += 997)
        QVERIFY(a.cloud.points[p] == b.cloud.points[p] ||
                (!a.cloud.isValid(p) && !b.cloud.isValid(p)));
      QVERIFY(a.worldFromCamera.isApprox(b.worldFromCamera, 1e-12));
    }
    // A wrong parameter is refused with the engine's message, nothing crashes.
    panel.choose({loc.plugin, {{"min_support", 7.0}}}, std::nullopt);  // range 0.01 to 1
    QSignalSpy done(&panel, &ReplayPanel::finishedRun);
    panel.runOnFrame();
    QTRY_VERIFY(done.count() == 1);
    QVERIFY(!panel.lastResult() || panel.statusText().contains("min_support"));
    QVERIFY(panel.statusText().contains("min_support"));
  }

  void pauseStopAndEmergencyStopActAtOnce() {
    MonitorWindow w(registry());
    w.show();
    Recorder r;
    attach(w, r);
    QVERIFY(openAndWait(w, 1.0));  // the virtual robot moves in real time
    auto sim = w.session().simulation();
    QVERIFY(sim != nullptr);

    // Pause while the robot moves: the engine is paused the moment the call returns, the top bar
    // shows it as soon as the event arrives, and no further step starts.
    w.start();
    QVERIFY(waitForState(w, "moving"));
    w.pause();
    QVERIFY(w.session().state() == pipeline::CycleState::Paused);
    QVERIFY(waitForState(w, "paused", 1000));
    // The motion under way ends, then nothing moves.
    std::vector<double> before;
    QTRY_VERIFY_WITH_TIMEOUT(([&] {
                               auto q = sim->joints();
                               const bool still = q == before;
                               before = q;
                               QTest::qWait(100);
                               return still && q == sim->joints();
                             }()),
                             20000);
    const int stepsAtPause = r.count(EventType::StepExecuted);
    QTest::qWait(500);
    QCOMPARE(r.count(EventType::StepExecuted), stepsAtPause);
    QCOMPARE(sim->joints(), before);
    QVERIFY(w.session().state() == pipeline::CycleState::Paused);
    w.start();  // resume
    QTRY_VERIFY_WITH_TIMEOUT(r.count(EventType::StepExecuted) > stepsAtPause, 30000);

    // Emergency stop in the middle of a motion (one before the grip, so no part hangs on the
    // tool): the runner is faulted when the call returns and the robot stops within one control
    // period of the virtual controller (4 ms).
    QVERIFY(waitForState(w, "planning", 60000));
    QVERIFY(waitForState(w, "moving", 60000));
    QElapsedTimer timer;
    timer.start();
    bool moving = false;
    while (!moving && timer.elapsed() < 60000) {  // until the joints are seen changing
      const auto q1 = sim->joints();
      QTest::qWait(10);
      moving = sim->joints() != q1;
    }
    QVERIFY(moving);
    w.emergencyStop();
    QVERIFY(w.session().state() == pipeline::CycleState::Faulted);
    QTest::qWait(8);
    const auto halted = sim->joints();
    QTest::qWait(400);
    QCOMPARE(sim->joints(), halted);
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy(), 20000);
    QTRY_COMPARE(w.model().stateText(), QString("fault"));
    QVERIFY(w.model().fault().has_value());
    QVERIFY(w.model().fault()->title.contains("Emergency stop"));
    QVERIFY(w.model().fault()->actions.contains(OperatorAction::Retry));
    QVERIFY(!r.runs.empty());
    QVERIFY(r.runs.back().cycles.back().outcome == pipeline::CycleOutcome::Aborted);
    // Step and Start are refused while faulted; nothing breaks.
    w.step();
    w.start();
    QVERIFY(!w.session().busy());
    w.reset();
    QVERIFY(w.session().state() == pipeline::CycleState::Idle);
    QVERIFY(!w.model().fault().has_value());

    // Stop: the cycle under way ends, then the run.
    const std::size_t runsBefore = r.runs.size();
    w.start();
    QVERIFY(waitForState(w, "moving", 60000));
    const int cycleAtStop = w.model().currentCycle();
    w.stop();
    QVERIFY(w.session().state() == pipeline::CycleState::Stopping);
    QTRY_VERIFY_WITH_TIMEOUT(r.runs.size() > runsBefore, 120000);
    QCOMPARE(QString::fromStdString(r.runs.back().endReason), QString("stopped by the operator"));
    QCOMPARE(r.runs.back().cycles.back().cycle, cycleAtStop);
    QTRY_COMPARE(w.model().stateText(), QString("idle"));
  }

 private:
  QTemporaryDir recording_;
  std::vector<std::shared_ptr<const Frame>> liveFrames_;
  std::vector<std::vector<ObjectPose>> livePoses_;
  pipeline::PipelineSpec livePipeline_;
};

int main(int argc, char** argv) {
  pdk::gui::SceneView::prepareSurfaceFormat();
  QApplication app(argc, argv);
  MonitorTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "monitor_test.moc"
