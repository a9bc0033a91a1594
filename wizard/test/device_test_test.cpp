// The services page's "Test connection" for device plugins, against `pdk robot-sim` and the PLC
// emulator on loopback: a robot or gripper that answers is reported connected with what it
// reports, a closed port is reported not connected naming the address and what to check, and
// virtual plugins get no button.

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/widgets/schema_form.hpp"
#include "engine/archive/archive.hpp"
#include "engine/plugin/registry.hpp"
#ifdef PDK_HAVE_MODBUS
#include "tests/devices/plc_emulator_process.hpp"
#endif
#include "tests/devices/loopback_port.hpp"
#include "tests/devices/robot_sim_process.hpp"
#include "wizard/pages/device_test_panel.hpp"
#include "wizard/pages/services_page.hpp"
#include "wizard/wizard_window.hpp"

using namespace pdk;
namespace fs = std::filesystem;

class DeviceTestTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("PickingDK-test");
    registry_.loadDirectory(PDK_PLUGIN_DIR);
    QVERIFY2(registry_.find(ServiceType::RobotControl, "SocketRobotControl"),
             "the SocketRobotControl plugin is not built");
    demo_ = fs::path(dir_.path().toStdString()) / "demo.pdk";
    auto packed = archive::packDirectory(fs::path(PDK_SOURCE_DIR) / "resources/cells/demo", demo_,
                                         &registry_);
    QVERIFY2(packed.has_value(), packed ? "" : packed.error().message.c_str());
  }

  void virtualPluginsHaveNoTestButton() {
    wizard::WizardWindow w(registry_);
    auto* page = openServices(w);
    QVERIFY(page);
    QCOMPARE(page->implementationBox(ServiceType::RobotControl)->currentData().toString(),
             QString("VirtualRobotControl"));
    QVERIFY(!page->deviceTest(ServiceType::RobotControl)->isVisible());
    QVERIFY(!page->deviceTest(ServiceType::Localization)->isVisible());
    QVERIFY(page->choose(ServiceType::RobotControl, "SocketRobotControl"));
    QVERIFY(page->deviceTest(ServiceType::RobotControl)->isVisible());
  }

  // A camera is a device too: its form (generated from GenICamCapture's schema) names how it is
  // found, and its test button is there.
  void theCameraFormHasItsTestButton() {
    if (!registry_.find(ServiceType::Capture3D, "GenICamCapture"))
      QSKIP("built without Aravis: no GenICamCapture");
    wizard::WizardWindow w(registry_);
    auto* page = openServices(w);
    QVERIFY(page);
    QVERIFY(page->choose(ServiceType::Capture3D, "GenICamCapture"));
    auto* test = page->deviceTest(ServiceType::Capture3D);
    QVERIFY(test && test->isVisible() && test->button()->isEnabled());
    QVERIFY(test->resultLabel()->text().isEmpty());
    const auto values = page->form(ServiceType::Capture3D)->values();
    QVERIFY(values.contains("serial") && values.contains("address"));
    screenshot(w, page, ServiceType::Capture3D, "device_form_camera.png", true);
  }

  void aRobotThatAnswersIsConnected() {
    std::string problem;
    auto sim = test_devices::RobotSim::start(
        (fs::path(PDK_SOURCE_DIR) / "resources/cells/demo").string(), {}, problem);
    QVERIFY2(sim, problem.c_str());
    wizard::WizardWindow w(registry_);
    auto* page = openServices(w);
    QVERIFY(page);
    auto* test = choosePort(page, ServiceType::RobotControl, "SocketRobotControl", sim->port());
    QVERIFY(test);
    QTest::mouseClick(test->button(), Qt::LeftButton);
    QVERIFY(!test->button()->isEnabled());  // the GUI runs on while the test connects
    QVERIFY(test->running());
    QTRY_VERIFY_WITH_TIMEOUT(!test->running() && test->button()->isEnabled(), 20000);
    const QString text = test->resultLabel()->text();
    const QString where = QString("SocketRobotControl at 127.0.0.1:%1").arg(sim->port());
    QVERIFY2(text.startsWith("Connected to " + where + " (6 joints at ["), qPrintable(text));
    // The test disconnected again: a new connection (the wizard's or anyone's) is served.
    QTest::mouseClick(test->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!test->running() && test->button()->isEnabled(), 20000);
    QVERIFY2(test->resultLabel()->text().startsWith("Connected to " + where), qPrintable(text));
    screenshot(w, page, ServiceType::RobotControl, "device_test_connected.png");
  }

  void thePlcAnswersForTheRobotAndTheGripper() {
#ifndef PDK_HAVE_MODBUS
    QSKIP("built without libmodbus: no PlcRobotControl, ModbusGripper or PLC emulator");
#else
    std::string problem;
    test_devices::PlcEmulator::Options options;
    options.home = {0, -0.5288, 0.3996, 0, 1.7, 0};
    auto plc = test_devices::PlcEmulator::start(options, problem);
    QVERIFY2(plc, problem.c_str());
    wizard::WizardWindow w(registry_);
    auto* page = openServices(w);
    QVERIFY(page);
    const QString where = QString("at 127.0.0.1:%1").arg(plc->port());
    auto* robot = choosePort(page, ServiceType::RobotControl, "PlcRobotControl", plc->port());
    QVERIFY(robot);
    QTest::mouseClick(robot->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!robot->running() && robot->button()->isEnabled(), 20000);
    QVERIFY2(robot->resultLabel()->text().startsWith("Connected to PlcRobotControl " + where +
                                                     " (6 joints at [0.0, -30.3, 22.9, 0.0, 97.4, 0.0] deg)"),
             qPrintable(robot->resultLabel()->text()));
    auto* gripper = choosePort(page, ServiceType::GripperControl, "ModbusGripper", plc->port());
    QVERIFY(gripper);
    QTest::mouseClick(gripper->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!gripper->running() && gripper->button()->isEnabled(), 20000);
    QCOMPARE(gripper->resultLabel()->text(),
             "Connected to ModbusGripper " + where + " (it holds no part).");
    screenshot(w, page, ServiceType::GripperControl, "device_test_gripper.png");
#endif
  }

  void aClosedPortSaysWhereAndWhatToCheck() {
    wizard::WizardWindow w(registry_);
    auto* page = openServices(w);
    QVERIFY(page);
    const int port = test_devices::unusedLoopbackPort();
    auto* test = choosePort(page, ServiceType::RobotControl, "SocketRobotControl", port);
    QVERIFY(test);
    QSignalSpy finished(test, &wizard::DeviceTestPanel::finished);
    QTest::mouseClick(test->button(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!test->running() && test->button()->isEnabled(), 20000);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    const QString text = test->resultLabel()->text();
    QVERIFY2(text.startsWith(QString("Not connected: SocketRobotControl at 127.0.0.1:%1").arg(port)),
             qPrintable(text));
    QVERIFY2(text.contains("check that the robot controller is on") && text.contains("test again"),
             qPrintable(text));
    screenshot(w, page, ServiceType::RobotControl, "device_test_failed.png");
  }

 private:
  wizard::ServicesPage* openServices(wizard::WizardWindow& w) {
    w.setInteractive(false);
    w.resize(1400, 900);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) || !w.openFile(demo_)) return nullptr;
    auto* page = w.page<wizard::ServicesPage>();
    for (int i = 0; page && i < w.pageCount(); ++i)
      if (w.page(i) == page) return w.goTo(i) ? page : nullptr;
    return nullptr;
  }

  /// `plugin` for `service`, its form set to 127.0.0.1:port; its test panel.
  wizard::DeviceTestPanel* choosePort(wizard::ServicesPage* page, ServiceType service,
                                      const QString& plugin, int port) {
    if (!page->choose(service, plugin)) return nullptr;
    auto* form = page->form(service);
    auto values = form->values();
    values["host"] = "127.0.0.1";
    values["port"] = port;
    form->setValues(values);
    if (form->values().value("port", 0) != port) return nullptr;
    auto* test = page->deviceTest(service);
    return test && test->isVisible() ? test : nullptr;
  }

  /// PDK_TEST_SCREENSHOTS=DIR keeps a picture of the robot's form and the result, for the docs.
  /// `fromTop`: the service's box from its top (a long form), else its test button in view.
  void screenshot(wizard::WizardWindow& w, wizard::ServicesPage* page, ServiceType service,
                  const QString& name, bool fromTop = false) {
    const QString shots = qEnvironmentVariable("PDK_TEST_SCREENSHOTS");
    if (shots.isEmpty()) return;
    QTest::qWait(50);  // the chosen plugin's form is laid out
    if (auto* scroll = page->findChild<QScrollArea*>()) {
      if (fromTop)
        scroll->verticalScrollBar()->setValue(page->implementationBox(service)->parentWidget()->y() - 10);
      else
        scroll->ensureWidgetVisible(page->deviceTest(service), 50, 200);
    }
    QTest::qWait(100);
    QVERIFY(w.grab().save(shots + "/" + name));
  }

  plugin::Registry registry_;
  QTemporaryDir dir_;
  fs::path demo_;
};

QTEST_MAIN(DeviceTestTest)
#include "device_test_test.moc"
