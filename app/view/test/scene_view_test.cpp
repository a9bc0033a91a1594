// SceneView and CellScene on the demo cell: the scene builds with the robot, forward kinematics
// moves the tool, a click picks the bin floor with its normal, and the view renders a picture.
// Runs under xvfb-run (VTK needs OpenGL).

#include <QSignalSpy>
#include <QtTest>

#include "app/view/cell_scene.hpp"
#include "app/view/scene_view.hpp"
#include "engine/archive/archive.hpp"
#include "engine/robot/robot_model.hpp"

using namespace pdk;

class SceneViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    auto loaded = archive::openArchive(PDK_DEMO_ARCHIVE);
    QVERIFY2(loaded.has_value(), loaded ? "" : loaded.error().describe().c_str());
    archive_ = std::move(*loaded);
  }

  void buildsTheCellAndPicksTheBinFloor() {
    gui::SceneView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    gui::CellScene scene(view);
    auto status = scene.setCell(archive_.cell, archive_.dataDir);
    QVERIFY2(status.has_value(), status ? "" : status.error().message.c_str());
    QVERIFY(scene.robotModel() != nullptr);
    QCOMPARE(scene.jointPositions(), archive_.cell.homeJoints);

    // Look straight down into the bin from below the camera; the centre pixel is the floor.
    const Eigen::Vector3d bin = archive_.cell.bin.pose.translation();
    view.setCamera(bin + Eigen::Vector3d(0, 0, 0.8), bin, Eigen::Vector3d::UnitX());
    QSignalSpy picked(&view, &gui::SceneView::pointPicked);
    QVector3D world, normal;
    QVERIFY(view.pickAt(view.width() / 2, view.height() / 2, &world, &normal));
    QCOMPARE(picked.count(), 1);
    QVERIFY(std::abs(world.x() - bin.x()) < 0.02);
    QVERIFY(std::abs(world.y() - bin.y()) < 0.02);
    QVERIFY(std::abs(world.z() - bin.z()) < 0.005);
    QVERIFY(std::abs(std::abs(normal.z()) - 1.0f) < 1e-3f);
    // Nothing under a pixel that looks past the bin at the sky.
    view.setCamera(bin + Eigen::Vector3d(0, 0, 0.8), bin + Eigen::Vector3d(0, 3, 2),
                   Eigen::Vector3d::UnitZ());
    QVERIFY(!view.pickAt(view.width() / 2, view.height() / 2));

    // The robot follows its joints: a different q moves the rendered picture.
    scene.frameCell();
    scene.setCloud({}, Pose::Identity());
    const QImage home = view.snapshot();
    QVERIFY(!home.isNull());
    auto q = archive_.cell.homeJoints;
    q[0] += 0.8;
    scene.setJointPositions(q);
    QCOMPARE(scene.jointPositions(), q);
    const QImage turned = view.snapshot();
    QCOMPARE(turned.size(), home.size());
    QVERIFY(turned != home);
    // Wrong joint counts are ignored, not fatal.
    scene.setJointPositions({1.0, 2.0});
    QCOMPARE(scene.jointPositions(), q);
  }

  void cloudIsThinnedToItsBudget() {
    gui::SceneView view;
    view.resize(400, 300);
    view.show();
    gui::CellScene scene(view);
    PointCloud cloud;
    for (int i = 0; i < 10000; ++i) cloud.points.emplace_back(i * 1e-4f, 0.f, 0.5f);
    cloud.points.emplace_back(std::nanf(""), 0.f, 0.f);
    cloud.width = cloud.points.size();
    cloud.height = 1;
    QCOMPARE(scene.setCloud(cloud, Pose::Identity()), std::size_t{10000});
    QCOMPARE(scene.setCloud(cloud, Pose::Identity(), gui::CloudColoring::Height, 2500),
             std::size_t{2500});
    QCOMPARE(scene.setCloud(cloud, Pose::Identity(), gui::CloudColoring::Intensity, 3000),
             std::size_t{2500});
  }

  void denseCloudIsDrawnWithLevelOfDetail() {
    gui::SceneView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    gui::CellScene scene(view);
    PointCloud cloud;  // 200k points on a 0.2 m square: far more points than pixels from afar
    for (int v = 0; v < 400; ++v)
      for (int u = 0; u < 500; ++u) cloud.points.emplace_back(u * 4e-4f, v * 5e-4f, 0.5f);
    cloud.width = 500;
    cloud.height = 400;
    QCOMPARE(scene.setCloud(cloud, Pose::Identity()), std::size_t{200000});
    const Eigen::Vector3d centre(0.1, 0.1, 0.5);
    view.setCamera(centre + Eigen::Vector3d(0, 0, 3.0), centre, Eigen::Vector3d::UnitY());
    view.renderNow();
    const std::size_t far = gui::SceneView::lastCloudPointsDrawn();
    QVERIFY2(far < 200000 / 4, std::to_string(far).c_str());
    QVERIFY2(far > 200000 / 64, std::to_string(far).c_str());  // still dense on screen
    // Close up, the square fills the view: every point is drawn.
    view.setCamera(centre + Eigen::Vector3d(0, 0, 0.15), centre, Eigen::Vector3d::UnitY());
    view.renderNow();
    QCOMPARE(gui::SceneView::lastCloudPointsDrawn(), std::size_t{200000});
    // Switched off: every point from afar too.
    gui::SceneView::setCloudLevelOfDetail(false);
    gui::CellScene plain(view);
    gui::SceneView::setCloudLevelOfDetail(true);
    scene.clearCloud();
    plain.setCloud(cloud, Pose::Identity());
    view.setCamera(centre + Eigen::Vector3d(0, 0, 3.0), centre, Eigen::Vector3d::UnitY());
    view.renderNow();
    QCOMPARE(gui::SceneView::lastCloudPointsDrawn(), std::size_t{200000});
  }

 private:
  archive::LoadedArchive archive_;
};

int main(int argc, char** argv) {
  pdk::gui::SceneView::prepareSurfaceFormat();
  QApplication app(argc, argv);
  SceneViewTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "scene_view_test.moc"
