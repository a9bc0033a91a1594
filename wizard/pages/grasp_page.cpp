#include "wizard/pages/grasp_page.hpp"

#include <numbers>

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include "engine/cell/cell_json.hpp"
#include "wizard/scene_panel.hpp"

namespace pdk::wizard {
namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

/// One grasp point as cell.json with position and approach (the engine derives the pose).
json pointJson(const cell::GraspPoint& g) {
  const Eigen::Vector3d p = g.position(), a = g.approach();
  return {{"name", g.name},
          {"position", {p.x(), p.y(), p.z()}},
          {"approach", {a.x(), a.y(), a.z()}},
          {"approach_distance", g.approachDistance},
          {"tilt_tolerance", g.tiltTolerance},
          {"rotation_tolerance", g.rotationTolerance},
          {"priority", g.priority}};
}

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

GraspPage::GraspPage(Document& doc, ScenePanel& scene, QWidget* parent)
    : Page(doc, scene, parent) {
  setObjectName("page_grasps");
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(0, ColumnCount);
  table_->setObjectName("graspTable");
  table_->setHorizontalHeaderLabels({tr("Name"), tr("x (mm)"), tr("y (mm)"), tr("z (mm)"),
                                     tr("approach x"), tr("approach y"), tr("approach z"),
                                     tr("distance (mm)"), tr("tilt tol. (°)"),
                                     tr("rotation tol. (°)"), tr("priority")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  auto* buttons = new QHBoxLayout;
  auto* remove = new QPushButton(tr("Remove grasp point"));
  buttons->addWidget(remove);
  buttons->addStretch(1);
  auto* symmetry = new QFormLayout;
  order_ = new QSpinBox;
  order_->setObjectName("symmetryOrder");
  order_->setRange(1, 360);
  order_->setToolTip(tr("n-fold rotational symmetry about the part's z axis (1: none)."));
  continuous_ = new QCheckBox(tr("Body of revolution about z"));
  continuous_->setObjectName("symmetryContinuous");
  symmetry->addRow(tr("Symmetry order about z:"), order_);
  symmetry->addRow(QString(), continuous_);
  error_ = new QLabel;
  error_->setObjectName("graspError");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #c0392b;");
  error_->hide();
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addLayout(symmetry);
  layout->addWidget(error_);
  connect(remove, &QPushButton::clicked, this, &GraspPage::removeSelected);
  connect(table_, &QTableWidget::cellChanged, this, &GraspPage::onCellEdited);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    if (isVisible()) scene_.showPart(table_->currentRow());
  });
  connect(order_, &QSpinBox::valueChanged, this, &GraspPage::onSymmetryEdited);
  connect(continuous_, &QCheckBox::toggled, this, &GraspPage::onSymmetryEdited);
  connect(&scene_, &ScenePanel::pointPicked, this,
          [this](const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
            if (isVisible() && scene_.showingPart()) addGraspAt(p, n);
          });
  refresh();
}

QString GraspPage::title() const { return tr("Grasp points"); }

QString GraspPage::help() const {
  return tr("Click on the part's surface to add a grasp point there; the tool approaches against "
            "the surface normal and is drawn where it would hold the part. Edit the values in the "
            "table.");
}

void GraspPage::activate() {
  // Start with the first grasp point selected, so its tool is drawn highlighted.
  if (table_->currentRow() < 0 && table_->rowCount() > 0) table_->selectRow(0);
  scene_.showPart(table_->currentRow());
}

void GraspPage::refresh() {
  filling_ = true;
  const auto& points = doc_.cell().part.graspPoints;
  const int selected = table_->currentRow();
  // Refilling after an edit must not move the table under the user's eyes.
  const int scrolledTo = table_->verticalScrollBar()->value();
  const int scrolledAcross = table_->horizontalScrollBar()->value();
  table_->setRowCount(static_cast<int>(points.size()));
  for (int r = 0; r < static_cast<int>(points.size()); ++r) {
    const auto& g = points[r];
    const Eigen::Vector3d p = g.position() * 1000.0, a = g.approach();
    const QString values[ColumnCount] = {
        QString::fromStdString(g.name), number(p.x(), 2), number(p.y(), 2), number(p.z(), 2),
        number(a.x(), 4), number(a.y(), 4), number(a.z(), 4),
        number(g.approachDistance * 1000.0, 1), number(g.tiltTolerance * kDeg, 1),
        number(g.rotationTolerance * kDeg, 1), QString::number(g.priority)};
    for (int c = 0; c < ColumnCount; ++c) {
      auto* item = table_->item(r, c);
      if (!item) table_->setItem(r, c, item = new QTableWidgetItem);
      item->setText(values[c]);
    }
  }
  if (selected >= 0 && selected < table_->rowCount()) table_->selectRow(selected);
  table_->verticalScrollBar()->setValue(scrolledTo);
  table_->horizontalScrollBar()->setValue(scrolledAcross);
  order_->setValue(doc_.cell().part.symmetry.discreteOrder);
  continuous_->setChecked(doc_.cell().part.symmetry.continuous);
  filling_ = false;
  if (isVisible()) scene_.showPart(table_->currentRow());
}

void GraspPage::addGraspAt(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  if (normal.norm() < 1e-9) return;
  json c = cell::toJson(doc_.cell());
  json g = {{"name", QString("grasp %1").arg(doc_.cell().part.graspPoints.size() + 1).toStdString()},
            {"position", {point.x(), point.y(), point.z()}},
            {"approach", {-normal.x(), -normal.y(), -normal.z()}},
            {"approach_distance", 0.08},
            {"tilt_tolerance", 0.0},
            {"rotation_tolerance", 0.0},
            {"priority", 0}};
  c["part"]["grasp_points"].push_back(g);
  auto parsed = cell::cellFromJson(c);
  if (!parsed) {
    error_->setText(QString::fromStdString(parsed.error().message));
    error_->show();
    return;
  }
  error_->hide();
  apply(tr("Add a grasp point"), [&](DocumentState& s) { s.cell.part = parsed->part; });
  refresh();
  table_->selectRow(table_->rowCount() - 1);
}

void GraspPage::removeSelected() {
  const int row = table_->currentRow();
  if (row < 0 || row >= static_cast<int>(doc_.cell().part.graspPoints.size())) return;
  apply(tr("Remove a grasp point"), [&](DocumentState& s) {
    s.cell.part.graspPoints.erase(s.cell.part.graspPoints.begin() + row);
  });
  refresh();
}

void GraspPage::onCellEdited(int row, int column) {
  if (filling_) return;
  json c = cell::toJson(doc_.cell());
  json points = json::array();
  for (const auto& g : doc_.cell().part.graspPoints) points.push_back(pointJson(g));
  if (row < 0 || row >= static_cast<int>(points.size())) return;
  const QString text = table_->item(row, column)->text().trimmed();
  bool ok = true;
  const double v = text.toDouble(&ok);
  json& g = points[row];
  if (column == Name) {
    g["name"] = text.toStdString();
    ok = true;
  } else if (!ok) {
    error_->setText(tr("Row %1: '%2' is not a number.").arg(row + 1).arg(text));
    error_->show();
    return;
  } else if (column >= X && column <= Z) {
    g["position"][column - X] = v / 1000.0;
  } else if (column >= Ax && column <= Az) {
    g["approach"][column - Ax] = v;
  } else if (column == Distance) {
    g["approach_distance"] = v / 1000.0;
  } else if (column == Tilt) {
    g["tilt_tolerance"] = v / kDeg;
  } else if (column == Rotation) {
    g["rotation_tolerance"] = v / kDeg;
  } else if (column == Priority) {
    g["priority"] = static_cast<int>(std::lround(v));
  }
  c["part"]["grasp_points"] = points;
  auto parsed = cell::cellFromJson(c);
  if (!parsed) {
    error_->setText(QString::fromStdString(parsed.error().message));
    error_->show();
    return;
  }
  error_->hide();
  apply(tr("Edit a grasp point"), [&](DocumentState& s) { s.cell.part = parsed->part; },
        mergeKey(row * ColumnCount + column));
  refresh();
}

void GraspPage::onSymmetryEdited() {
  if (filling_) return;
  const int order = order_->value();
  const bool continuous = continuous_->isChecked();
  apply(tr("Edit the part's symmetry"), [&](DocumentState& s) {
    s.cell.part.symmetry.discreteOrder = order;
    s.cell.part.symmetry.continuous = continuous;
  }, mergeKey(99));
}

QStringList GraspPage::problems() const {
  QStringList out;
  if (doc_.cell().part.graspPoints.empty())
    out << tr("Add at least one grasp point: click on the part in the 3D view.");
  if (!error_->isHidden()) out << error_->text();
  return out;
}

}  // namespace pdk::wizard
