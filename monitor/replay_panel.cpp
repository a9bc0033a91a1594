#include "monitor/replay_panel.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "monitor/params_editor.hpp"

namespace pdk::monitor {

namespace {

constexpr const char* kNoGrasping = "(none)";

}  // namespace

ReplayPanel::ReplayPanel(std::shared_ptr<ReplaySession> session, QWidget* parent)
    : QWidget(parent), session_(std::move(session)) {
  qRegisterMetaType<ReplayResult>();
  auto* layout = new QVBoxLayout(this);
  auto* openRow = new QHBoxLayout;
  auto* open = new QPushButton(tr("Open recording..."), this);
  open->setObjectName("replayOpen");
  source_ = new QLabel(tr("no recording"), this);
  source_->setWordWrap(true);
  openRow->addWidget(open);
  openRow->addWidget(source_, 1);
  layout->addLayout(openRow);

  auto* frameRow = new QHBoxLayout;
  prev_ = new QPushButton(tr("< Previous"), this);
  frame_ = new QSpinBox(this);
  frame_->setObjectName("replayFrame");
  frame_->setPrefix(tr("frame "));
  frame_->setRange(1, 1);
  next_ = new QPushButton(tr("Next >"), this);
  frameRow->addWidget(prev_);
  frameRow->addWidget(frame_, 1);
  frameRow->addWidget(next_);
  layout->addLayout(frameRow);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* body = new QWidget;
  auto* bodyLayout = new QVBoxLayout(body);
  auto* locBox = new QGroupBox(tr("Localization"), body);
  auto* locLayout = new QVBoxLayout(locBox);
  localization_ = new QComboBox(locBox);
  localization_->setObjectName("replayLocalization");
  localizationParams_ = new ParamsEditor(locBox);
  locLayout->addWidget(localization_);
  locLayout->addWidget(localizationParams_);
  auto* graspBox = new QGroupBox(tr("Grasping"), body);
  auto* graspLayout = new QVBoxLayout(graspBox);
  grasping_ = new QComboBox(graspBox);
  grasping_->setObjectName("replayGrasping");
  graspingParams_ = new ParamsEditor(graspBox);
  graspLayout->addWidget(grasping_);
  graspLayout->addWidget(graspingParams_);
  bodyLayout->addWidget(locBox);
  bodyLayout->addWidget(graspBox);
  bodyLayout->addStretch(1);
  scroll->setWidget(body);
  layout->addWidget(scroll, 1);

  run_ = new QPushButton(tr("Run on this frame"), this);
  run_->setObjectName("replayRun");
  layout->addWidget(run_);
  status_ = new QLabel(this);
  status_->setObjectName("replayStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);

  connect(open, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a recording folder"));
    if (!dir.isEmpty()) openRecording(dir);
  });
  connect(prev_, &QPushButton::clicked, this, [this] { frame_->setValue(frame_->value() - 1); });
  connect(next_, &QPushButton::clicked, this, [this] { frame_->setValue(frame_->value() + 1); });
  connect(frame_, &QSpinBox::valueChanged, this, [this](int v) { showFrame(v - 1); });
  connect(localization_, &QComboBox::currentIndexChanged, this, &ReplayPanel::onLocalizationChosen);
  connect(grasping_, &QComboBox::currentIndexChanged, this, &ReplayPanel::onGraspingChosen);
  connect(run_, &QPushButton::clicked, this, &ReplayPanel::runOnFrame);
  connect(&watcher_, &QFutureWatcher<Result<ReplayResult>>::finished, this, [this] {
    auto result = watcher_.result();
    run_->setEnabled(true);
    if (!result) {
      last_.reset();
      setStatus(tr("Run failed: %1").arg(QString::fromStdString(result.error().describe())), true);
      emit failed(status_->text());
    } else {
      last_ = *result;
      QString text = tr("frame %1: %2 part(s) localized in %3 s")
                         .arg(result->frameIndex + 1)
                         .arg(result->poses.size())
                         .arg(result->localizeSeconds, 0, 'f', 3);
      if (grasping_->currentText() != kNoGrasping) {
        if (result->graspError)
          text += tr("; grasping failed: %1")
                      .arg(QString::fromStdString(result->graspError->describe()));
        else
          text += tr("; %1 grasp(s) in %2 s")
                      .arg(result->grasps.size())
                      .arg(result->graspSeconds, 0, 'f', 3);
      }
      setStatus(text);
      emit resultReady(*result);
    }
    emit finishedRun();
  });
  fillImplementations();
}

ReplayPanel::~ReplayPanel() { watcher_.waitForFinished(); }

void ReplayPanel::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? "color:#e05050;" : "");
}

QString ReplayPanel::statusText() const { return status_->text(); }

bool ReplayPanel::running() const { return watcher_.isRunning(); }

int ReplayPanel::currentFrame() const { return frame_->value() - 1; }

