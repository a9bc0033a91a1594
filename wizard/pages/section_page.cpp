#include "wizard/pages/section_page.hpp"

#include <cmath>
#include <filesystem>

#include <QCoreApplication>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "wizard/pages/reach_panel.hpp"
#include "wizard/scene_panel.hpp"

namespace pdk::wizard {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// Translates a string marked with QT_TRANSLATE_NOOP("CellForms", ...).
std::string tl(const char* text) {
  return QCoreApplication::translate("CellForms", text).toStdString();
}

QString qtl(const char* text) { return QCoreApplication::translate("CellForms", text); }

struct Unit {
  const char* name;
  double scale;
};
constexpr Unit kUnits[] = {{"mm", 0.001}, {"cm", 0.01}, {"m", 1.0}, {"inch", 0.0254}};

/// A model path from the form: a file chosen on disk is copied into the document first.
QString importIfOutside(Document& doc, json& value, const std::string& folder) {
  if (!value.is_string()) return {};
  const fs::path chosen = value.get<std::string>();
  if (!chosen.is_absolute()) return {};
  auto imported = doc.importModel(chosen, folder);
  if (!imported) return QString::fromStdString(imported.error().message);
  value = *imported;
  return {};
}

QStringList missingModel(const Document& doc, const std::string& path, const QString& what) {
  if (path.empty()) return {qtl(QT_TRANSLATE_NOOP("CellForms", "Choose the %1 CAD file.")).arg(what)};
  if (!doc.hasFile(path))
    return {qtl(QT_TRANSLATE_NOOP("CellForms", "The %1 file %2 is not in the document; choose it again."))
                .arg(what, QString::fromStdString(path))};
  return {};
}

/// The size of a model in mm, with a word when it is implausible for a part or tool (the mesh
/// is then most likely in another unit than the one chosen).
QString describeSize(const fs::path& file, double scale) {
  auto mesh = geometry::loadTriangleMesh(file, scale, "model");
  if (!mesh) return QString::fromStdString(mesh.error().message);
  const Eigen::Vector3d e = geometry::boundingBox(mesh->vertices).sizes() * 1e3;
  QString text = qtl(QT_TRANSLATE_NOOP("CellForms", "Size: %1 x %2 x %3 mm"))
                     .arg(e.x(), 0, 'f', 1)
                     .arg(e.y(), 0, 'f', 1)
                     .arg(e.z(), 0, 'f', 1);
  if (e.maxCoeff() < 3)
    text += qtl(QT_TRANSLATE_NOOP("CellForms", " — very small: is the CAD drawn in another unit?"));
  else if (e.maxCoeff() > 3000)
    text += qtl(QT_TRANSLATE_NOOP("CellForms", " — very large: is the CAD drawn in another unit?"));
  return text;
}

}  // namespace

params::Descriptor meshUnitsDescriptor(const std::string& key) {
  return params::choice(key, {"mm", "cm", "m", "inch"})
      .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "CAD units")))
      .withDoc(tl(QT_TRANSLATE_NOOP("CellForms", "The length unit the CAD file is drawn in.")))
      .defaults("mm");
}

double scaleOfUnits(const std::string& units) {
  for (const auto& u : kUnits)
    if (units == u.name) return u.scale;
  return 1.0;
}

std::string unitsOfScale(double scale) {
  for (const auto& u : kUnits)
    if (std::abs(scale - u.scale) < 1e-9) return u.name;
  return "m";
}

SectionPage::SectionPage(SectionSpec spec, Document& doc, ScenePanel& scene, QWidget* parent)
    : Page(doc, scene, parent), spec_(std::move(spec)) {
  setObjectName(spec_.objectName);
  auto* layout = new QVBoxLayout(this);
  form_ = new gui::SchemaForm;
  form_->setObjectName("form");
  form_->setSchema(spec_.schema, json::object(), spec_.prefix);
  error_ = new QLabel;
  error_->setObjectName("sectionError");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #c0392b;");
  error_->hide();
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(form_);
  layout->addWidget(scroll, 1);
  if (spec_.extra) layout->addWidget(spec_.extra(doc_, scene_));
  size_ = new QLabel;
  size_->setObjectName("sizeReadout");
  size_->setVisible(static_cast<bool>(spec_.sizedModel));
  layout->addWidget(size_);
  layout->addWidget(error_);
  connect(form_, &gui::SchemaForm::valuesChanged, this, &SectionPage::onEdited);
  refresh();
}

void SectionPage::refresh() {
  form_->setValues(spec_.read(cell::toJson(doc_.cell())));
  updateSize();
}

