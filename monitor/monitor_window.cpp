#include "monitor/monitor_window.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "app/view/cell_scene.hpp"
#include "engine/archive/archive.hpp"
#include "engine/archive/script_trust.hpp"
#include "app/view/scene_view.hpp"
#include "monitor/device_panel.hpp"
#include "monitor/event_log_panel.hpp"
#include "monitor/frame_image.hpp"
#include "monitor/replay_panel.hpp"
#include "monitor/replay_session.hpp"
#include "monitor/script_process.hpp"
#include "monitor/script_trust_dialog.hpp"
#include "monitor/statistics_panel.hpp"
#include "monitor/twin_controller.hpp"

namespace pdk::monitor {

using pipeline::CycleState;

namespace {

QString stateColor(const QString& state) {
  if (state == "fault") return "#d63a3a";
  if (state == "paused" || state == "stopping") return "#d69a1a";
  if (state == "idle") return "#5a6270";
  return "#2f9e44";
}

}  // namespace

MonitorWindow::MonitorWindow(std::shared_ptr<const plugin::Registry> registry, QWidget* parent)
    : QMainWindow(parent), registry_(std::move(registry)) {
  session_ = std::make_unique<EngineSession>(registry_);
  replaySession_ = std::make_shared<ReplaySession>(registry_);
  buildUi();
  script_ = new ScriptProcess(this);
  connect(script_, &ScriptProcess::line, this, [this](const QString& text) {
    scriptOutput_.append(text);
    if (scriptLog_) scriptLog_->appendPlainText(text);
  });
  connect(script_, &ScriptProcess::finished, this, [this](int code) {
    message(code == 0 ? tr("The pipeline script ended")
                      : tr("The pipeline script stopped (exit code %1): see the Script tab").arg(code),
            code != 0);
  });
  connect(script_, &ScriptProcess::failed, this, [this](const QString& why) { message(why, true); });

  connect(session_.get(), &EngineSession::engineEvent, &model_, &MonitorModel::onEvent);
  connect(session_.get(), &EngineSession::engineEvent, twin_, &TwinController::onEvent);
  connect(session_.get(), &EngineSession::engineEvent, devices_, &DevicePanel::onEvent);
  connect(session_.get(), &EngineSession::engineEvent, this, [this](const pipeline::Event& e) {
    if (e.type == pipeline::EventType::FrameCaptured && e.frame) image_->showFrame(*e.frame);
  });
  connect(session_.get(), &EngineSession::cycleFinished, &model_, &MonitorModel::onCycle);
  connect(session_.get(), &EngineSession::busyChanged, this, &MonitorWindow::updateControls);
  connect(session_.get(), &EngineSession::runFinished, this, [this](const pipeline::RunReport& r) {
    message(tr("Run ended: %1 (%2 picks, %3 failed cycles)")
                .arg(QString::fromStdString(r.endReason))
                .arg(r.picks)
                .arg(r.failedCycles));
    updateControls();
  });
  connect(session_.get(), &EngineSession::loaded, this, [this](bool ok, const QString& text) {
    if (ok) {
      twin_->setSimulation(session_->simulation());
      message(tr("Ready: press Start to run the cell"));
    } else {
      message(tr("The pipeline could not be loaded: %1").arg(text), true);
    }
    updateControls();
  });
  connect(&model_, &MonitorModel::stateChanged, this, &MonitorWindow::updateControls);
  connect(&model_, &MonitorModel::faultRaised, this, &MonitorWindow::showFault);
  connect(&model_, &MonitorModel::faultCleared, this, [this] { faultBanner_->hide(); });

  connect(replayPanel_, &ReplayPanel::frameShown, this, [this](std::shared_ptr<const Frame> frame) {
    if (!session_->busy()) twin_->setLive(false);  // the scene shows the recording now
    scene_->setCloud(frame->cloud, frame->worldFromCamera, gui::CloudColoring::Height, 400000);
    scene_->setPoses({});
    scene_->setGrasp(std::nullopt);
    scene_->clearPath();
    image_->showFrame(*frame);
  });
  connect(replayPanel_, &ReplayPanel::resultReady, this, [this](const ReplayResult& r) {
    scene_->setPoses(r.poses);
    scene_->setGrasp(r.grasps.empty() ? std::nullopt : std::optional<Grasp>(r.grasps.front()));
  });
  updateControls();
}

MonitorWindow::~MonitorWindow() {
  // The session (and its thread) goes first: it may still send events to the twin.
  session_.reset();
  twin_->setSimulation(nullptr);
}

void MonitorWindow::buildUi() {
  setWindowTitle(tr("PickingDK Monitor"));
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addWidget(buildTopBar());
  layout->addWidget(buildControls());
  layout->addWidget(buildFaultBanner());
  devices_ = new DevicePanel(central);
  layout->addWidget(devices_);

  auto* split = new QSplitter(Qt::Horizontal, central);
  view_ = new gui::SceneView(split);
  view_->setObjectName("twinView");
  scene_ = std::make_unique<gui::CellScene>(*view_);
  scene_->setLayerVisible(gui::Layer::Collision, true);  // the planner's obstacles, as wireframes
  twin_ = new TwinController(*scene_, this);

  tabs_ = new QTabWidget(split);
  statistics_ = new StatisticsPanel(model_, tabs_);
  log_ = new EventLogPanel(model_, tabs_);
  image_ = new FrameImagePanel(tabs_);
  replayPanel_ = new ReplayPanel(replaySession_, tabs_);
  tabs_->addTab(statistics_, tr("Statistics"));
  tabs_->addTab(log_, tr("Event log"));
  tabs_->addTab(image_, tr("Image"));
  tabs_->addTab(replayPanel_, tr("Replay"));
  split->addWidget(view_);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 5);
  split->setStretchFactor(1, 2);
  split->setSizes({1150, 450});
  layout->addWidget(split, 1);
  setCentralWidget(central);
  message_ = new QLabel(this);
  statusBar()->addWidget(message_, 1);

