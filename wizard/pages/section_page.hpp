#pragma once
// A page that edits one section of cell.json through a generated SchemaForm (bin, camera, tool,
// part): the same form code as the plugins' parameters, with the cell's own schema.

#include <functional>

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"
#include "wizard/pages/page.hpp"

class QLabel;

namespace pdk::gui {
class SchemaForm;
}

namespace pdk::wizard {

/// How a section maps between cell.json and its form.
struct SectionSpec {
  QString objectName;  ///< "page_bin", ...
  QString title;
  QString help;
  params::Schema schema;
  std::string prefix;  ///< dotted path prefix of messages, e.g. "cell.bin"
  /// Form values from the whole cell.json.
  std::function<nlohmann::json(const nlohmann::json& cell)> read;
  /// Writes form values into cell.json; may import model files (returns an error message).
  std::function<QString(Document& doc, const nlohmann::json& values, nlohmann::json& cell)> write;
  /// Extra checks before Next (optional).
  std::function<QStringList(const Document& doc)> check;
  /// A widget of the page's own under the form (optional; the bin's reach check).
  std::function<QWidget*(Document& doc, ScenePanel& scene)> extra;
  /// The model file and its scale whose size the page shows under the form (optional).
  std::function<std::pair<std::string, double>(const Document& doc)> sizedModel;
};

/// Edits one cell section with a SchemaForm; every edit goes through cellFromJson, so the
/// engine's cell checks apply too.
class SectionPage : public Page {
  Q_OBJECT

 public:
  SectionPage(SectionSpec spec, Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  QString title() const override { return spec_.title; }
  QString help() const override { return spec_.help; }
  void refresh() override;
  QStringList problems() const override;
  /// "Size: 120 x 80 x 25 mm" of the page's model in the chosen unit, empty without one.
  QString sizeText() const;

  gui::SchemaForm* form() const { return form_; }

 private:
  void onEdited();

  SectionSpec spec_;
  gui::SchemaForm* form_ = nullptr;
  QLabel* error_ = nullptr;
  void updateSize();

  QLabel* size_ = nullptr;
  std::string sizedKey_;  ///< file and scale of the size shown, so a keystroke reads no mesh
  QString lastError_;
};

/// Mesh units offered for CAD files and their scale to metres.
params::Descriptor meshUnitsDescriptor(const std::string& key);
double scaleOfUnits(const std::string& units);
std::string unitsOfScale(double scale);

/// The four section pages of the scene step.
SectionSpec binSection();
SectionSpec toolSection();
SectionSpec cameraSection();
SectionSpec partSection();

}  // namespace pdk::wizard
