#pragma once
// The wizard's main window: the three steps (scene, grasp points, plugins) with their sub-steps,
// Back/Next with validation, the 3D view, file handling, undo/redo and the log.

#include <filesystem>
#include <vector>

#include <QMainWindow>

#include "wizard/document.hpp"

class QLabel;
class QScrollArea;
class QMenu;
class QPushButton;
class QStackedWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace pdk::plugin {
class Registry;
}
namespace pdk::gui {
class LogView;
}

namespace pdk::wizard {

class Page;
class ScenePanel;

/// The wizard. Owns its document; plugins come from `registry`.
class WizardWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit WizardWindow(const plugin::Registry& registry, QWidget* parent = nullptr);
  ~WizardWindow() override;

  /// Without interaction (tests, screenshots) no dialog opens: errors go to the problem line
  /// and the log, and unsaved changes are not asked about.
  void setInteractive(bool interactive) { interactive_ = interactive; }

  /// Validates the current page; goes to the next one when it has no problems (on the last
  /// page: saves). Returns whether it went on.
  bool next();
  /// Goes to the previous page.
  void back();
  /// Shows page `index` (no validation; only pages already reached).
  bool goTo(int index);
  int currentIndex() const;
  int pageCount() const { return static_cast<int>(pages_.size()); }
  Page* page(int index) const { return pages_.at(index); }
  /// The first page of type T.
  template <class T>
  T* page() const {
    for (auto* p : pages_)
      if (auto* t = dynamic_cast<T*>(p)) return t;
    return nullptr;
  }

  /// Opens an archive; false with the reason shown when it cannot be opened.
  bool openFile(const std::filesystem::path& file);
  /// Saves to `file`; false with the reason shown (the document keeps every change).
  bool saveAs(const std::filesystem::path& file);
  /// Starts a new, empty cell (asks about unsaved changes when interactive).
  bool newDocument();

  /// Writes one PNG per page into `dir` (NN_<page>.png); returns the files written.
  std::vector<std::filesystem::path> takeScreenshots(const std::filesystem::path& dir);

  Document& document() { return doc_; }
  ScenePanel* scene() const { return scene_; }
  gui::LogView* log() const { return log_; }
  /// The text of the problem line under the page.
  QString problemsText() const;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildPages();
  void buildMenus();
  void showPage(int index);
  void showProblems(const QStringList& problems);
  void updateTitle();
  void updateRecentMenu();
  void addRecent(const std::filesystem::path& file);
  bool save();
  bool saveDialog();
  void openDialog();
  /// True when it is fine to drop the current document (saved, discarded or not interactive).
  bool maybeSave();
  void report(const QString& message, bool error);

  const plugin::Registry& registry_;
  Document doc_;
  bool interactive_ = true;
  std::vector<Page*> pages_;
  std::vector<QTreeWidgetItem*> items_;
  int reached_ = 0;
  QTreeWidget* steps_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  ScenePanel* scene_ = nullptr;
  QLabel* pageTitle_ = nullptr;
  QLabel* pageHelp_ = nullptr;
  QLabel* problems_ = nullptr;
  QScrollArea* problemsArea_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* next_ = nullptr;
  QMenu* recent_ = nullptr;
  gui::LogView* log_ = nullptr;
};

}  // namespace pdk::wizard
