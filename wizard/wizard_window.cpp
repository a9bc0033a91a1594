#include "wizard/wizard_window.hpp"

#include "engine/checks/cell_check.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QSplitter>
#include <QStackedWidget>
#include <QThread>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/view/scene_view.hpp"
#include "app/widgets/log_view.hpp"
#include "engine/checks/cell_check.hpp"
#include "wizard/pages/environment_page.hpp"
#include "wizard/pages/grasp_page.hpp"
#include "wizard/pages/poses_page.hpp"
#include "wizard/pages/robot_page.hpp"
#include "wizard/pages/section_page.hpp"
#include "wizard/pages/services_page.hpp"
#include "wizard/pages/steps_page.hpp"
#include "wizard/pages/tool_page.hpp"
#include "wizard/scene_panel.hpp"

namespace pdk::wizard {
namespace fs = std::filesystem;
namespace {
constexpr int kMaxRecent = 8;
const char* kRecentKey = "recentFiles";
}  // namespace

WizardWindow::WizardWindow(const plugin::Registry& registry, QWidget* parent)
    : QMainWindow(parent), registry_(registry) {
  setObjectName("wizardWindow");
  auto* central = new QWidget;
  auto* outer = new QHBoxLayout(central);
  steps_ = new QTreeWidget;
  steps_->setObjectName("stepList");
  steps_->setHeaderHidden(true);
  steps_->setMaximumWidth(230);
  steps_->setMinimumWidth(190);
  auto* splitter = new QSplitter;
  auto* pageColumn = new QWidget;
  auto* column = new QVBoxLayout(pageColumn);
  pageTitle_ = new QLabel;
  pageTitle_->setObjectName("pageTitle");
  pageTitle_->setStyleSheet("font-size: 16pt; font-weight: bold;");
  pageHelp_ = new QLabel;
  pageHelp_->setObjectName("pageHelp");
  pageHelp_->setWordWrap(true);
  stack_ = new QStackedWidget;
  problems_ = new QLabel;
  problems_->setObjectName("problems");
  problems_->setWordWrap(true);
  problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problems_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // The problems have a place of their own, always there: the page above does not move or
  // shrink when a message comes or goes; a long list scrolls.
  problemsArea_ = new QScrollArea;
  problemsArea_->setObjectName("problemsArea");
  problemsArea_->setWidgetResizable(true);
  problemsArea_->setFrameShape(QFrame::NoFrame);
  problemsArea_->setWidget(problems_);
  problemsArea_->setFixedHeight(problems_->fontMetrics().lineSpacing() * 5 + 12);
  problemsArea_->setStyleSheet("QScrollArea, QLabel { background: transparent; }");
  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("< Back"));
  back_->setObjectName("back");
  next_ = new QPushButton(tr("Next >"));
  next_->setObjectName("next");
  next_->setDefault(true);
  buttons->addStretch(1);
  buttons->addWidget(back_);
  buttons->addWidget(next_);
  column->addWidget(pageTitle_);
  column->addWidget(pageHelp_);
  column->addWidget(stack_, 1);
  column->addWidget(problemsArea_);
  column->addLayout(buttons);
  scene_ = new ScenePanel(doc_);
  splitter->addWidget(pageColumn);
  splitter->addWidget(scene_);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  outer->addWidget(steps_);
  outer->addWidget(splitter, 1);
  setCentralWidget(central);

  log_ = new gui::LogView;
  log_->setObjectName("log");
  auto* dock = new QDockWidget(tr("Log"));
  dock->setObjectName("logDock");
  dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  dock->hide();

  buildPages();
  buildMenus();
  connect(back_, &QPushButton::clicked, this, &WizardWindow::back);
  connect(next_, &QPushButton::clicked, this, &WizardWindow::next);
  connect(steps_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    for (int i = 0; i < pageCount(); ++i)
      if (items_[i] == item && !goTo(i)) showPage(currentIndex());
  });
  connect(&doc_, &Document::titleChanged, this, &WizardWindow::updateTitle);
  connect(&doc_, &Document::changed, this, [this] {
    if (!problems_->text().isEmpty()) showProblems(page(currentIndex())->problems());
  });
  showPage(0);
  updateTitle();
  resize(1600, 960);
}

WizardWindow::~WizardWindow() = default;

