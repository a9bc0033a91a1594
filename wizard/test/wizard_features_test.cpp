// The wizard's 3D editing features on the demo cell, driven through the widgets: the tool drawn
// at each grasp point, the bundled tools, dragging the TCP frame (inverse kinematics, undo, an
// unreachable target), and clicks that go through markers to the part.

#include <set>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QScrollBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "app/view/cell_scene.hpp"
#include "app/view/scene_view.hpp"
#include "app/view/tcp_handle.hpp"
#include "app/widgets/schema_form.hpp"
#include "engine/archive/archive.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/robot_model.hpp"
#include "wizard/bundled_models.hpp"
#include "wizard/pages/grasp_page.hpp"
#include "wizard/pages/poses_page.hpp"
#include "wizard/pages/reach_panel.hpp"
#include "wizard/pages/section_page.hpp"
#include "wizard/pages/steps_page.hpp"
#include "wizard/pages/tool_page.hpp"
#include "wizard/scene_panel.hpp"
#include "wizard/wizard_window.hpp"

using namespace pdk;
namespace fs = std::filesystem;

namespace {

/// Sends a mouse event to `w` as the window system would (buttons held during a move).
void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons held) {
  QMouseEvent event(type, pos, w->mapToGlobal(pos), button, held, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &event);
}

/// Rotation angle between two orientations, rad.
double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

class WizardFeaturesTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("PickingDK-test");
    registry_.loadDirectory(PDK_PLUGIN_DIR);
    demo_ = fs::path(dir_.path().toStdString()) / "demo.pdk";
    auto packed = archive::packDirectory(fs::path(PDK_SOURCE_DIR) / "resources/cells/demo", demo_,
                                         &registry_);
    QVERIFY2(packed.has_value(), packed ? "" : packed.error().message.c_str());
  }

  void toolIsDrawnAtEachGraspPoint() {
    wizard::WizardWindow w(registry_);
    auto* grasps = openDemoAt<wizard::GraspPage>(w);
    QVERIFY(grasps);
    grasps->table()->selectRow(1);
    QTest::qWait(20);
    const auto& cell = w.document().cell();
    const auto ghosts = w.scene()->cellScene()->toolGhosts(gui::Layer::GraspPoints);
    QCOMPARE(ghosts.size(), cell.part.graspPoints.size());
    for (std::size_t i = 0; i < ghosts.size(); ++i) {
      const Pose& grasp = cell.part.graspPoints[i].pose;  // the part lies at the origin
      // The TCP of the drawn tool is on the grasp point, its +Z (out of the tool) along the
      // approach, exactly as the robot holds the tool to pick there.
      const Pose tcp = ghosts[i].worldFromFlange * cell.tool.flangeFromTcp;
      QVERIFY2((tcp.translation() - grasp.translation()).norm() < 1e-6, qPrintable(QString::number(i)));
      QVERIFY(angleBetween(tcp.linear(), grasp.linear()) < 1e-6);
      const Eigen::Vector3d axis = ghosts[i].worldFromFlange.linear().col(2);
      QVERIFY((axis - cell.part.graspPoints[i].approach()).norm() < 1e-6);
      QVERIFY(!ghosts[i].pickable);
      QVERIFY(ghosts[i].opacity < 0.5);  // the part stays visible through it
    }
    QVERIFY(ghosts[1].opacity > ghosts[0].opacity);  // the selected one stands out
    // The flange is a tool length away from the grasp point, on the approach side.
    const Eigen::Vector3d flange = ghosts[0].worldFromFlange.translation();
    QVERIFY(std::abs((flange - cell.part.graspPoints[0].position()).norm() -
                     cell.tool.flangeFromTcp.translation().norm()) < 1e-6);
    QVERIFY((flange - cell.part.graspPoints[0].position()).dot(cell.part.graspPoints[0].approach()) < 0);

    // Without a tool mesh the tool is the cup radius's cylinder from flange to TCP, posed alike.
    w.document().edit("no tool mesh", [](wizard::DocumentState& s) { s.cell.tool.mesh.clear(); });
    QTest::qWait(20);
    const auto rods = w.scene()->cellScene()->toolGhosts(gui::Layer::GraspPoints);
    QCOMPARE(rods.size(), cell.part.graspPoints.size());
    const Pose tcp = rods[1].worldFromFlange * cell.tool.flangeFromTcp;
    QVERIFY((tcp.translation() - cell.part.graspPoints[1].position()).norm() < 1e-6);
    QVERIFY(!w.scene()->tcpHandle()->isVisible());  // the drag frame belongs to the poses step
  }

  void bundledToolsAreOffered() {
    const auto tools = wizard::bundledTools();
    std::set<std::string> ids;
    for (const auto& t : tools) ids.insert(t.id);
    QVERIFY(ids.contains("vacuum_rod"));
    QVERIFY(ids.contains("magnet_gripper"));
    QVERIFY(ids.contains("parallel_jaw_gripper"));
    for (const auto& t : tools) {
      // Each mesh is a solid in the flange frame whose far end is at (or just past) the TCP.
      auto mesh = geometry::loadTriangleMesh(t.mesh, t.tool["mesh_scale"].get<double>(), t.id);
      QVERIFY2(mesh.has_value(), t.id.c_str());
      double top = 0, bottom = 1e9;
      for (const auto& v : mesh->vertices) top = std::max(top, v.z()), bottom = std::min(bottom, v.z());
      const double tcpZ = t.tool["tcp"]["position"][2].get<double>();
      QVERIFY2(bottom > -1e-9 && top >= tcpZ - 1e-6 && top - tcpZ < 0.015, t.id.c_str());
    }
  }

  void choosingABundledToolWritesTheCellTool() {
    wizard::WizardWindow w(registry_);
    auto* page = openDemoAt<wizard::ToolPage>(w);
    QVERIFY(page);
    QCOMPARE(page->toolBox()->currentData().toString(), QString("vacuum_rod"));  // the demo's
    const int magnet = page->toolBox()->findData(QString("magnet_gripper"));
    QVERIFY(magnet > 0);
    page->toolBox()->setCurrentIndex(magnet);
    emit page->toolBox()->activated(magnet);
    const auto& tool = w.document().cell().tool;
    QVERIFY(tool.kind == cell::ToolKind::Magnet);
    QCOMPARE(tool.mesh, std::string("models/tool/magnet_gripper.stl"));
    QVERIFY(w.document().hasFile(tool.mesh));
    QCOMPARE(tool.meshScale, 0.001);
    QVERIFY(std::abs(tool.flangeFromTcp.translation().z() - 0.3) < 1e-12);
    QCOMPARE(tool.contactRadius, 0.032);
    QVERIFY2(page->problems().isEmpty(), qPrintable(page->problems().join("; ")));
    QVERIFY(page->form()->values()["mesh"] == "models/tool/magnet_gripper.stl");  // form follows
    // The robot model's TCP follows the tool.
    auto model = w.document().robotModel();
    QVERIFY(model);
    QVERIFY((model->flangeFromTcp().translation() - tool.flangeFromTcp.translation()).norm() < 1e-12);
    // One undo step back to the vacuum rod.
    w.document().undoStack()->undo();
    QVERIFY(w.document().cell().tool.kind == cell::ToolKind::Vacuum);
    QCOMPARE(page->toolBox()->currentData().toString(), QString("vacuum_rod"));
    QVERIFY(!page->chooseBundled("no_such_tool"));
  }

  void draggingTheTcpFrameSolvesIk() {
    wizard::WizardWindow w(registry_);
    auto* poses = openDemoAt<wizard::PosesPage>(w);
    QVERIFY(poses);
    auto* view = w.scene()->view();
    auto* handle = w.scene()->tcpHandle();
    QVERIFY(handle->isVisible());
    QTest::qWait(100);
    const std::vector<double> before = w.document().cell().homeJoints;
    const Pose tcpBefore = *poses->currentTcp();
    QVERIFY((handle->pose().translation() - tcpBefore.translation()).norm() < 1e-9);
    const auto at = handle->screenPosition();
    QVERIFY(at.has_value());
    QVERIFY(view->rect().contains(at->toPoint()));

    // Press on the handle, drag 40 px to the right in small steps, let go.
    sendMouse(view, QEvent::MouseButtonPress, *at, Qt::LeftButton, Qt::LeftButton);
    for (int k = 1; k <= 8; ++k)
      sendMouse(view, QEvent::MouseMove, *at + QPointF(5.0 * k, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(view, QEvent::MouseButtonRelease, *at + QPointF(40, 0), Qt::LeftButton, Qt::NoButton);
    QTest::qWait(20);
    const std::vector<double> after = w.document().cell().homeJoints;
    QVERIFY2(after != before, "the drag did not move the robot");
    QVERIFY2(poses->dragMessage().isEmpty(), qPrintable(poses->dragMessage()));
    // The new joints put the TCP where the handle was dragged, in the same orientation.
    const Pose tcpAfter = *poses->currentTcp();
    QVERIFY((tcpAfter.translation() - tcpBefore.translation()).norm() > 0.01);
    QVERIFY((tcpAfter.translation() - handle->pose().translation()).norm() < 1e-4);
    QVERIFY(angleBetween(tcpAfter.linear(), tcpBefore.linear()) < 1e-3);
    // The robot in the view shows them, the spin boxes too.
    const auto& shown = w.scene()->cellScene()->jointPositions();
    QCOMPARE(shown, after);
    // Screen right is the camera's right: the TCP moved that way.
    const auto moved = handle->screenPosition();
    QVERIFY(moved && moved->x() > at->x() + 20);

    // The drag is one undo step.
    w.document().undoStack()->undo();
    QCOMPARE(w.document().cell().homeJoints, before);
    QVERIFY((handle->pose().translation() - tcpBefore.translation()).norm() < 1e-9);
    w.document().undoStack()->redo();
    QCOMPARE(w.document().cell().homeJoints, after);

    // A target out of reach (3 m above the robot) leaves the joints and says so.
    Pose far = tcpAfter;
    far.translation() += Eigen::Vector3d(0, 0, 3.0);
    emit handle->dragStarted();
    emit handle->dragged(far);
    QCOMPARE(w.document().cell().homeJoints, after);
    QVERIFY2(poses->dragMessage().contains("cannot reach"), qPrintable(poses->dragMessage()));
    emit handle->dragFinished();
    QVERIFY((handle->pose().translation() - tcpAfter.translation()).norm() < 1e-9);  // back on the TCP
    QVERIFY(!poses->moveTcpTo(far));
    QCOMPARE(w.document().cell().homeJoints, after);
    // The message goes with an undo, and with another archive opened.
    QVERIFY(!poses->dragMessage().isEmpty());
    w.document().undoStack()->undo();
    QVERIFY2(poses->dragMessage().isEmpty(), qPrintable(poses->dragMessage()));
    QVERIFY(!poses->moveTcpTo(far));
    QVERIFY(w.openFile(demo_));
    QVERIFY2(poses->dragMessage().isEmpty(), qPrintable(poses->dragMessage()));
  }

  // The tool comes before the poses, so the poses page's TCP is the tool's; typing a name, a TCP
  // or the bin's size reads no mesh and no URDF again.
  void editsReloadOnlyWhatTheyChange() {
    wizard::WizardWindow w(registry_);
    auto* poses = openDemoAt<wizard::PosesPage>(w);
    QVERIFY(poses);
    int tool = -1, at = -1;
    for (int i = 0; i < w.pageCount(); ++i) {
      if (qobject_cast<wizard::ToolPage*>(w.page(i))) tool = i;
      if (w.page(i) == poses) at = i;
    }
    QVERIFY(tool >= 0 && tool < at);
    QVERIFY(w.document().robotModel());
    const int urdfReads = w.document().robotLoads();
    const int sceneLoads = w.scene()->sceneLoads();
    for (const char* name : {"h", "ha", "hat"})
      w.document().edit("name", [&](wizard::DocumentState& s) { s.cell.part.name = name; }, 9);
    QCOMPARE(w.scene()->sceneLoads(), sceneLoads);
    w.document().edit("tcp", [](wizard::DocumentState& s) {
      s.cell.tool.flangeFromTcp.translation().z() = 0.3;
    });
    auto model = w.document().robotModel();
    QVERIFY(model);
    QCOMPARE(w.document().robotLoads(), urdfReads);
    QVERIFY(model->flangeFromTcp().isApprox(w.document().cell().tool.flangeFromTcp));
    // Typing the bin's size redraws the scene but reads no mesh and no URDF.
    const std::size_t meshReads = w.scene()->cellScene()->meshFileReads();
    const int loadsBefore = w.scene()->sceneLoads();
    QElapsedTimer typing;
    typing.start();
    for (const double x : {0.5, 0.55, 0.56})
      w.document().edit("bin size", [&](wizard::DocumentState& s) { s.cell.bin.innerSize.x() = x; },
                        10);
    qInfo("3 bin-size keystrokes: %lld ms", static_cast<long long>(typing.elapsed()));
    QCOMPARE(w.scene()->sceneLoads(), loadsBefore + 3);
    QCOMPARE(w.scene()->cellScene()->meshFileReads(), meshReads);
    QCOMPARE(w.document().robotLoads(), urdfReads);
  }

  void clickThroughAMarkerHitsThePart() {
    wizard::WizardWindow w(registry_);
    auto* grasps = openDemoAt<wizard::GraspPage>(w);
    QVERIFY(grasps);
    grasps->table()->selectRow(0);
    const cell::GraspPoint first = w.document().cell().part.graspPoints.front();
    // Look obliquely at the middle of the first grasp point's approach line, which stands above
    // the part's top with the tool drawn around it: the click must go through both to the top.
    const Eigen::Vector3d p = first.position();
    const Eigen::Vector3d onLine = p - first.approach() * (first.approachDistance / 2);
    QVERIFY(onLine.z() > p.z() + 0.03);
    const Eigen::Vector3d eye = onLine + Eigen::Vector3d(0.25, -0.25, 0.5);
    auto* view = w.scene()->view();
    view->setCamera(eye, onLine, Eigen::Vector3d::UnitZ());
    QTest::qWait(50);
    const QPoint centre(view->width() / 2, view->height() / 2);  // onLine is at the centre
    QVector3D world, normal;
    QVERIFY(view->pickAt(centre.x(), centre.y(), &world, &normal));
    QVERIFY2(std::abs(world.z() - p.z()) < 1e-3, qPrintable(QString::number(world.z())));
    QVERIFY(normal.z() > 0.99);  // the top face, not a marker
    const int rows = grasps->table()->rowCount();
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::qWait(20);
    QCOMPARE(grasps->table()->rowCount(), rows + 1);
    const cell::GraspPoint added = w.document().cell().part.graspPoints.back();
    QVERIFY(std::abs(added.position().z() - p.z()) < 1e-3);  // on the top, behind the line
    QVERIFY((added.approach() - first.approach()).norm() < 1e-3);
  }

  // The steps page sets the bin shake and what happens when parts lie unrecognised; a new cell
  // starts with the demo's recovery and attempt limits.
  void recoveryIsSetOnTheStepsPage() {
    {
      wizard::Document fresh;
      QVERIFY(fresh.pipeline().agitation.has_value());
      QCOMPARE(fresh.pipeline().cycle.maxGraspAttempts, 24);
      QCOMPARE(fresh.pipeline().cycle.maxConsecutiveFailures, 4);
      QVERIFY(fresh.pipeline().cycle.captureAhead);
    }
    wizard::WizardWindow w(registry_);
    auto* steps = openDemoAt<wizard::StepsPage>(w);
    QVERIFY(steps);
    auto* form = steps->recoveryForm();
    auto* shake = qobject_cast<QCheckBox*>(form->editorWidget("shake_bin"));
    QVERIFY(shake && shake->isChecked());  // the demo shakes its bin
    auto* pulse = qobject_cast<QDoubleSpinBox*>(form->editorWidget("pulse_seconds"));
    QVERIFY(pulse);
    pulse->setValue(2.5);
    QCOMPARE(w.document().pipeline().agitation->pulseSeconds, 2.5);
    // No vibrator, but still "shake" when parts are unrecognised: Save is refused with the fix.
    shake->setChecked(false);
    QVERIFY(!w.document().pipeline().agitation.has_value());
    QTest::qWait(20);
    const QRect pageBefore = steps->geometry();
    QVERIFY(!w.next());
    QTest::qWait(20);
    QCOMPARE(steps->geometry(), pageBefore);  // the message has its own place: nothing moves
    QVERIFY2(w.problemsText().contains("recovery.unrecognised_parts.action"),
             qPrintable(w.problemsText()));
    auto* unrecognised = qobject_cast<QComboBox*>(form->editorWidget("unrecognised"));
    QVERIFY(unrecognised);
    unrecognised->setCurrentText("capture_again");
    QVERIFY(w.document().pipeline().unrecognised.action ==
            pipeline::UnrecognisedAction::CaptureAgain);
    QVERIFY(steps->problems().isEmpty());
    // Undo brings the shake back, and the form follows.
    w.document().undoStack()->undo();
    w.document().undoStack()->undo();
    QVERIFY(w.document().pipeline().agitation.has_value());
    QVERIFY(shake->isChecked());
  }

  // The part page shows the model's size in the chosen unit, and says when that unit makes it
  // implausible (a mm mesh read as metres is invisible in the view otherwise).
  void partPageShowsTheModelSize() {
    wizard::WizardWindow w(registry_);
    wizard::SectionPage* part = nullptr;
    for (int i = 0; i < 20 && !part; ++i) {
      w.setInteractive(false);
      if (i == 0) {
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile(demo_));
      }
      if (i < w.pageCount() && w.page(i)->objectName() == "page_part") {
        part = qobject_cast<wizard::SectionPage*>(w.page(i));
        QVERIFY(w.goTo(i));
      }
    }
    QVERIFY(part);
    QVERIFY2(part->sizeText().contains("x 25.0 mm") && !part->sizeText().contains("unit"),
             qPrintable(part->sizeText()));
    auto* units = qobject_cast<QComboBox*>(part->form()->editorWidget("units"));
    QVERIFY(units);
    units->setCurrentText("m");
    QCOMPARE(w.document().cell().part.meshScale, 1.0);
    QVERIFY2(part->sizeText().contains("very large"), qPrintable(part->sizeText()));
  }

  // Editing a row of a long grasp table leaves the table where the user scrolled it.
  void graspTableKeepsItsScrollOnEdit() {
    wizard::WizardWindow w(registry_);
    auto* grasps = openDemoAt<wizard::GraspPage>(w);
    QVERIFY(grasps);
    w.document().edit("many", [](wizard::DocumentState& s) {
      const auto first = s.cell.part.graspPoints.front();
      for (int i = 0; i < 40; ++i) s.cell.part.graspPoints.push_back(first);
    });
    auto* table = grasps->table();
    QTest::qWait(20);
    auto* bar = table->verticalScrollBar();
    QVERIFY2(bar->maximum() > 10, "the table does not scroll");
    bar->setValue(bar->maximum() / 2);
    const int at = bar->value();
    const int row = table->rowAt(table->viewport()->height() / 2);
    QVERIFY(row > 0);
    table->setCurrentCell(0, wizard::GraspPage::Priority);  // a selection far above the view
    bar->setValue(at);
    table->item(row, wizard::GraspPage::Priority)->setText("7");
    QCOMPARE(w.document().cell().part.graspPoints[static_cast<std::size_t>(row)].priority, 7);
    QCOMPARE(bar->value(), at);
  }

  // The bin page maps the robot's reach over the bin floor into the 3D view; a change of the
  // cell makes the map stale and it goes.
  void binPageChecksTheReach() {
    wizard::WizardWindow w(registry_);
    w.setInteractive(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openFile(demo_));
    QVERIFY(w.goTo(1));
    auto* panel = w.page(1)->findChild<wizard::ReachPanel*>("reachPanel");
    QVERIFY(panel);
    QCOMPARE(panel->check(4), 16);
    QVERIFY2(panel->summary().contains("All 16"), qPrintable(panel->summary()));
    // PDK_TEST_SCREENSHOTS=DIR keeps a picture of the map, for the docs.
    if (const QString shots = qEnvironmentVariable("PDK_TEST_SCREENSHOTS"); !shots.isEmpty()) {
      panel->check(10);
      QTest::qWait(50);
      w.grab().save(shots + "/bin_reach.png");
      QCOMPARE(panel->check(4), 16);
    }
    QCOMPARE(w.scene()->cellScene()->reachMarkerCounts(), (std::pair<std::size_t, std::size_t>{16, 16}));
    w.document().edit("far", [](wizard::DocumentState& s) { s.cell.bin.pose.translation().x() = 2.6; });
    QVERIFY(panel->summary().isEmpty());
    QCOMPARE(w.scene()->cellScene()->reachMarkerCounts().first, std::size_t{0});
    QCOMPARE(panel->check(4), 0);
    QVERIFY2(panel->summary().contains("0 of 16") && panel->summary().contains("no joint solution"),
             qPrintable(panel->summary()));
    QCOMPARE(w.scene()->cellScene()->reachMarkerCounts(), (std::pair<std::size_t, std::size_t>{16, 0}));
  }

  // Saving checks the cell the way `pdk validate` does: the archive is written (nothing lost),
  // and what a run would stop on is shown with the fix; a fixed cell saves clean.
  void saveSaysWhatARunWouldStopOn() {
    wizard::WizardWindow w(registry_);
    QVERIFY(openDemoAt<wizard::GraspPage>(w));
    w.document().edit("unit", [](wizard::DocumentState& s) { s.cell.part.meshScale = 1; });
    const fs::path file = fs::path(dir_.path().toStdString()) / "checked.pdk";
    QVERIFY(w.saveAs(file));
    QVERIFY(fs::is_regular_file(file));
    QVERIFY2(w.problemsText().contains("cell.part.mesh_scale") &&
                 w.problemsText().contains("set mesh_scale to 0.001"),
             qPrintable(w.problemsText()));
    w.document().undoStack()->undo();
    QVERIFY(w.saveAs(file));
    QVERIFY2(w.problemsText().isEmpty(), qPrintable(w.problemsText()));
  }

 private:
  /// Shows `w` with the demo archive open at its page of type P; null when a step fails.
  template <class P>
  P* openDemoAt(wizard::WizardWindow& w) {
    w.setInteractive(false);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) || !w.openFile(demo_)) return nullptr;
    auto* page = w.page<P>();
    return page && w.goTo(indexOf(w, page)) ? page : nullptr;
  }

  static int indexOf(wizard::WizardWindow& w, wizard::Page* page) {
    for (int i = 0; i < w.pageCount(); ++i)
      if (w.page(i) == page) return i;
    return -1;
  }

  plugin::Registry registry_;
  QTemporaryDir dir_;
  fs::path demo_;
};

QTEST_MAIN(WizardFeaturesTest)
#include "wizard_features_test.moc"