  // View menu: layers of the twin.
  auto* viewMenu = menuBar()->addMenu(tr("&View"));
  const std::pair<gui::Layer, const char*> layers[] = {{gui::Layer::Cloud, "Point cloud"},
                                                       {gui::Layer::Poses, "Localized poses"},
                                                       {gui::Layer::Grasp, "Chosen grasp"},
                                                       {gui::Layer::Path, "Planned path"},
                                                       {gui::Layer::Parts, "Parts"},
                                                       {gui::Layer::Robot, "Robot"},
                                                       {gui::Layer::Tool, "Tool"},
                                                       {gui::Layer::Camera, "Camera"},
                                                       {gui::Layer::Bin, "Bin"},
                                                       {gui::Layer::Collision, "Collision objects"},
                                                       {gui::Layer::Frames, "Frames"},
                                                       {gui::Layer::Environment, "Environment"}};
  for (const auto& [layer, name] : layers) {
    auto* action = viewMenu->addAction(tr(name));
    action->setCheckable(true);
    action->setChecked(scene_->layerVisible(layer));
    connect(action, &QAction::toggled, this,
            [this, l = layer](bool on) { scene_->setLayerVisible(l, on); });
  }
  viewMenu->addSeparator();
  auto* coloring = viewMenu->addAction(tr("Colour the cloud by intensity"));
  coloring->setCheckable(true);
  connect(coloring, &QAction::toggled, this, [this](bool on) {
    twin_->setCloudColoring(on ? gui::CloudColoring::Intensity : gui::CloudColoring::Height);
  });
  viewMenu->addAction(tr("Reset camera"), this, [this] { scene_->frameCell(); });
  resize(1600, 950);
}

QWidget* MonitorWindow::buildTopBar() {
  auto* bar = new QFrame(this);
  bar->setObjectName("topBar");
  bar->setStyleSheet("#topBar{background:#23262b;border-radius:4px;} QLabel{color:#eee;}");
  auto* layout = new QHBoxLayout(bar);
  state_ = new QLabel(bar);
  state_->setObjectName("cycleState");
  state_->setMinimumWidth(170);
  state_->setAlignment(Qt::AlignCenter);
  cycle_ = new QLabel(bar);
  cycle_->setObjectName("cycleCounter");
  QFont big = cycle_->font();
  big.setPointSize(big.pointSize() + 4);
  big.setBold(true);
  state_->setFont(big);
  cycle_->setFont(big);
  counters_ = new QLabel(bar);
  counters_->setObjectName("counters");
  recordingLabel_ = new QLabel(bar);
  recordingLabel_->setStyleSheet("color:#ff5555;font-weight:bold;");
  layout->addWidget(state_);
  layout->addWidget(cycle_);
  layout->addWidget(counters_, 1);
  layout->addWidget(recordingLabel_);
  return bar;
}