void ReplayPanel::fillImplementations() {
  const QString loc = localization_->currentText(), grasp = grasping_->currentText();
  QSignalBlocker b1(localization_), b2(grasping_);
  localization_->clear();
  grasping_->clear();
  grasping_->addItem(kNoGrasping);
  for (const auto* impl : session_->registry()->implementations(ServiceType::Localization))
    localization_->addItem(QString::fromStdString(impl->name));
  for (const auto* impl : session_->registry()->implementations(ServiceType::Grasping))
    grasping_->addItem(QString::fromStdString(impl->name));
  if (!loc.isEmpty()) localization_->setCurrentText(loc);
  if (!grasp.isEmpty()) grasping_->setCurrentText(grasp);
}

void ReplayPanel::onLocalizationChosen() {
  const auto* impl = session_->registry()->find(ServiceType::Localization,
                                                localization_->currentText().toStdString());
  localizationParams_->setVisible(impl != nullptr);
  if (impl) localizationParams_->setSchema(impl->schema, pendingLocalization_, "localization");
  pendingLocalization_ = nlohmann::json::object();
}

void ReplayPanel::onGraspingChosen() {
  const auto* impl =
      session_->registry()->find(ServiceType::Grasping, grasping_->currentText().toStdString());
  graspingParams_->setVisible(impl != nullptr);
  if (impl) graspingParams_->setSchema(impl->schema, pendingGrasping_, "grasping");
  pendingGrasping_ = nlohmann::json::object();
}

void ReplayPanel::choose(const ServiceChoice& localization,
                         const std::optional<ServiceChoice>& grasping) {
  pendingLocalization_ = localization.params;
  if (localization_->currentText() == QString::fromStdString(localization.plugin))
    onLocalizationChosen();
  else
    localization_->setCurrentText(QString::fromStdString(localization.plugin));
  pendingGrasping_ = grasping ? grasping->params : nlohmann::json::object();
  const QString g = grasping ? QString::fromStdString(grasping->plugin) : QString(kNoGrasping);
  if (grasping_->currentText() == g)
    onGraspingChosen();
  else
    grasping_->setCurrentText(g);
}

void ReplayPanel::setPipelineChoices(const ServiceChoice& localization,
                                     const ServiceChoice& grasping) {
  fillImplementations();
  choose(localization, grasping);
}

bool ReplayPanel::openRecording(const QString& path) {
  if (running()) return false;
  if (auto status = session_->open(path.toStdString()); !status) {
    setStatus(
        tr("Cannot open the recording: %1").arg(QString::fromStdString(status.error().describe())),
        true);
    return false;
  }
  source_->setText(tr("%1 (%2 frames)").arg(path).arg(session_->frameCount()));
  {
    QSignalBlocker block(frame_);
    frame_->setRange(1, static_cast<int>(session_->frameCount()));
    frame_->setValue(1);
  }
  showFrame(0);
  return true;
}

void ReplayPanel::showFrame(int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= session_->frameCount() || running()) return;
  if (frame_->value() != index + 1) {
    QSignalBlocker block(frame_);
    frame_->setValue(index + 1);
  }
  auto frame = session_->frame(static_cast<std::size_t>(index));
  if (!frame) {
    setStatus(tr("Cannot read frame %1: %2")
                  .arg(index + 1)
                  .arg(QString::fromStdString(frame.error().describe())),
              true);
    return;
  }
  setStatus(tr("frame %1 of %2: %3 points")
                .arg(index + 1)
                .arg(session_->frameCount())
                .arg((*frame)->cloud.validCount()));
  emit frameShown(*frame);
}

void ReplayPanel::runOnFrame() {
  if (running()) return;
  if (session_->frameCount() == 0) {
    setStatus(tr("Open a recording first"), true);
    emit failed(status_->text());
    emit finishedRun();
    return;
  }
  std::vector<params::Issue> issues = localizationParams_->issues();
  if (grasping_->currentText() != kNoGrasping) {
    auto more = graspingParams_->issues();
    issues.insert(issues.end(), more.begin(), more.end());
  }
  if (!issues.empty()) {
    setStatus(
        tr("Fix the parameters first:\n%1").arg(QString::fromStdString(params::describe(issues))),
        true);
    emit failed(status_->text());
    emit finishedRun();
    return;
  }
  ServiceChoice loc{localization_->currentText().toStdString(), localizationParams_->values()};
  std::optional<ServiceChoice> grasp;
  if (grasping_->currentText() != kNoGrasping)
    grasp = ServiceChoice{grasping_->currentText().toStdString(), graspingParams_->values()};
  const auto index = static_cast<std::size_t>(currentFrame());
  run_->setEnabled(false);
  setStatus(tr("running %1 on frame %2 ...").arg(localization_->currentText()).arg(index + 1));
  auto session = session_;
  watcher_.setFuture(QtConcurrent::run([session, index, loc, grasp]() -> Result<ReplayResult> {
    try {
      return session->run(index, loc, grasp);
    } catch (const std::exception& e) {
      return fail(ErrorCode::Internal, std::string("the replay run failed: ") + e.what());
    }
  }));
}

}  // namespace pdk::monitor