void SectionPage::updateSize() {
  if (!spec_.sizedModel) return;
  const auto [file, scale] = spec_.sizedModel(doc_);
  const std::string key = file + "@" + std::to_string(scale);
  if (key == sizedKey_) return;
  sizedKey_ = key;
  size_->setText(doc_.hasFile(file) ? describeSize(doc_.dataDir() / file, scale) : QString());
}

QString SectionPage::sizeText() const { return size_->text(); }

void SectionPage::onEdited() {
  lastError_.clear();
  if (form_->isValid()) {
    json cellJson = cell::toJson(doc_.cell());
    json values = form_->values();
    lastError_ = spec_.write(doc_, values, cellJson);
    if (lastError_.isEmpty()) {
      auto parsed = cell::cellFromJson(cellJson);
      if (!parsed) {
        lastError_ = QString::fromStdString(parsed.error().message);
      } else {
        apply(tr("Edit %1").arg(spec_.title),
              [&](DocumentState& s) { s.cell = *parsed; }, mergeKey(0));
        // Imported files change the path shown (absolute on disk -> models/...).
        if (values != form_->values()) form_->setValues(spec_.read(cell::toJson(doc_.cell())));
      }
    }
  }
  error_->setText(lastError_);
  error_->setVisible(!lastError_.isEmpty());
  updateSize();  // the readout follows the file and the unit
}

QStringList SectionPage::problems() const {
  QStringList out;
  for (const auto& issue : form_->issues()) out << QString::fromStdString(issue.describe());
  if (!lastError_.isEmpty()) out << lastError_;
  if (spec_.check) out << spec_.check(doc_);
  return out;
}

SectionSpec binSection() {
  using namespace params;
  SectionSpec s;
  s.objectName = "page_bin";
  s.title = qtl(QT_TRANSLATE_NOOP("CellForms", "Bin"));
  s.help = qtl(QT_TRANSLATE_NOOP(
      "CellForms", "The box the parts lie in: its inner size and where the centre of its inner "
                   "floor is in the cell."));
  s.prefix = "cell.bin";
  s.schema = {
      pose("pose").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Pose of the inner floor centre"))),
      vec3("inner_size")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Inner size (length, width, height)")))
          .withUnit("m")
          .range(0.01, 10)
          .stepBy(0.01),
      real("wall_thickness")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Wall thickness")))
          .withUnit("m")
          .range(0.001, 0.5)
          .stepBy(0.001),
      real("floor_thickness")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Floor thickness")))
          .withUnit("m")
          .range(0.001, 0.5)
          .stepBy(0.001),
  };
  s.extra = [](Document& doc, ScenePanel& scene) { return new ReachPanel(doc, scene); };
  s.read = [](const json& c) { return c["bin"]; };
  s.write = [](Document&, const json& v, json& c) {
    c["bin"] = v;
    return QString();
  };
  return s;
}

SectionSpec toolSection() {
  using namespace params;
  SectionSpec s;
  s.objectName = "page_tool";
  s.title = qtl(QT_TRANSLATE_NOOP("CellForms", "End-effector"));
  s.help = qtl(QT_TRANSLATE_NOOP(
      "CellForms", "The tool on the robot's flange: its kind, its CAD model (flange frame) and "
                   "the tool centre point (TCP), whose +Z points out of the tool."));
  s.prefix = "cell.tool";
  s.schema = {
      text("name").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Name"))).defaults("tool"),
      choice("kind", {"vacuum", "magnet", "parallel_jaw"})
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Kind")))
          .defaults("vacuum"),
      path("mesh")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "CAD model")))
          .withDoc(tl(QT_TRANSLATE_NOOP("CellForms", "STL, OBJ, DAE or PLY file in the flange frame.")))
          .isRequired(),
      meshUnitsDescriptor("units"),
      pose("tcp").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "TCP in the flange frame"))),
      real("contact_radius")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Cup or magnet radius")))
          .withUnit("m")
          .range(0.001, 0.5)
          .stepBy(0.001),
      real("max_opening")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Jaw stroke")))
          .withUnit("m")
          .range(0.001, 1)
          .isAdvanced(),
      real("finger_thickness")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Finger thickness")))
          .withUnit("m")
          .range(0.001, 0.2)
          .isAdvanced(),
  };
  s.read = [](const json& c) {
    json v = c["tool"];
    v["units"] = unitsOfScale(v.value("mesh_scale", 1.0));
    v.erase("mesh_scale");
    return v;
  };
  s.write = [](Document& doc, const json& v, json& c) {
    json values = v;
    if (auto e = importIfOutside(doc, values["mesh"], "models/tool"); !e.isEmpty()) return e;
    values["mesh_scale"] = scaleOfUnits(values.value("units", "m"));
    values.erase("units");
    c["tool"] = values;
    return QString();
  };
  s.check = [](const Document& doc) {
    return missingModel(doc, doc.cell().tool.mesh, qtl(QT_TRANSLATE_NOOP("CellForms", "tool")));
  };
  s.sizedModel = [](const Document& doc) {
    return std::pair{doc.cell().tool.mesh, doc.cell().tool.meshScale};
  };
  return s;
}

