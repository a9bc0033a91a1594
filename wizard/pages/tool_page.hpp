#pragma once
// Scene step: the end-effector, a bundled tool or a CAD model with its TCP entered by hand.

#include <vector>

#include "wizard/bundled_models.hpp"
#include "wizard/pages/section_page.hpp"

class QComboBox;
class QLabel;

namespace pdk::wizard {

/// The end-effector page: a list of bundled tools (mesh, TCP, kind and radius in one choice) above
/// the form of the cell's tool section, where a CAD file from disk and its TCP are entered.
class ToolPage : public SectionPage {
  Q_OBJECT

 public:
  ToolPage(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  void refresh() override;

  /// Puts the bundled tool `id` on the flange (its mesh copied into the document) as one undo
  /// step; false with the reason shown on the page when it cannot be used.
  bool chooseBundled(const std::string& id);
  QComboBox* toolBox() const { return tools_; }

 private:
  QComboBox* tools_ = nullptr;
  QLabel* toolError_ = nullptr;
  std::vector<BundledTool> bundled_;
};

}  // namespace pdk::wizard