QWidget* MonitorWindow::buildControls() {
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto button = [&](QPushButton*& b, const QString& text, const char* name) {
    b = new QPushButton(text, row);
    b->setObjectName(name);
    b->setMinimumHeight(34);
    layout->addWidget(b);
  };
  button(start_, tr("Start"), "start");
  button(pause_, tr("Pause"), "pause");
  button(step_, tr("Step"), "step");
  button(stop_, tr("Stop"), "stop");
  button(reset_, tr("Reset"), "reset");
  button(record_, tr("Record"), "record");
  record_->setCheckable(true);
  layout->addSpacing(16);
  layout->addWidget(new QLabel(tr("Speed"), row));
  speed_ = new QSlider(Qt::Horizontal, row);
  speed_->setObjectName("speed");
  speed_->setRange(1, 100);
  speed_->setValue(100);
  speed_->setMaximumWidth(220);
  speedLabel_ = new QLabel("100 %", row);
  layout->addWidget(speed_);
  layout->addWidget(speedLabel_);
  layout->addStretch(1);
  button(estop_, tr("EMERGENCY STOP"), "estop");
  estop_->setMinimumWidth(200);
  estop_->setStyleSheet(
      "QPushButton{background:#c92a2a;color:white;font-weight:bold;border-radius:4px;}"
      "QPushButton:pressed{background:#8b1a1a;}");

  connect(start_, &QPushButton::clicked, this, &MonitorWindow::start);
  connect(pause_, &QPushButton::clicked, this, &MonitorWindow::pause);
  connect(step_, &QPushButton::clicked, this, &MonitorWindow::step);
  connect(stop_, &QPushButton::clicked, this, &MonitorWindow::stop);
  connect(estop_, &QPushButton::clicked, this, &MonitorWindow::emergencyStop);
  connect(reset_, &QPushButton::clicked, this, &MonitorWindow::reset);
  connect(record_, &QPushButton::clicked, this, &MonitorWindow::toggleRecording);
  connect(speed_, &QSlider::valueChanged, this, [this](int v) {
    speedLabel_->setText(QStringLiteral("%1 %").arg(v));
    if (session_->ready())
      if (auto status = session_->setSpeedOverride(v); !status)
        message(QString::fromStdString(status.error().describe()), true);
  });
  return row;
}

QWidget* MonitorWindow::buildFaultBanner() {
  faultBanner_ = new QFrame(this);
  faultBanner_->setObjectName("faultBanner");
  faultBanner_->setStyleSheet(
      "#faultBanner{background:#5c1e1e;border:1px solid #d63a3a;border-radius:4px;}"
      "QLabel{color:#fff;}");
  auto* layout = new QVBoxLayout(faultBanner_);
  faultTitle_ = new QLabel(faultBanner_);
  QFont bold = faultTitle_->font();
  bold.setBold(true);
  bold.setPointSize(bold.pointSize() + 2);
  faultTitle_->setFont(bold);
  faultDetails_ = new QLabel(faultBanner_);
  faultDetails_->setWordWrap(true);
  faultActions_ = new QHBoxLayout;
  layout->addWidget(faultTitle_);
  layout->addWidget(faultDetails_);
  layout->addLayout(faultActions_);
  faultBanner_->hide();
  return faultBanner_;
}

