#include "wizard/scene_panel.hpp"

#include <QLabel>
#include <QVBoxLayout>

#include "app/view/cell_scene.hpp"
#include "app/view/scene_view.hpp"
#include "app/view/tcp_handle.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/robot/robot_model.hpp"
#include "wizard/document.hpp"

namespace pdk::wizard {

using gui::Layer;

ScenePanel::ScenePanel(Document& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new gui::SceneView;
  view_->setObjectName("sceneView");
  view_->setMinimumSize(480, 400);
  scene_ = new gui::CellScene(*view_);
  handle_ = new gui::TcpHandle(*view_, this);
  status_ = new QLabel;
  status_->setObjectName("sceneStatus");
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #c0392b;");
  status_->hide();
  layout->addWidget(view_, 1);
  layout->addWidget(status_);
  connect(&doc_, &Document::changed, this, &ScenePanel::onDocumentChanged);
  connect(view_, &gui::SceneView::pointPicked, this, [this](const QVector3D& p, const QVector3D& n) {
    emit pointPicked(Eigen::Vector3d(p.x(), p.y(), p.z()), Eigen::Vector3d(n.x(), n.y(), n.z()));
  });
  onDocumentChanged();
}

ScenePanel::~ScenePanel() {
  delete handle_;
  delete scene_;
}

void ScenePanel::onDocumentChanged() {
  // Only what the 3D view draws: names, masses and poses shown elsewhere reload nothing, so
  // typing in those fields does not read every mesh again at each key.
  nlohmann::json key = cell::toJson(doc_.cell());
  key["part"].erase("grasp_points");
  key.erase("home_joints");
  key.erase("drop_joints");
  key.erase("name");
  key.erase("frames");
  for (const char* section : {"part", "tool"}) key[section].erase("name");
  key["part"].erase("mass");
  key["camera"].erase("model");
  key["data"] = doc_.dataDir().string();
  const std::string text = key.dump();
  if (text != loadedKey_) {
    loadedKey_ = text;
    ++sceneLoads_;
    // The document's robot model: the URDF is read again only when the cell's robot changes.
    auto shown = scene_->setCell(doc_.cell(), doc_.dataDir(), doc_.robotModel());
    problems_ = shown ? QString() : QString::fromStdString(shown.error().message);
    if (!framedOnce_) {
      scene_->frameCell();
      framedOnce_ = true;
    }
  }
  status_->setText(problems_);
  status_->setVisible(!problems_.isEmpty());
  applyMode();
}

void ScenePanel::applyMode() {
  const auto& c = doc_.cell();
  for (auto layer : {Layer::Environment, Layer::Bin, Layer::Robot, Layer::Tool, Layer::Camera,
                     Layer::Frames, Layer::Reach})
    scene_->setLayerVisible(layer, !partMode_);
  scene_->setLayerVisible(Layer::GraspPoints, partMode_);
  if (partMode_) {
    scene_->showPartPreview(Pose::Identity());
    scene_->clearGraspPointMarkers();
    const auto& points = c.part.graspPoints;
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
      scene_->addGraspPointMarker(points[i], Pose::Identity(), i == selected_);
    return;
  }
  scene_->hidePartPreview();
  std::vector<double> q = customJoints_ ? joints_ : c.homeJoints;
  if (auto model = scene_->robotModel()) {
    if (q.size() != model->dof()) q.assign(model->dof(), 0.0);
    scene_->setJointPositions(q);
  }
}

void ScenePanel::showReach(const std::vector<gui::ReachMarker>& markers) {
  scene_->setReachMarkers(markers);
  applyMode();
}

void ScenePanel::showCell() {
  const bool wasPart = partMode_;
  partMode_ = false;
  customJoints_ = false;
  handle_->setVisible(false);
  applyMode();
  if (wasPart) scene_->frameCell();
}

void ScenePanel::showJoints(const std::vector<double>& q) {
  const bool wasPart = partMode_;
  partMode_ = false;
  customJoints_ = true;
  joints_ = q;
  applyMode();
  if (wasPart) scene_->frameCell();
}

void ScenePanel::showPart(int selected) {
  const bool was = partMode_;
  partMode_ = true;
  selected_ = selected;
  handle_->setVisible(false);
  applyMode();
  if (!was) scene_->framePartPreview();
}

}  // namespace pdk::wizard
