#include "wizard/pages/reach_panel.hpp"

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "app/view/cell_scene.hpp"
#include "engine/checks/bin_reach.hpp"
#include "wizard/document.hpp"
#include "wizard/scene_panel.hpp"

namespace pdk::wizard {

ReachPanel::ReachPanel(Document& doc, ScenePanel& scene, QWidget* parent)
    : QWidget(parent), doc_(doc), scene_(scene) {
  setObjectName("reachPanel");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  button_ = new QPushButton(tr("Check reach"));
  button_->setObjectName("checkReach");
  button_->setToolTip(tr("Tries a top-down pick at 100 points over the bin floor (inverse "
                         "kinematics and collisions) and draws them: green reachable, red not."));
  summary_ = new QLabel;
  summary_->setObjectName("reachSummary");
  summary_->setWordWrap(true);
  layout->addWidget(button_);
  layout->addWidget(summary_, 1);
  connect(button_, &QPushButton::clicked, this, [this] { check(); });
  // A changed cell makes the map stale; the view drops it on reload, the summary goes too.
  connect(&doc_, &Document::changed, this, [this] { summary_->clear(); });
}

int ReachPanel::check(int grid) {
  if (doc_.cell().robot.urdf.empty()) {
    summary_->setText(tr("Choose the robot first (next page), then come back to check the reach."));
    return -1;
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  auto samples = checks::sampleBinReach(doc_.cell(), doc_.dataDir(), grid);
  QApplication::restoreOverrideCursor();
  if (!samples) {
    summary_->setText(tr("The reach cannot be checked: %1")
                          .arg(QString::fromStdString(samples.error().message)));
    return -1;
  }
  std::vector<gui::ReachMarker> markers;
  int reachable = 0;
  QString firstWhy;
  for (const auto& s : *samples) {
    markers.push_back({s.position, s.reachable});
    if (s.reachable) ++reachable;
    else if (firstWhy.isEmpty()) firstWhy = QString::fromStdString(s.why);
  }
  scene_.showReach(markers);
  const int total = static_cast<int>(samples->size());
  summary_->setText(reachable == total
                        ? tr("All %1 pick positions over the bin floor are reachable from above.")
                              .arg(total)
                        : tr("%1 of %2 pick positions reachable from above; the red ones are not "
                             "(first: %3). Move the bin or the robot.")
                              .arg(reachable)
                              .arg(total)
                              .arg(firstWhy));
  return reachable;
}

QString ReachPanel::summary() const { return summary_->text(); }

}  // namespace pdk::wizard