Status MonitorWindow::openArchive(const std::filesystem::path& archive,
                                  const SessionOptions& options) {
  // Code in an archive runs only once trusted: the script and its hash are shown first.
  if (auto peek = archive::readArchive(archive); peek) {
    if (const auto sha = archive::scriptSha256(peek->manifest)) {
      const auto& bytes = peek->dataFiles.at(std::string(archive::kScriptEntry));
      return openScript(archive, std::string(bytes.begin(), bytes.end()), *sha);
    }
  }
  twin_->setSimulation(nullptr);
  devices_->clear();
  if (auto status = session_->open(archive, options); !status) {
    message(tr("Cannot open '%1': %2")
                .arg(QString::fromStdString(archive.string()),
                     QString::fromStdString(status.error().describe())),
            true);
    return status;
  }
  model_.clear();
  const auto* loaded = session_->archive();
  if (auto shown = scene_->setCell(loaded->cell, loaded->dataDir); !shown)
    message(QString::fromStdString(shown.error().message), true);
  scene_->frameCell();
  replaySession_->setCell(loaded->cell, loaded->dataDir, loaded->pipeline.cycle.seed);
  auto binding = [&](ServiceType type) {
    auto it = loaded->pipeline.services.find(type);
    return it == loaded->pipeline.services.end()
               ? ServiceChoice{}
               : ServiceChoice{it->second.plugin, it->second.params};
  };
  replayPanel_->setPipelineChoices(binding(ServiceType::Localization),
                                   binding(ServiceType::Grasping));
  {
    QSignalBlocker block(speed_);
    speed_->setValue(static_cast<int>(loaded->pipeline.cycle.speedOverride));
    speedLabel_->setText(QStringLiteral("%1 %").arg(speed_->value()));
  }
  setWindowTitle(tr("PickingDK Monitor - %1").arg(QString::fromStdString(loaded->pipeline.name)));
  message(tr("Loading the pipeline ..."));
  updateControls();
  return {};
}

Status MonitorWindow::openScript(const std::filesystem::path& archive, const std::string& script,
                                 const std::string& sha256) {
  const QString file = QString::fromStdString(archive.string());
  const QString sha = QString::fromStdString(sha256);
  if (!scriptPrompt_) {
    scriptPrompt_ = [this](const QString& a, const QString& text, const QString& hash) {
      ScriptTrustDialog dialog(a, text, hash, this);
      return dialog.exec() == QDialog::Accepted;
    };
  }
  if (!scriptPrompt_(file, QString::fromStdString(script), sha)) {
    message(tr("'%1' was not opened: its pipeline script was not trusted").arg(file), true);
    return fail(ErrorCode::InvalidInput,
                archive.string() + " holds a pipeline script (pipeline.py, SHA-256 " + sha256 +
                    ") that was not trusted; nothing ran");
  }
  if (script_->running())
    return fail(ErrorCode::InvalidInput, "a pipeline script is running; wait for it to end");
  if (!scriptLog_) {
    scriptLog_ = new QPlainTextEdit(this);
    scriptLog_->setReadOnly(true);
    tabs_->addTab(scriptLog_, tr("Script"));
  }
  scriptLog_->clear();
  scriptOutput_.clear();
  tabs_->setCurrentWidget(scriptLog_);
  setWindowTitle(tr("PickingDK Monitor - pipeline script of %1").arg(file));
  message(tr("Running the pipeline script of '%1' (its own process; the 3D view does not follow "
             "it)").arg(file));
  const QString pdk = QCoreApplication::applicationDirPath() + QStringLiteral("/pdk");
  if (!script_->start(pdk, file, sha, maxCycles_))
    return fail(ErrorCode::NotFound, "cannot start " + pdk.toStdString() + " for the pipeline script");
  return {};
}

QString MonitorWindow::topBarText() const {
  return state_->text() + " | " + cycle_->text() + " | " + counters_->text();
}

void MonitorWindow::showPanel(const QString& name) {
  const QStringList names = {"statistics", "log", "image", "replay"};
  const int index = names.indexOf(name);
  if (index >= 0) tabs_->setCurrentIndex(index);
}

void MonitorWindow::updateControls() {
  const QString state = model_.stateText();
  state_->setText(state.toUpper());
  state_->setStyleSheet(
      QStringLiteral("background:%1;border-radius:4px;padding:4px 10px;").arg(stateColor(state)));
  cycle_->setText(tr("cycle %1").arg(model_.currentCycle()));
  const auto& c = model_.counters();
  counters_->setText(
      tr("%1 picks, %2 failed, %3 faults").arg(c.picks).arg(c.failures).arg(c.faults));

  const bool ready = session_->ready();
  const bool busy = session_->busy();
  const auto engineState = session_->state();
  const bool faulted = engineState == CycleState::Faulted;
  const bool paused = engineState == CycleState::Paused;
  start_->setEnabled(ready && !faulted && (!busy || paused));
  start_->setText(paused ? tr("Resume") : tr("Start"));
  pause_->setEnabled(ready && busy && engineState == CycleState::Running);
  step_->setEnabled(ready && !busy && !faulted);
  stop_->setEnabled(ready && busy);
  estop_->setEnabled(session_->archive() != nullptr);
  reset_->setEnabled(ready && faulted && !busy);
  speed_->setEnabled(ready);
  recordingLabel_->setText(session_->recording() ? tr("REC") : QString());
  record_->setChecked(session_->recording());
}

