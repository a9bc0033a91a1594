// The monitor's device strip on a cell whose robot is SocketRobotControl against `pdk robot-sim`
// started by the test: connected once loaded, and when robot-sim is killed mid-run the strip says
// the robot link is lost, naming the device and its address, and what to do.

#include <fstream>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "engine/archive/archive.hpp"
#include "engine/plugin/registry.hpp"
#include "monitor/device_panel.hpp"
#include "monitor/monitor_window.hpp"
#include "tests/devices/robot_sim_process.hpp"

using namespace pdk;
using namespace pdk::monitor;
namespace fs = std::filesystem;

class DevicePanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    registry_ = std::make_shared<plugin::Registry>();
    registry_->loadDirectory(PDK_BUILD_PLUGIN_DIR);
    QVERIFY2(registry_->find(ServiceType::RobotControl, "SocketRobotControl"),
             "the SocketRobotControl plugin is not built");
  }

  void aRobotLinkLostMidRunIsShownInPlainWords() {
    const fs::path demo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
    std::string problem;
    auto sim = test_devices::RobotSim::start(demo.string(), {"--real-time-factor", "0.5"}, problem);
    QVERIFY2(sim, problem.c_str());
    const fs::path archive = socketArchive(demo, sim->port());
    QVERIFY(!archive.empty());

    MonitorWindow w(registry_);
    w.resize(1600, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy loaded(&w.session(), &EngineSession::loaded);
    QVERIFY(w.openArchive(archive));
    QVERIFY(loaded.wait(120000));
    QVERIFY2(loaded.front().at(0).toBool(), qPrintable(loaded.front().at(1).toString()));
    DevicePanel& devices = w.devices();
    const QString where = QString("SocketRobotControl at 127.0.0.1:%1").arg(sim->port());
    QTRY_COMPARE_WITH_TIMEOUT(devices.stateText("robot_control"), QString("connected"), 10000);
    QCOMPARE(devices.lineText("robot_control"), "Robot: " + where + " - connected");
    QVERIFY(devices.stateText("localization").isEmpty());  // an algorithm, no device
    QVERIFY(devices.stateText("gripper_control").isEmpty());  // VirtualGripper
    QVERIFY(devices.lostText().isEmpty());

    // Kill the robot once its first motion of the cycle is done: the next one finds no robot.
    bool moved = false;
    connect(&w.session(), &EngineSession::engineEvent, &w, [&](const pipeline::Event& e) {
      if (e.type == pipeline::EventType::StepExecuted) moved = true;
    });
    w.setMaxCycles(1);
    w.start();
    QTRY_VERIFY_WITH_TIMEOUT(moved, 120000);
    screenshot(w, "monitor_devices_connected.png");
    sim->killNow();
    QTRY_COMPARE_WITH_TIMEOUT(devices.stateText("robot_control"), QString("lost"), 20000);
    const QString lost = devices.lostText();
    QVERIFY2(lost.startsWith("Robot link lost: " + where + " stopped answering."), qPrintable(lost));
    QVERIFY2(lost.contains("Check the cable and the robot program, then reset and press Start."),
             qPrintable(lost));
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy(), 30000);
    QVERIFY(w.session().state() == pipeline::CycleState::Faulted);
    screenshot(w, "monitor_devices_lost.png");

    // After a reset, Start tries the lost robot again: it still does not answer, so it stays
    // lost and the cell faulted.
    w.reset();
    QVERIFY(w.session().state() == pipeline::CycleState::Idle);
    w.start();
    QTRY_VERIFY2_WITH_TIMEOUT(devices.lostText().contains(where + " still does not answer"),
                              qPrintable(devices.lostText()), 10000);
    QCOMPARE(devices.stateText("robot_control"), QString("lost"));
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy(), 30000);
    QVERIFY(w.session().state() == pipeline::CycleState::Faulted);
  }

 private:
  /// The demo cell with SocketRobotControl at 127.0.0.1:port as its robot, packed as an archive.
  fs::path socketArchive(const fs::path& demo, int port) {
    const fs::path cell = fs::path(dir_.path().toStdString()) / "cell";
    std::error_code error;
    fs::copy(demo, cell, fs::copy_options::recursive, error);
    if (error) return {};
    nlohmann::json pipeline;
    std::ifstream(cell / "pipeline.json") >> pipeline;
    pipeline["services"]["robot_control"] = {
        {"plugin", "SocketRobotControl"}, {"params", {{"host", "127.0.0.1"}, {"port", port}}}};
    std::ofstream(cell / "pipeline.json") << pipeline.dump(2);
    const fs::path archive = fs::path(dir_.path().toStdString()) / "socket_robot.pdk";
    auto packed = archive::packDirectory(cell, archive, registry_.get());
    if (!packed) qWarning("%s", packed.error().message.c_str());
    return packed ? archive : fs::path();
  }

  /// PDK_TEST_SCREENSHOTS=DIR keeps pictures of the device strip, for the docs.
  void screenshot(MonitorWindow& w, const QString& name) {
    const QString shots = qEnvironmentVariable("PDK_TEST_SCREENSHOTS");
    if (shots.isEmpty()) return;
    QTest::qWait(200);
    QVERIFY(w.grab().save(shots + "/" + name, "PNG"));
  }

  std::shared_ptr<plugin::Registry> registry_;
  QTemporaryDir dir_;
};

QTEST_MAIN(DevicePanelTest)
#include "device_panel_test.moc"