void WizardWindow::buildPages() {
  auto addStep = [this](const QString& name) {
    auto* item = new QTreeWidgetItem(steps_, {name});
    item->setFlags(Qt::ItemIsEnabled);
    QFont f = item->font(0);
    f.setBold(true);
    item->setFont(0, f);
    item->setExpanded(true);
    return item;
  };
  auto add = [this](QTreeWidgetItem* step, Page* p) {
    pages_.push_back(p);
    stack_->addWidget(p);
    items_.push_back(new QTreeWidgetItem(step, {p->title()}));
  };
  auto* scene = addStep(tr("1. Scene"));
  add(scene, new EnvironmentPage(doc_, *scene_));
  add(scene, new SectionPage(binSection(), doc_, *scene_));
  add(scene, new RobotPage(doc_, *scene_));
  // The tool before the poses: the poses page shows and drags the tool's TCP, not the flange's.
  add(scene, new ToolPage(doc_, *scene_));
  add(scene, new PosesPage(doc_, *scene_));
  add(scene, new SectionPage(cameraSection(), doc_, *scene_));
  add(scene, new SectionPage(partSection(), doc_, *scene_));
  auto* grasps = addStep(tr("2. Grasp points"));
  add(grasps, new GraspPage(doc_, *scene_));
  auto* plugins = addStep(tr("3. Plugins"));
  add(plugins, new ServicesPage(doc_, *scene_, registry_));
  add(plugins, new StepsPage(doc_, *scene_, registry_));
  steps_->expandAll();
}

void WizardWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* newAction = file->addAction(tr("&New cell"), this, &WizardWindow::newDocument);
  newAction->setShortcut(QKeySequence::New);
  file->addAction(tr("&Open archive…"), QKeySequence::Open, this, &WizardWindow::openDialog);
  recent_ = file->addMenu(tr("Open &recent"));
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, &WizardWindow::save);
  file->addAction(tr("Save &as…"), QKeySequence::SaveAs, this, &WizardWindow::saveDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  auto* edit = menuBar()->addMenu(tr("&Edit"));
  auto* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  auto* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  auto* view = menuBar()->addMenu(tr("&View"));
  view->addAction(findChild<QDockWidget*>("logDock")->toggleViewAction());
  view->addAction(tr("Reset the 3D camera"), this, [this] { scene_->view()->resetCamera(); });
  updateRecentMenu();
}

int WizardWindow::currentIndex() const { return stack_->currentIndex(); }

void WizardWindow::showPage(int index) {
  stack_->setCurrentIndex(index);
  Page* p = pages_[index];
  pageTitle_->setText(p->title());
  pageHelp_->setText(p->help());
  reached_ = std::max(reached_, index);
  for (int i = 0; i < pageCount(); ++i) {
    items_[i]->setDisabled(i > reached_);
    QFont f = items_[i]->font(0);
    f.setUnderline(i == index);
    items_[i]->setFont(0, f);
  }
  steps_->setCurrentItem(items_[index]);
  back_->setEnabled(index > 0);
  next_->setText(index + 1 == pageCount() ? tr("Save") : tr("Next >"));
  showProblems({});
  p->refresh();
  p->activate();
}

bool WizardWindow::goTo(int index) {
  if (index < 0 || index >= pageCount() || index > reached_) return false;
  showPage(index);
  return true;
}

void WizardWindow::back() {
  if (currentIndex() > 0) showPage(currentIndex() - 1);
}

bool WizardWindow::next() {
  const QStringList problems = page(currentIndex())->problems();
  if (!problems.isEmpty()) {
    showProblems(problems);
    return false;
  }
  if (currentIndex() + 1 < pageCount()) {
    showPage(currentIndex() + 1);
    return true;
  }
  return save();
}

void WizardWindow::showProblems(const QStringList& problems) {
  if (problems.isEmpty()) {
    problems_->clear();
    problems_->setStyleSheet("background: transparent;");
    return;
  }
  problems_->setText(tr("Please fix this before going on:") + "\n• " + problems.join("\n• "));
  problems_->setStyleSheet("color: #c0392b; background: #fdecea; padding: 6px;");
  problemsArea_->verticalScrollBar()->setValue(0);
}

QString WizardWindow::problemsText() const { return problems_->text(); }

void WizardWindow::updateTitle() {
  const QString name = doc_.filePath().empty()
                           ? tr("New cell")
                           : QString::fromStdString(doc_.filePath().filename().string());
  setWindowTitle(tr("%1[*] — PickingDK wizard").arg(name));
  setWindowModified(doc_.isModified());
}

