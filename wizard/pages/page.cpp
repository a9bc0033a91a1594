#include "wizard/pages/page.hpp"

#include "wizard/scene_panel.hpp"

namespace pdk::wizard {

Page::Page(Document& doc, ScenePanel& scene, QWidget* parent)
    : QWidget(parent), doc_(doc), scene_(scene) {
  connect(&doc_, &Document::changed, this, &Page::onDocumentChanged);
}

void Page::activate() { scene_.showCell(); }

void Page::apply(const QString& text, const std::function<void(DocumentState&)>& change,
                 int key) {
  applying_ = true;
  doc_.edit(text, change, key);
  applying_ = false;
}

int Page::mergeKey(int field) const {
  return static_cast<int>(qHash(objectName()) % 100000) * 100 + field;
}

void Page::onDocumentChanged() {
  if (!applying_) refresh();
}

}  // namespace pdk::wizard
