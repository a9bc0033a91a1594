#pragma once
// Base of the wizard's pages: one sub-step, edits the document, says what blocks Next.

#include <functional>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "wizard/document.hpp"

namespace pdk::wizard {

class ScenePanel;

/// One sub-step of the wizard. Pages read the document in refresh() and change it only through
/// Document::edit(), so every change is undoable.
class Page : public QWidget {
  Q_OBJECT

 public:
  Page(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  /// Short title for the step list.
  virtual QString title() const = 0;
  /// One or two sentences telling the user what to do here.
  virtual QString help() const = 0;
  /// Document -> widgets. Not called for the page's own edits.
  virtual void refresh() = 0;
  /// What stops the user from going on (plain words, dotted paths where the engine gives them).
  virtual QStringList problems() const { return {}; }
  /// The page became the current one: set up the 3D view for it.
  virtual void activate();

 protected:
  /// Edits the document without refreshing this page (its widgets already show the change).
  void apply(const QString& text, const std::function<void(DocumentState&)>& change,
             int mergeKey = -1);
  /// A merge key per page and field, so typing in one field is one undo step.
  int mergeKey(int field) const;

  Document& doc_;
  ScenePanel& scene_;
  bool applying_ = false;

 private:
  void onDocumentChanged();
};

}  // namespace pdk::wizard
