// The wizard's document without its widgets: edits, undo/redo, model import, save and open.

#include <fstream>

#include <QTemporaryDir>
#include <QTest>

#include "engine/archive/archive.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "wizard/document.hpp"
#include "wizard/model_import.hpp"
#include "wizard/test/xacro_robot.hpp"

using namespace pdk;
namespace fs = std::filesystem;

namespace {
const fs::path kModels = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo/models";
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
}  // namespace

class DocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void editsAreUndoable() {
    wizard::Document doc;
    QVERIFY(!doc.isModified());
    doc.edit("bin", [](wizard::DocumentState& s) { s.cell.bin.innerSize.x() = 0.8; });
    QVERIFY(doc.isModified());
    QCOMPARE(doc.cell().bin.innerSize.x(), 0.8);
    doc.undoStack()->undo();
    QCOMPARE(doc.cell().bin.innerSize.x(), 0.6);
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    QCOMPARE(doc.cell().bin.innerSize.x(), 0.8);
  }

  void editsWithOneKeyMerge() {
    wizard::Document doc;
    for (double v : {0.7, 0.75, 0.8})
      doc.edit("typing", [v](wizard::DocumentState& s) { s.cell.bin.innerSize.x() = v; }, 7);
    QCOMPARE(doc.undoStack()->count(), 1);
    doc.undoStack()->undo();
    QCOMPARE(doc.cell().bin.innerSize.x(), 0.6);
  }

  void noChangeIsNoStep() {
    wizard::Document doc;
    doc.edit("nothing", [](wizard::DocumentState&) {});
    QCOMPARE(doc.undoStack()->count(), 0);
  }

  void urdfImportBringsItsMeshes() {
    wizard::Document doc;
    auto urdf = doc.importModel(kModels / "robot/kr20_r1810.urdf", "models/robot");
    QVERIFY2(urdf.has_value(), urdf ? "" : urdf.error().message.c_str());
    QCOMPARE(*urdf, std::string("models/robot/kr20_r1810/kr20_r1810.urdf"));
    QVERIFY(doc.hasFile("models/robot/kr20_r1810/meshes/link_1.stl"));
    doc.edit("robot", [&](wizard::DocumentState& s) {
      s.cell.robot.urdf = *urdf;
      s.cell.robot.tipLink = "flange";
    });
    auto model = doc.robotModel();
    QVERIFY2(model, qPrintable(doc.robotError()));
    QCOMPARE(model->dof(), std::size_t{6});
  }

  void xacroGeneratedUrdfImportsAsTheUrdfSpecSays() {
    QTemporaryDir source;
    const fs::path urdf =
        test::writeXacroStyleRobot(kModels / "robot", fs::path(source.path().toStdString()));
    const fs::path package = urdf.parent_path().parent_path();
    wizard::Document doc;
    auto imported = doc.importModel(urdf, "models/robot");
    QVERIFY2(imported.has_value(), imported ? "" : imported.error().message.c_str());
    const fs::path staged = doc.dataDir() / *imported;
    const std::string text = test::readFile(staged);
    // The gazebo plugin is not a mesh: untouched, nothing copied for it.
    QVERIFY(text.find("filename=\"libgazebo_ros_control.so\"") != std::string::npos);
    QVERIFY(!fs::exists(staged.parent_path() / "meshes/libgazebo_ros_control.so"));
    // Visual and collision meshes of the same name keep their package folders and contents.
    const fs::path meshes = staged.parent_path() / "meshes/kr20_description/meshes";
    for (const char* kind : {"visual", "collision"}) {
      const fs::path copy = meshes / kind / "link_1.stl";
      QVERIFY2(fs::is_regular_file(copy), copy.c_str());
      QCOMPARE(test::readFile(copy), test::readFile(package / "meshes" / kind / "link_1.stl"));
    }
    QVERIFY(text.find("filename=\"meshes/kr20_description/meshes/collision/link_1.stl\"") !=
            std::string::npos);
    // Every link mesh is listed for the archive: 7 links, visual and collision each.
    QCOMPARE(wizard::urdfMeshFiles(doc.dataDir(), *imported).size(), std::size_t{14});
    // The staged robot loads with its collision meshes from the collision folder.
    doc.edit("robot", [&](wizard::DocumentState& s) {
      s.cell.robot.urdf = *imported;
      s.cell.robot.tipLink = "flange";
    });
    auto model = doc.robotModel();
    QVERIFY2(model, qPrintable(doc.robotError()));
    const auto& link1 = model->links().at(static_cast<std::size_t>(model->linkIndex("link_1")));
    QCOMPARE(link1.collisions.front().meshFile.parent_path().filename().string(),
             std::string("collision"));
    QCOMPARE(link1.visuals.front().meshFile.parent_path().filename().string(),
             std::string("visual"));
    // A COLLADA visual comes in with its axes as they are (Z up): the same box as its STL twin.
    const auto& link6 = model->links().at(static_cast<std::size_t>(model->linkIndex("link_6")));
    QCOMPARE(link6.visuals.front().meshFile.extension().string(), std::string(".dae"));
    QVERIFY(link6.visuals.front().mesh && link6.collisions.front().mesh);
    const auto visualBox = geometry::boundingBox(link6.visuals.front().mesh->vertices);
    const auto collisionBox = geometry::boundingBox(link6.collisions.front().mesh->vertices);
    QVERIFY(collisionBox.sizes().minCoeff() > 0.01);
    QVERIFY2(visualBox.min().isApprox(collisionBox.min(), 1e-5) &&
                 visualBox.max().isApprox(collisionBox.max(), 1e-5),
             "the DAE visual and the STL collision mesh of link_6 differ");
  }

  void importOfAMissingFileSaysSo() {
    wizard::Document doc;
    auto r = doc.importModel("/no/such/part.stl", "models/part");
    QVERIFY(!r);
    QVERIFY(r.error().message.find("/no/such/part.stl") != std::string::npos);
  }

  void failedSaveLosesNothing() {
    wizard::Document doc;
    doc.edit("bin", [](wizard::DocumentState& s) { s.cell.bin.innerSize.x() = 0.9; });
    QTemporaryDir dir;
    const fs::path existing = fs::path(dir.path().toStdString()) / "cell.pdk";
    { std::ofstream(existing) << "keep me"; }
    // The part's CAD file was never loaded: the save must fail and leave everything as it was.
    doc.edit("part", [](wizard::DocumentState& s) { s.cell.part.mesh = "models/part/none.stl"; });
    auto saved = doc.save(existing, nullptr);
    QVERIFY(!saved);
    QVERIFY(saved.error().message.find("models/part/none.stl") != std::string::npos);
    QVERIFY(doc.isModified());
    QCOMPARE(doc.cell().bin.innerSize.x(), 0.9);
    std::ifstream in(existing);
    std::string text;
    std::getline(in, text);
    QCOMPARE(text, std::string("keep me"));
    // A folder that does not exist is named in the message.
    doc.undoStack()->undo();  // back to a cell without a part file
    auto nowhere = doc.save("/no/such/folder/cell.pdk", nullptr);
    QVERIFY(!nowhere);
    QVERIFY(nowhere.error().message.find("/no/such/folder") != std::string::npos);
  }

  void openEditSaveReopen() {
    plugin::Registry registry;
    registry.loadDirectory(PDK_PLUGIN_DIR);
    QTemporaryDir dir;
    const fs::path packed = fs::path(dir.path().toStdString()) / "demo.pdk";
    QVERIFY(archive::packDirectory(kDemo, packed, &registry).has_value());
    wizard::Document doc;
    auto opened = doc.open(packed);
    QVERIFY2(opened.has_value(), opened ? "" : opened.error().message.c_str());
    QCOMPARE(doc.cell().part.graspPoints.size(), std::size_t{2});
    QVERIFY(doc.robotModel());
    doc.edit("priority", [](wizard::DocumentState& s) { s.cell.part.graspPoints[1].priority = 5; });
    const fs::path out = fs::path(dir.path().toStdString()) / "edited.pdk";
    auto saved = doc.save(out, &registry);
    QVERIFY2(saved.has_value(), saved ? "" : saved.error().message.c_str());
    QVERIFY(!doc.isModified());
    auto back = archive::readArchive(out);
    QVERIFY2(back.has_value(), back ? "" : back.error().message.c_str());
    QCOMPARE(back->cell.part.graspPoints[1].priority, 5);
    QVERIFY(back->dataFiles.contains("models/robot/meshes/link_3.stl"));
    QVERIFY(back->dataFiles.contains("models/part/hat_part.stl"));
    // Opening a file that is not an archive leaves the document alone.
    const fs::path junk = fs::path(dir.path().toStdString()) / "junk.pdk";
    { std::ofstream(junk) << "not a zip"; }
    QVERIFY(!doc.open(junk));
    QCOMPARE(doc.cell().part.graspPoints[1].priority, 5);
    QCOMPARE(doc.filePath(), out);
  }
};

QTEST_MAIN(DocumentTest)
#include "document_test.moc"