SectionSpec cameraSection() {
  using namespace params;
  SectionSpec s;
  s.objectName = "page_camera";
  s.title = qtl(QT_TRANSLATE_NOOP("CellForms", "Camera"));
  s.help = qtl(QT_TRANSLATE_NOOP(
      "CellForms", "The 3D sensor: its pinhole intrinsics in pixels and its pose in the cell "
                   "(+Z is the viewing direction)."));
  s.prefix = "cell.camera";
  auto px = [](const std::string& key, const char* label) {
    return real(key).withLabel(tl(label)).withUnit("px").atLeast(0);
  };
  s.schema = {
      text("model").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Model"))),
      group("intrinsics",
            {integer("width").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Width"))).withUnit("px").range(1, 20000),
             integer("height").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Height"))).withUnit("px").range(1, 20000),
             px("fx", QT_TRANSLATE_NOOP("CellForms", "Focal length x")).atLeast(1),
             px("fy", QT_TRANSLATE_NOOP("CellForms", "Focal length y")).atLeast(1),
             px("cx", QT_TRANSLATE_NOOP("CellForms", "Principal point x")),
             px("cy", QT_TRANSLATE_NOOP("CellForms", "Principal point y"))})
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Intrinsics"))),
      pose("pose").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Pose in the cell"))),
      real("projector_baseline")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Projector baseline")))
          .withUnit("m")
          .range(0, 2)
          .isAdvanced(),
  };
  s.read = [](const json& c) { return c["camera"]; };
  s.write = [](Document&, const json& v, json& c) {
    c["camera"] = v;
    return QString();
  };
  s.check = [](const Document& doc) {
    QStringList out;
    const auto& k = doc.cell().camera.intrinsics;
    if (!k.isValid())
      out << qtl(QT_TRANSLATE_NOOP("CellForms", "Enter the camera's image size and focal lengths."));
    return out;
  };
  return s;
}

SectionSpec partSection() {
  using namespace params;
  SectionSpec s;
  s.objectName = "page_part";
  s.title = qtl(QT_TRANSLATE_NOOP("CellForms", "Part"));
  s.help = qtl(QT_TRANSLATE_NOOP(
      "CellForms", "The part to pick: its CAD model, the unit it is drawn in and its mass."));
  s.prefix = "cell.part";
  s.schema = {
      text("name").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Name"))).defaults("part"),
      path("mesh")
          .withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "CAD model")))
          .withDoc(tl(QT_TRANSLATE_NOOP("CellForms", "STL, OBJ, DAE or PLY file of the part.")))
          .isRequired(),
      meshUnitsDescriptor("units"),
      real("mass").withLabel(tl(QT_TRANSLATE_NOOP("CellForms", "Mass"))).withUnit("kg").range(0.001, 100).stepBy(0.01),
  };
  s.read = [](const json& c) {
    const json& p = c["part"];
    return json{{"name", p["name"]},
                {"mesh", p["mesh"]},
                {"units", unitsOfScale(p.value("mesh_scale", 0.001))},
                {"mass", p["mass"]}};
  };
  s.write = [](Document& doc, const json& v, json& c) {
    json values = v;
    if (auto e = importIfOutside(doc, values["mesh"], "models/part"); !e.isEmpty()) return e;
    json& p = c["part"];
    p["name"] = values.value("name", "part");
    p["mesh"] = values.value("mesh", "");
    p["mesh_scale"] = scaleOfUnits(values.value("units", "mm"));
    p["mass"] = values.value("mass", 0.2);
    return QString();
  };
  s.check = [](const Document& doc) {
    return missingModel(doc, doc.cell().part.mesh, qtl(QT_TRANSLATE_NOOP("CellForms", "part")));
  };
  s.sizedModel = [](const Document& doc) {
    return std::pair{doc.cell().part.mesh, doc.cell().part.meshScale};
  };
  return s;
}

}  // namespace pdk::wizard
