#include "wizard/pages/tool_page.hpp"

#include <algorithm>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/cell/cell_json.hpp"

namespace pdk::wizard {

ToolPage::ToolPage(Document& doc, ScenePanel& scene, QWidget* parent)
    : SectionPage(toolSection(), doc, scene, parent), bundled_(bundledTools()) {
  auto* row = new QHBoxLayout;
  tools_ = new QComboBox;
  tools_->setObjectName("bundledTools");
  tools_->addItem(tr("CAD model from disk (enter the TCP below)"), QString());
  for (const auto& t : bundled_)
    tools_->addItem(QString::fromStdString(t.tool.value("name", t.id)), QString::fromStdString(t.id));
  row->addWidget(new QLabel(tr("Bundled tool:")));
  row->addWidget(tools_, 1);
  toolError_ = new QLabel;
  toolError_->setObjectName("bundledToolError");
  toolError_->setWordWrap(true);
  toolError_->setStyleSheet("color: #c0392b;");
  toolError_->hide();
  auto* box = qobject_cast<QVBoxLayout*>(layout());
  box->insertLayout(0, row);
  box->insertWidget(1, toolError_);
  connect(tools_, &QComboBox::activated, this, [this](int index) {
    const QString id = tools_->itemData(index).toString();
    if (!id.isEmpty()) chooseBundled(id.toStdString());
  });
  refresh();
}

void ToolPage::refresh() {
  SectionPage::refresh();
  if (!tools_) return;  // called by the base's constructor
  // The bundled tool the cell's tool came from: same name and mesh file name.
  const auto& tool = doc_.cell().tool;
  int index = 0;
  for (std::size_t i = 0; i < bundled_.size(); ++i) {
    const auto& t = bundled_[i];
    if (t.tool.value("name", "") == tool.name &&
        std::filesystem::path(tool.mesh).filename() == t.mesh.filename())
      index = static_cast<int>(i) + 1;
  }
  QSignalBlocker block(tools_);
  tools_->setCurrentIndex(index);
}

bool ToolPage::chooseBundled(const std::string& id) {
  toolError_->hide();
  const auto it = std::find_if(bundled_.begin(), bundled_.end(),
                               [&](const BundledTool& t) { return t.id == id; });
  auto fail = [this](const QString& message) {
    toolError_->setText(message);
    toolError_->show();
    return false;
  };
  if (it == bundled_.end())
    return fail(tr("There is no bundled tool '%1'.").arg(QString::fromStdString(id)));
  auto imported = doc_.importModel(it->mesh, "models/tool");
  if (!imported) return fail(QString::fromStdString(imported.error().message));
  nlohmann::json c = cell::toJson(doc_.cell());
  nlohmann::json tool = it->tool;
  tool["mesh"] = *imported;
  c["tool"] = tool;
  auto parsed = cell::cellFromJson(c);
  if (!parsed)
    return fail(tr("The bundled tool '%1' is not a valid tool: %2")
                    .arg(QString::fromStdString(id), QString::fromStdString(parsed.error().message)));
  apply(tr("Choose the bundled tool %1").arg(QString::fromStdString(tool.value("name", id))),
        [&](DocumentState& s) { s.cell.tool = parsed->tool; });
  refresh();
  return true;
}

}  // namespace pdk::wizard