void MonitorWindow::start() {
  if (session_->state() == CycleState::Faulted) {
    message(tr("The cell is faulted: check it, then press Reset before starting again"), true);
    return;
  }
  if (session_->state() == CycleState::Paused) {
    session_->resume();
  } else if (!session_->busy()) {
    session_->start(maxCycles_);
  }
  updateControls();
}

void MonitorWindow::pause() {
  session_->pause();
  updateControls();
}

void MonitorWindow::step() {
  if (session_->state() == CycleState::Faulted) {
    message(tr("The cell is faulted: check it, then press Reset before a step"), true);
    return;
  }
  session_->step();
  updateControls();
}

void MonitorWindow::stop() {
  session_->stop();
  message(tr("Stopping after this cycle ..."));
  updateControls();
}

void MonitorWindow::emergencyStop() {
  session_->emergencyStop();
  updateControls();
}

void MonitorWindow::reset() {
  if (auto status = session_->reset(); !status) {
    message(QString::fromStdString(status.error().message), true);
    return;
  }
  model_.acknowledgeFault();
  message(tr("Fault reset: the cell is ready"));
  updateControls();
}

void MonitorWindow::toggleRecording() {
  if (session_->recording()) {
    if (auto status = session_->stopRecording(); !status)
      message(tr("The recording is incomplete: %1")
                  .arg(QString::fromStdString(status.error().describe())),
              true);
    else
      message(tr("Recording saved"));
    updateControls();
    return;
  }
  std::filesystem::path dir = recordFolder_;
  if (dir.empty()) {
    const QString base = QDir::homePath() + "/pdk-recordings/" +
                         QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
    const QString chosen = QFileDialog::getSaveFileName(this, tr("Record into folder"), base);
    if (chosen.isEmpty()) {
      updateControls();
      return;
    }
    dir = chosen.toStdString();
  }
  if (auto status = session_->startRecording(dir); !status)
    message(tr("Cannot record: %1").arg(QString::fromStdString(status.error().describe())), true);
  else
    message(tr("Recording frames and events into %1").arg(QString::fromStdString(dir.string())));
  updateControls();
}

void MonitorWindow::showFault(const FaultAdvice& advice) {
  faultTitle_->setText(advice.title);
  faultDetails_->setText(advice.details);
  while (auto* item = faultActions_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  for (auto action : advice.actions) {
    auto* b = new QPushButton(actionLabel(action), faultBanner_);
    connect(b, &QPushButton::clicked, this, [this, action] { onFaultAction(action); });
    faultActions_->addWidget(b);
  }
  auto* dismiss = new QPushButton(tr("Dismiss"), faultBanner_);
  connect(dismiss, &QPushButton::clicked, &model_, &MonitorModel::acknowledgeFault);
  faultActions_->addWidget(dismiss);
  faultActions_->addStretch(1);
  faultBanner_->show();
  updateControls();
}

void MonitorWindow::onFaultAction(OperatorAction action) {
  const bool faulted = session_->state() == CycleState::Faulted;
  switch (action) {
    case OperatorAction::Retry:
    case OperatorAction::SkipPart:
      if (faulted) {
        if (session_->busy()) {
          message(tr("The cell is still ending its cycle; try again in a moment"), true);
          return;
        }
        if (auto status = session_->reset(); !status) {
          message(QString::fromStdString(status.error().message), true);
          return;
        }
      }
      model_.acknowledgeFault();
      if (!session_->busy()) session_->start(maxCycles_);
      break;
    case OperatorAction::Stop:
      session_->stop();
      model_.acknowledgeFault();
      break;
  }
  updateControls();
}

void MonitorWindow::message(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? "color:#e03131;" : "");
}

}  // namespace pdk::monitor
