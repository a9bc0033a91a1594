#include "wizard/pages/poses_page.hpp"

#include <cmath>
#include <numbers>

#include <QButtonGroup>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include "app/view/tcp_handle.hpp"
#include "engine/robot/robot_model.hpp"
#include "wizard/scene_panel.hpp"

namespace pdk::wizard {
namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}

PosesPage::PosesPage(Document& doc, ScenePanel& scene, QWidget* parent)
    : Page(doc, scene, parent) {
  setObjectName("page_poses");
  auto* layout = new QVBoxLayout(this);
  auto* which = new QHBoxLayout;
  home_ = new QRadioButton(tr("Home pose"));
  home_->setObjectName("homeTarget");
  drop_ = new QRadioButton(tr("Drop pose"));
  drop_->setObjectName("dropTarget");
  home_->setChecked(true);
  auto* group = new QButtonGroup(this);
  group->addButton(home_);
  group->addButton(drop_);
  which->addWidget(home_);
  which->addWidget(drop_);
  which->addStretch(1);
  auto* copy = new QPushButton(tr("Copy home to drop"));
  which->addWidget(copy);
  layout->addLayout(which);
  gridHost_ = new QWidget;
  grid_ = new QGridLayout(gridHost_);
  layout->addWidget(gridHost_);
  tcp_ = new QLabel;
  tcp_->setObjectName("tcpReadout");
  tcp_->setWordWrap(true);
  layout->addWidget(tcp_);
  drag_ = new QLabel;
  drag_->setObjectName("dragMessage");
  drag_->setWordWrap(true);
  drag_->setStyleSheet("color: #c0392b;");
  drag_->hide();
  layout->addWidget(drag_);
  layout->addStretch(1);
  gui::TcpHandle* handle = scene_.tcpHandle();
  connect(handle, &gui::TcpHandle::dragStarted, this, [this] { ++dragCount_; });
  connect(handle, &gui::TcpHandle::dragged, this, [this](const Pose& target) {
    if (isVisible()) scene_.tcpHandle()->setReachable(moveTcpTo(target));
  });
  connect(handle, &gui::TcpHandle::dragFinished, this, [this] {
    // Back onto the robot's TCP: after an unreachable target the handle shows where it is.
    scene_.tcpHandle()->setReachable(true);
    placeHandle();
  });
  connect(home_, &QRadioButton::toggled, this,
          [this](bool on) { setTarget(on ? Target::Home : Target::Drop); });
  connect(copy, &QPushButton::clicked, this, [this] {
    apply(tr("Copy the home pose to the drop pose"),
          [](DocumentState& s) { s.cell.dropJoints = s.cell.homeJoints; });
    refresh();
  });
  refresh();
}

QString PosesPage::title() const { return tr("Home and drop poses"); }

QString PosesPage::help() const {
  return tr("Jog the joints, or drag the TCP sphere in the 3D view, to the home pose (clear of the "
            "bin and the camera's view) and to the pose where the part is dropped.");
}

std::vector<double> PosesPage::currentJoints() const {
  return target_ == Target::Home ? doc_.cell().homeJoints : doc_.cell().dropJoints;
}

void PosesPage::setTarget(Target target) {
  target_ = target;
  {
    QSignalBlocker a(home_), b(drop_);
    home_->setChecked(target == Target::Home);
    drop_->setChecked(target == Target::Drop);
  }
  drag_->hide();
  refresh();
  scene_.showJoints(currentJoints());
  placeHandle();
}

void PosesPage::activate() {
  scene_.showJoints(currentJoints());
  placeHandle();
}

std::optional<Pose> PosesPage::currentTcp() const {
  auto model = doc_.robotModel();
  if (!model) return std::nullopt;
  auto q = currentJoints();
  q.resize(model->dof(), 0.0);
  auto tcp = model->withTool(doc_.cell().tool.flangeFromTcp)->tcpPose(q);
  if (!tcp) return std::nullopt;
  return *tcp;
}

void PosesPage::placeHandle() {
  auto* handle = scene_.tcpHandle();
  const auto tcp = currentTcp();
  if (!tcp || !isVisible()) {
    if (isVisible()) handle->setVisible(false);
    return;
  }
  handle->setPose(*tcp);
  handle->setVisible(true);
}

QString PosesPage::dragMessage() const { return drag_->isHidden() ? QString() : drag_->text(); }

bool PosesPage::moveTcpTo(const Pose& target) {
  auto model = doc_.robotModel();
  if (!model) return false;
  std::vector<double> seed = currentJoints();
  seed.resize(model->dof(), 0.0);
  robot::IkOptions options;
  options.positionTolerance = 1e-5;
  options.orientationTolerance = 1e-4;
  options.randomRestarts = 8;
  auto q = model->withTool(doc_.cell().tool.flangeFromTcp)->inverseKinematics(target, seed, options);
  if (!q) {
    const Eigen::Vector3d p = target.translation() * 1000.0;
    drag_->setText(tr("The robot cannot reach the TCP at x %1 mm, y %2 mm, z %3 mm with this "
                      "orientation (%4). The joints stay as they were.")
                       .arg(p.x(), 0, 'f', 0).arg(p.y(), 0, 'f', 0).arg(p.z(), 0, 'f', 0)
                       .arg(QString::fromStdString(q.error().message)));
    drag_->show();
    return false;
  }
  drag_->hide();
  const bool home = target_ == Target::Home;
  setJoints(*q, home ? tr("Drag the home pose") : tr("Drag the drop pose"),
            mergeKey(10 + 2 * (dragCount_ % 40) + (home ? 0 : 1)));
  return true;
}

