// Drives the wizard end to end like an integrator: builds the demo cell from its parts (models of
// resources/cells/demo), places two grasp points by clicking on the part in the 3D view, chooses
// the virtual plugins, saves; then `pdk validate` must accept the archive and `pdk run --cycles 0`
// must empty its bin. The same again with the robot imported from a xacro-generated URDF package.

#include <fstream>
#include <functional>
#include <numbers>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "app/view/scene_view.hpp"
#include "app/widgets/schema_form.hpp"
#include "engine/archive/archive.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/plugin/registry.hpp"
#include "wizard/pages/environment_page.hpp"
#include "wizard/pages/grasp_page.hpp"
#include "wizard/pages/poses_page.hpp"
#include "wizard/pages/robot_page.hpp"
#include "wizard/pages/section_page.hpp"
#include "wizard/pages/services_page.hpp"
#include "wizard/pages/steps_page.hpp"
#include "wizard/scene_panel.hpp"
#include "wizard/wizard_window.hpp"
#include "wizard/test/xacro_robot.hpp"

using namespace pdk;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kModels = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo/models";
constexpr double kDeg = 180.0 / std::numbers::pi;

/// Sets a form field through its widgets, as a user would (spin boxes, combo boxes, text).
void setField(gui::SchemaForm* form, const std::string& key, const json& value) {
  QWidget* w = form->editorWidget(key);
  QVERIFY2(w, key.c_str());
  if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) {
    d->setValue(value.get<double>());
  } else if (auto* i = qobject_cast<QSpinBox*>(w)) {
    i->setValue(value.get<int>());
  } else if (auto* c = qobject_cast<QComboBox*>(w)) {
    c->setCurrentText(QString::fromStdString(value.get<std::string>()));
  } else if (auto* b = qobject_cast<QCheckBox*>(w)) {
    b->setChecked(value.get<bool>());
  } else if (auto* line = qobject_cast<QLineEdit*>(w) ? qobject_cast<QLineEdit*>(w)
                                                       : w->findChild<QLineEdit*>();
             line && value.is_string()) {
    line->setText(QString::fromStdString(value.get<std::string>()));
    emit line->textEdited(line->text());  // what typing or the file browser does
  } else if (value.is_array() || value.is_object()) {
    // vec3 [x, y, z] or pose {"position", "rpy" in degrees}
    const auto spins = w->findChildren<QDoubleSpinBox*>();
    std::vector<double> v;
    if (value.is_array()) {
      for (const auto& x : value) v.push_back(x.get<double>());
    } else {
      for (const auto& x : value["position"]) v.push_back(x.get<double>());
      for (const auto& x : value["rpy"]) v.push_back(x.get<double>());
    }
    QCOMPARE(static_cast<std::size_t>(spins.size()), v.size());
    for (std::size_t k = 0; k < v.size(); ++k) spins[static_cast<int>(k)]->setValue(v[k]);
  } else {
    QFAIL(("no way to set " + key).c_str());
  }
}

/// First hit of a ray with the part's mesh (part frame, metres): point and the normal facing the
/// ray's origin. For checking the picks of the 3D view.
bool rayHit(const geometry::TriangleSoup& mesh, const Eigen::Vector3d& origin,
            const Eigen::Vector3d& dir, Eigen::Vector3d& point, Eigen::Vector3d& normal) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det, dist = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || dist <= 0 || dist >= best) continue;
    best = dist;
    point = origin + dist * dir;
    normal = e1.cross(e2).normalized();
    if (normal.dot(dir) > 0) normal = -normal;
  }
  return std::isfinite(best);
}

/// Clicks the middle of the 3D view looking at the part from `eye`; returns the grasp rows.
int clickPartFrom(wizard::WizardWindow& w, const Eigen::Vector3d& eye, const Eigen::Vector3d& focus) {
  auto* view = w.scene()->view();
  view->setCamera(eye, focus, Eigen::Vector3d::UnitY());
  QTest::qWait(50);
  const QPoint centre(view->width() / 2, view->height() / 2);
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, centre);
  QTest::qWait(50);
  return w.page<wizard::GraspPage>()->table()->rowCount();
}

QString run(const QStringList& args, int& code) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(PDK_CLI, args);
  p.waitForFinished(540000);
  code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  return QString::fromLocal8Bit(p.readAll());
}

}  // namespace

class WizardEndToEndTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("PickingDK-test");
    registry_.loadDirectory(PDK_PLUGIN_DIR);
    QVERIFY(registry_.implementations().size() >= 7);
  }

  void buildsTheDemoCellAndItRuns() {
    buildAndRun([](wizard::RobotPage* robot) {
      const int kr20 = robot->modelBox()->findText("kr20_r1810");
      QVERIFY2(kr20 > 0, "the bundled robot is not offered");
      robot->modelBox()->setCurrentIndex(kr20);
      emit robot->modelBox()->activated(kr20);
    }, "models/robot/kr20_r1810/meshes/link_1.stl");
  }

  // A robot as ROS descriptions ship it (xacro output): package:// meshes, visual and collision
  // meshes of equal names in different folders, <gazebo> and <transmission> blocks.
  void buildsACellFromAXacroGeneratedUrdfAndItRuns() {
    QTemporaryDir source;
    const fs::path urdf =
        test::writeXacroStyleRobot(kModels / "robot", fs::path(source.path().toStdString()));
    buildAndRun([&](wizard::RobotPage* robot) { QVERIFY(robot->loadUrdf(urdf)); },
                "models/robot/kr20_description/meshes/kr20_description/meshes/collision/link_1.stl");
  }

 private:
  void buildAndRun(const std::function<void(wizard::RobotPage*)>& chooseRobot,
                   const std::string& robotMeshInArchive) {
    wizard::WizardWindow w(registry_);
    w.setInteractive(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));

    // 1. Scene / environment: the demo cell has none; Next goes on.
    QCOMPARE(w.currentIndex(), 0);
    QVERIFY(w.next());

    // Bin.
    auto* bin = qobject_cast<wizard::SectionPage*>(w.page(w.currentIndex()));
    QVERIFY(bin && bin->objectName() == "page_bin");
    setField(bin->form(), "pose", json{{"position", {1.05, 0.0, 0.4}}, {"rpy", {0, 0, 0}}});
    setField(bin->form(), "inner_size", json::array({0.6, 0.4, 0.25}));
    QCOMPARE(w.document().cell().bin.pose.translation().x(), 1.05);
    QVERIFY(w.next());

    // Robot: blocked until one is chosen, then the bundled KR 20.
    QVERIFY(!w.next());
    QVERIFY(w.problemsText().contains("robot"));
    auto* robot = w.page<wizard::RobotPage>();
    chooseRobot(robot);
    if (QTest::currentTestFailed()) return;
    QVERIFY2(w.document().robotModel(), qPrintable(w.document().robotError()));
    QCOMPARE(w.document().cell().robot.tipLink, std::string("flange"));
    QVERIFY(w.next());

    // End-effector: the vacuum rod's CAD in mm, TCP 350 mm out of the flange.
    auto* tool = qobject_cast<wizard::SectionPage*>(w.page(w.currentIndex()));
    QVERIFY(tool && tool->objectName() == "page_tool");
    QVERIFY(!w.next());  // no CAD model yet
    setField(tool->form(), "name", "vacuum cup on a 350 mm rod");
    setField(tool->form(), "kind", "vacuum");
    setField(tool->form(), "mesh", (kModels / "tool/vacuum_tool.stl").string());
    setField(tool->form(), "units", "mm");
    setField(tool->form(), "tcp", json{{"position", {0, 0, 0.35}}, {"rpy", {0, 0, 0}}});
    setField(tool->form(), "contact_radius", 0.015);
    QCOMPARE(w.document().cell().tool.mesh, std::string("models/tool/vacuum_tool.stl"));
    QCOMPARE(w.document().cell().tool.meshScale, 0.001);
    QVERIFY2(w.next(), qPrintable(w.problemsText()));

    // Home and drop poses by jogging the joints.
    auto* poses = w.page<wizard::PosesPage>();
    const std::vector<double> home = {0.0, -0.5288, 0.3996, 0.0, 1.7, 0.0};
    const std::vector<double> drop = {-1.5708, 0.0497, 0.5308, 0.0, 0.9903, 0.0};
    for (int i = 0; i < 6; ++i)
      poses->findChild<QDoubleSpinBox*>(QString("joint_%1").arg(i))->setValue(home[i] * kDeg);
    poses->findChild<QRadioButton*>("dropTarget")->setChecked(true);
    for (int i = 0; i < 6; ++i)
      poses->findChild<QDoubleSpinBox*>(QString("joint_%1").arg(i))->setValue(drop[i] * kDeg);
    for (int i = 0; i < 6; ++i) {
      QVERIFY(std::abs(w.document().cell().homeJoints[i] - home[i]) < 1e-4);
      QVERIFY(std::abs(w.document().cell().dropJoints[i] - drop[i]) < 1e-4);
    }
    QVERIFY(!poses->findChild<QLabel*>("tcpReadout")->text().isEmpty());
    QVERIFY(w.next());

    // Camera.
    auto* camera = qobject_cast<wizard::SectionPage*>(w.page(w.currentIndex()));
    QVERIFY(camera && camera->objectName() == "page_camera");
    setField(camera->form(), "model", "structured light 1280x1024, 100 mm baseline");
    setField(camera->form(), "intrinsics.width", 1280);
    setField(camera->form(), "intrinsics.height", 1024);
    setField(camera->form(), "intrinsics.fx", 2200.0);
    setField(camera->form(), "intrinsics.fy", 2200.0);
    setField(camera->form(), "intrinsics.cx", 639.5);
    setField(camera->form(), "intrinsics.cy", 511.5);
    setField(camera->form(), "pose", json{{"position", {1.05, 0.0, 1.75}}, {"rpy", {180.0, 0, 0}}});
    QCOMPARE(w.document().cell().camera.intrinsics.fx, 2200.0);
    QVERIFY2(w.next(), qPrintable(w.problemsText()));

    // Part.
    auto* part = qobject_cast<wizard::SectionPage*>(w.page(w.currentIndex()));
    QVERIFY(part && part->objectName() == "page_part");
    setField(part->form(), "name", "hat-shaped sheet-metal part");
    setField(part->form(), "mesh", (kModels / "part/hat_part.stl").string());
    setField(part->form(), "units", "mm");
    setField(part->form(), "mass", 0.15);
    QCOMPARE(w.document().cell().part.mesh, std::string("models/part/hat_part.stl"));
    QVERIFY2(w.next(), qPrintable(w.problemsText()));

    // 2. Grasp points: two clicks on the part in the 3D view, from above (outer top face) and
    // from below (inner face of the hat's top, for parts lying upside down).
    auto* grasps = w.page<wizard::GraspPage>();
    QVERIFY(!w.next());  // none yet
    QVERIFY(w.scene()->showingPart());
    // The second click is beside the first point's marker, which lies on the first ray.
    QCOMPARE(clickPartFrom(w, {0, 0, 0.6}, {0, 0, 0}), 1);
    QCOMPARE(clickPartFrom(w, {0.02, 0, -0.6}, {0.02, 0, 0}), 2);
    auto mesh = geometry::loadTriangleMesh(kModels / "part/hat_part.stl", 0.001, "part");
    QVERIFY(mesh.has_value());
    const auto& points = w.document().cell().part.graspPoints;
    Eigen::Vector3d hit, normal;
    QVERIFY(rayHit(*mesh, {0, 0, 1}, {0, 0, -1}, hit, normal));
    QVERIFY2((points[0].position() - hit).norm() < 2e-3, "the first click is not on the top face");
    QVERIFY((points[0].approach() + normal).norm() < 1e-3);  // approach against the normal
    QVERIFY(rayHit(*mesh, {0.02, 0, -1}, {0, 0, 1}, hit, normal));
    QVERIFY2((points[1].position() - hit).norm() < 2e-3, "the second click is not under the top");
    QVERIFY((points[1].approach() + normal).norm() < 1e-3);
    // Tolerances and priorities in the table (degrees), symmetry below it.
    auto* table = grasps->table();
    for (int r = 0; r < 2; ++r) {
      table->item(r, wizard::GraspPage::Tilt)->setText("34.4");
      table->item(r, wizard::GraspPage::Rotation)->setText("180");
    }
    table->item(0, wizard::GraspPage::Priority)->setText("1");
    grasps->findChild<QSpinBox*>("symmetryOrder")->setValue(2);
    QCOMPARE(points.size(), std::size_t{2});
    QCOMPARE(points[0].priority, 1);
    QVERIFY(std::abs(points[1].rotationTolerance - std::numbers::pi) < 1e-6);
    QCOMPARE(w.document().cell().part.symmetry.discreteOrder, 2);
    QVERIFY(w.next());

    // 3. Plugins: the virtual cell. An invalid parameter blocks Next with the engine's message.
    auto* services = w.page<wizard::ServicesPage>();
    QVERIFY(services->choose(ServiceType::Capture3D, "VirtualCapture"));
    QVERIFY(services->choose(ServiceType::Capture2D, "VirtualCapture"));
    QVERIFY(services->choose(ServiceType::Localization, "VirtualLocalization"));
    QVERIFY(services->choose(ServiceType::Grasping, "VirtualGrasping"));
    QVERIFY(services->choose(ServiceType::PathPlanning, "JointInterpolationPlanner"));
    QVERIFY(services->choose(ServiceType::RobotControl, "VirtualRobotControl"));
    QVERIFY(services->choose(ServiceType::GripperControl, "VirtualGripper"));
    auto* grasping = services->form(ServiceType::Grasping);
    setField(grasping, "strategy", "highest_first");
    setField(grasping, "tool_radius", 16.0);
    setField(grasping, "max_approach_tilt", 60.0);
    setField(services->form(ServiceType::Localization), "min_visible_fraction", 0.5);
    const auto& spec = w.document().pipeline();
    QCOMPARE(spec.services.at(ServiceType::Grasping).params["tool_radius"].get<double>(), 16.0);
    QVERIFY2(w.next(), qPrintable(w.problemsText()));

    // Action steps and cycle settings; the standard cycle is already there.
    auto* steps = w.page<wizard::StepsPage>();
    QCOMPARE(steps->table()->rowCount(), 8);
    // A new cell has the demo's attempt limits and its bin shake.
    QCOMPARE(w.document().pipeline().cycle.maxGraspAttempts, 24);
    QCOMPARE(w.document().pipeline().cycle.maxConsecutiveFailures, 4);
    QVERIFY(w.document().pipeline().agitation.has_value());

    // Save (Next on the last page) into a fresh folder.
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "wizard_cell.pdk";
    QVERIFY2(w.saveAs(file), qPrintable(w.problemsText()));
    QVERIFY2(w.problemsText().isEmpty(), qPrintable(w.problemsText()));  // the save's cell check
    QVERIFY(!w.document().isModified());
    auto saved = archive::readArchive(file);
    QVERIFY2(saved.has_value(), saved ? "" : saved.error().message.c_str());
    QVERIFY2(saved->dataFiles.contains(robotMeshInArchive), robotMeshInArchive.c_str());
    QVERIFY(saved->dataFiles.contains("models/part/hat_part.stl"));

    int code = 0;
    const QString validate =
        run({"--plugin-dir", PDK_PLUGIN_DIR, "validate", QString::fromStdString(file.string())}, code);
    QVERIFY2(code == 0, qPrintable(validate));
    const fs::path report = fs::path(dir.path().toStdString()) / "report.json";
    const QString runOut = run({"--plugin-dir", PDK_PLUGIN_DIR, "run",
                                QString::fromStdString(file.string()), "--cycles", "0", "--report",
                                QString::fromStdString(report.string())},
                               code);
    QVERIFY2(code == 0, qPrintable(runOut));
    std::ifstream in(report);
    const json r = json::parse(in);
    QVERIFY2(r["bin_empty"].get<bool>(), qPrintable(runOut));
    QVERIFY(r["picks"].get<int>() > 0);
    qInfo("%s", qPrintable(runOut.section('\n', -3)));
  }

 private slots:
  void invalidParameterBlocksNext() {
    wizard::WizardWindow w(registry_);
    w.setInteractive(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTemporaryDir dir;
    const fs::path packed = fs::path(dir.path().toStdString()) / "demo.pdk";
    QVERIFY(archive::packDirectory(fs::path(PDK_SOURCE_DIR) / "resources/cells/demo", packed,
                                   &registry_).has_value());
    QVERIFY(w.openFile(packed));
    auto* services = w.page<wizard::ServicesPage>();
    int index = 0;
    while (w.page(index) != services) ++index;
    QVERIFY(w.goTo(index));
    QVERIFY(w.next());  // the demo's parameters are valid
    QVERIFY(w.goTo(index));
    // An out-of-range value loaded into the form (e.g. from a hand-edited archive) is shown with
    // the engine's message and blocks Next.
    auto* form = services->form(ServiceType::PathPlanning);
    json values = form->values();
    values["linear_step"] = 0.0;
    form->setValues(values);
    const auto expected = params::validate(form->schema(), form->values(),
                                           "services.path_planning.params");
    QCOMPARE(expected.size(), std::size_t{1});
    QVERIFY(!w.next());
    QCOMPARE(w.currentIndex(), index);
    QVERIFY2(w.problemsText().contains(QString::fromStdString(expected.front().describe())),
             qPrintable(w.problemsText()));
    auto* message = form->findChild<QLabel*>("services.path_planning.params.linear_step:message");
    QVERIFY(message && !message->isHidden());
    // Fixing it in the spin box lets the user go on.
    qobject_cast<QDoubleSpinBox*>(form->editorWidget("linear_step"))->setValue(5.0);
    QVERIFY2(w.next(), qPrintable(w.problemsText()));
  }

  void undoRedoThroughTheWindow() {
    wizard::WizardWindow w(registry_);
    w.setInteractive(false);
    w.show();
    QVERIFY(w.next());
    auto* bin = qobject_cast<wizard::SectionPage*>(w.page(w.currentIndex()));
    setField(bin->form(), "wall_thickness", 0.02);
    QCOMPARE(w.document().cell().bin.wallThickness, 0.02);
    w.document().undoStack()->undo();
    QCOMPARE(w.document().cell().bin.wallThickness, 0.01);
    auto* spin = qobject_cast<QDoubleSpinBox*>(bin->form()->editorWidget("wall_thickness"));
    QCOMPARE(spin->value(), 0.01);  // the form follows the undo
    w.document().undoStack()->redo();
    QCOMPARE(spin->value(), 0.02);
  }

 private:
  plugin::Registry registry_;
};

QTEST_MAIN(WizardEndToEndTest)
#include "wizard_e2e_test.moc"