void WizardWindow::report(const QString& message, bool error) {
  log_->append(error ? LogLevel::Error : LogLevel::Info, message);
  statusBar()->showMessage(message, error ? 0 : 5000);
  if (error) {
    showProblems({message});
    if (interactive_) QMessageBox::warning(this, tr("PickingDK wizard"), message);
  }
}

bool WizardWindow::openFile(const fs::path& file) {
  if (!maybeSave()) return false;
  if (auto opened = doc_.open(file); !opened) {
    report(tr("The archive %1 cannot be opened: %2")
               .arg(QString::fromStdString(file.string()),
                    QString::fromStdString(opened.error().message)),
           true);
    return false;
  }
  addRecent(file);
  reached_ = pageCount() - 1;  // an existing archive: every step may be visited
  showPage(0);
  report(tr("Opened %1").arg(QString::fromStdString(file.string())), false);
  return true;
}

bool WizardWindow::saveAs(const fs::path& file) {
  if (auto saved = doc_.save(file, &registry_); !saved) {
    report(tr("The archive was not saved, nothing is lost: %1")
               .arg(QString::fromStdString(saved.error().message)),
           true);
    return false;
  }
  addRecent(file);
  // The archive is saved either way (nothing is lost); what a run would stop on is said now,
  // not at the run.
  const auto issues = checks::checkCell(doc_.cell(), doc_.dataDir());
  if (!issues.empty()) {
    QStringList lines;
    for (const auto& issue : issues) lines << QString::fromStdString(issue.describe());
    report(tr("Saved %1, but a run would stop on %n problem(s); fix and save again:\n• %2", "",
              static_cast<int>(issues.size()))
               .arg(QString::fromStdString(file.string()), lines.join("\n• ")),
           true);
    return true;
  }
  report(tr("Saved %1").arg(QString::fromStdString(file.string())), false);
  return true;
}

bool WizardWindow::save() {
  if (doc_.filePath().empty()) return saveDialog();
  return saveAs(doc_.filePath());
}

bool WizardWindow::saveDialog() {
  if (!interactive_) return false;
  QString file = QFileDialog::getSaveFileName(this, tr("Save the pipeline archive"),
                                              QDir::homePath() + "/cell.pdk",
                                              tr("Pipeline archives (*.pdk)"));
  if (file.isEmpty()) return false;
  if (!file.endsWith(".pdk")) file += ".pdk";
  return saveAs(file.toStdString());
}

void WizardWindow::openDialog() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Open a pipeline archive"), {},
                                                    tr("Pipeline archives (*.pdk)"));
  if (!file.isEmpty()) openFile(file.toStdString());
}

bool WizardWindow::newDocument() {
  if (!maybeSave()) return false;
  doc_.reset();
  reached_ = 0;
  showPage(0);
  return true;
}

bool WizardWindow::maybeSave() {
  if (!doc_.isModified() || !interactive_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The cell has changes that are not saved. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

void WizardWindow::closeEvent(QCloseEvent* event) {
  if (maybeSave()) event->accept();
  else event->ignore();
}

void WizardWindow::addRecent(const fs::path& file) {
  QSettings settings;
  QStringList files = settings.value(kRecentKey).toStringList();
  const QString path = QString::fromStdString(fs::absolute(file).string());
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecent) files.removeLast();
  settings.setValue(kRecentKey, files);
  updateRecentMenu();
}

void WizardWindow::updateRecentMenu() {
  recent_->clear();
  const QStringList files = QSettings().value(kRecentKey).toStringList();
  for (const QString& f : files)
    recent_->addAction(f, this, [this, f] { openFile(f.toStdString()); });
  recent_->setEnabled(!files.isEmpty());
}

std::vector<fs::path> WizardWindow::takeScreenshots(const fs::path& dir) {
  std::vector<fs::path> written;
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int keep = currentIndex();
  const int keepReached = reached_;
  reached_ = pageCount() - 1;
  for (int i = 0; i < pageCount(); ++i) {
    showPage(i);
    // Let the 3D view render (layout, GL initialisation, a few frames).
    for (int k = 0; k < 20; ++k) {
      QApplication::processEvents();
      QThread::msleep(20);
    }
    scene_->view()->update();
    QApplication::processEvents();
    const QString name = QString("%1_%2.png").arg(i + 1, 2, 10, QChar('0')).arg(pages_[i]->objectName().mid(5));
    const fs::path file = dir / name.toStdString();
    if (grab().save(QString::fromStdString(file.string()))) written.push_back(file);
  }
  reached_ = keepReached;
  showPage(keep);
  return written;
}

}  // namespace pdk::wizard