void PosesPage::setJoints(const std::vector<double>& q, const QString& text, int key) {
  const bool home = target_ == Target::Home;
  apply(text, [&](DocumentState& s) { (home ? s.cell.homeJoints : s.cell.dropJoints) = q; }, key);
  for (std::size_t i = 0; i < spins_.size() && i < q.size(); ++i) {
    QSignalBlocker a(spins_[i]), b(sliders_[i]);
    spins_[i]->setValue(q[i] * kDeg);
    sliders_[i]->setValue(static_cast<int>(std::lround(q[i] * kDeg * 10)));
  }
  scene_.showJoints(q);
  showTcp();
}

void PosesPage::rebuildControls() {
  auto model = doc_.robotModel();
  const std::string key = doc_.cell().robot.urdf + "|" + (model ? model->tipLink() : "");
  const std::size_t dof = model ? model->dof() : 0;
  if (dof == builtDof_ && key == builtFor_) return;
  builtDof_ = dof;
  builtFor_ = key;
  for (auto* w : gridHost_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) delete w;
  sliders_.clear();
  spins_.clear();
  if (!model) {
    grid_->addWidget(new QLabel(tr("Choose a robot first.")), 0, 0);
    return;
  }
  for (std::size_t i = 0; i < dof; ++i) {
    const auto& lim = model->limits()[i];
    const double lo = lim.hasPositionLimits ? lim.lower * kDeg : -360.0;
    const double hi = lim.hasPositionLimits ? lim.upper * kDeg : 360.0;
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(static_cast<int>(std::ceil(lo * 10)), static_cast<int>(std::floor(hi * 10)));
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(QString("joint_%1").arg(i));
    spin->setRange(lo, hi);
    spin->setDecimals(2);
    spin->setSuffix(" °");
    spin->setKeyboardTracking(false);
    grid_->addWidget(new QLabel(QString::fromStdString(model->jointNames()[i])), int(i), 0);
    grid_->addWidget(slider, int(i), 1);
    grid_->addWidget(spin, int(i), 2);
    const int index = static_cast<int>(i);
    connect(slider, &QSlider::valueChanged, this, [this, index](int v) {
      setJoint(index, v / 10.0 / kDeg);
    });
    connect(spin, &QDoubleSpinBox::valueChanged, this,
            [this, index](double v) { setJoint(index, v / kDeg); });
    sliders_.push_back(slider);
    spins_.push_back(spin);
  }
  grid_->setColumnStretch(1, 1);
}

void PosesPage::refresh() {
  // Undo, redo or another archive: a message about an earlier drag no longer holds.
  drag_->hide();
  rebuildControls();
  const auto q = currentJoints();
  for (std::size_t i = 0; i < spins_.size(); ++i) {
    const double v = i < q.size() ? q[i] : 0.0;
    QSignalBlocker a(spins_[i]), b(sliders_[i]);
    spins_[i]->setValue(v * kDeg);
    sliders_[i]->setValue(static_cast<int>(std::lround(v * kDeg * 10)));
  }
  showTcp();
  if (isVisible()) {
    // Undo, redo or another page changed the joints: the robot and the handle follow.
    scene_.showJoints(q);
    placeHandle();
  }
}

void PosesPage::setJoint(int index, double radians) {
  auto model = doc_.robotModel();
  if (!model || index < 0 || static_cast<std::size_t>(index) >= model->dof()) return;
  std::vector<double> q = currentJoints();
  q.resize(model->dof(), 0.0);
  if (std::abs(q[index] - radians) < 1e-9) return;
  q[index] = radians;
  const bool home = target_ == Target::Home;
  apply(home ? tr("Jog the home pose") : tr("Jog the drop pose"),
        [&](DocumentState& s) { (home ? s.cell.homeJoints : s.cell.dropJoints) = q; },
        mergeKey(home ? 1 : 2));
  {
    QSignalBlocker a(spins_[index]), b(sliders_[index]);
    spins_[index]->setValue(radians * kDeg);
    sliders_[index]->setValue(static_cast<int>(std::lround(radians * kDeg * 10)));
  }
  scene_.showJoints(q);
  showTcp();
  placeHandle();
}

void PosesPage::showTcp() {
  auto model = doc_.robotModel();
  if (!model) {
    tcp_->clear();
    return;
  }
  auto tcp = model->withTool(doc_.cell().tool.flangeFromTcp)->tcpPose(
      [&] { auto q = currentJoints(); q.resize(model->dof(), 0.0); return q; }());
  if (!tcp) {
    tcp_->setText(QString::fromStdString(tcp.error().message));
    return;
  }
  const Eigen::Vector3d p = tcp->translation() * 1000.0;
  const Eigen::Vector3d rpy = rpyFromRotation(tcp->linear()) * kDeg;
  tcp_->setText(tr("TCP: x %1 mm, y %2 mm, z %3 mm; roll %4°, pitch %5°, yaw %6°")
                    .arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1)
                    .arg(rpy.x(), 0, 'f', 1).arg(rpy.y(), 0, 'f', 1).arg(rpy.z(), 0, 'f', 1));
}

QStringList PosesPage::problems() const {
  QStringList out;
  auto model = doc_.robotModel();
  if (!model) return {tr("Choose a robot first (previous step).")};
  const auto check = [&](const std::vector<double>& q, const QString& what) {
    if (q.size() != model->dof()) {
      out << tr("The %1 has %2 joint values, the robot has %3 joints.").arg(what).arg(q.size()).arg(model->dof());
    } else if (auto ok = model->checkJoints(q); !ok) {
      out << tr("The %1: %2").arg(what, QString::fromStdString(ok.error().message));
    }
  };
  check(doc_.cell().homeJoints, tr("home pose"));
  check(doc_.cell().dropJoints, tr("drop pose"));
  return out;
}

}  // namespace pdk::wizard
