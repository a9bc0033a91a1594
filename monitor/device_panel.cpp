#include "monitor/device_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace pdk::monitor {
namespace {

using pipeline::DeviceLink;

QString serviceTitle(const QString& key) {
  if (key == "robot_control") return DevicePanel::tr("Robot");
  if (key == "gripper_control") return DevicePanel::tr("Gripper");
  if (key == "capture3d") return DevicePanel::tr("3D camera");
  if (key == "capture2d") return DevicePanel::tr("2D camera");
  return key;
}

const char* colourOf(DeviceLink link) {
  switch (link) {
    case DeviceLink::Connected: return "#1b7a2e";
    case DeviceLink::Connecting: return "#9a6700";
    case DeviceLink::Lost: return "#b00020";
    case DeviceLink::NotConnected: return "#555555";
  }
  return "#555555";
}

}  // namespace

DevicePanel::DevicePanel(QWidget* parent) : QFrame(parent) {
  setObjectName("devicePanel");
  setFrameShape(QFrame::StyledPanel);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(8, 4, 8, 4);
  auto* row = new QWidget(this);
  rowsLayout_ = new QHBoxLayout(row);
  rowsLayout_->setContentsMargins(0, 0, 0, 0);
  rowsLayout_->setSpacing(24);
  auto* title = new QLabel(tr("<b>Devices</b>"), row);
  rowsLayout_->addWidget(title);
  rowsLayout_->addStretch(1);
  column->addWidget(row);
  lost_ = new QLabel(this);
  lost_->setObjectName("deviceLost");
  lost_->setWordWrap(true);
  lost_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  lost_->setStyleSheet("color: #b00020; font-weight: bold;");
  lost_->hide();
  column->addWidget(lost_);
  hide();  // shown once the pipeline has a device
}

QString DevicePanel::linkWord(DeviceLink link) {
  switch (link) {
    case DeviceLink::Connected: return tr("connected");
    case DeviceLink::Connecting: return tr("connecting");
    case DeviceLink::Lost: return tr("lost");
    case DeviceLink::NotConnected: return tr("not connected");
  }
  return {};
}

void DevicePanel::onEvent(const pipeline::Event& e) {
  if (e.type != pipeline::EventType::DeviceState) return;
  const QString service = QString::fromStdString(e.device);
  Row& row = rows_[service];
  if (!row.label) {
    row.label = new QLabel(this);
    row.label->setObjectName("device_" + service);
    rowsLayout_->insertWidget(rowsLayout_->count() - 1, row.label);
  }
  row.link = e.link;
  row.name = QString::fromStdString(e.deviceName);
  row.message = QString::fromStdString(e.message);
  showRow(service, row);
  updateLost();
  show();
}

void DevicePanel::showRow(const QString& service, Row& row) {
  row.label->setText(QStringLiteral("<span style='color:%1'>&#9679;</span> %2: %3 &ndash; <b style='color:%1'>%4</b>")
                         .arg(colourOf(row.link), serviceTitle(service).toHtmlEscaped(),
                              row.name.toHtmlEscaped(), linkWord(row.link)));
  row.label->setToolTip(row.message);
}

void DevicePanel::updateLost() {
  QStringList lines;
  for (const auto& [service, row] : rows_)
    if (row.link == DeviceLink::Lost) lines << row.message;
  lost_->setText(lines.join("\n"));
  lost_->setVisible(!lines.isEmpty());
}

void DevicePanel::clear() {
  for (auto& [service, row] : rows_) delete row.label;
  rows_.clear();
  updateLost();
  hide();
}

QString DevicePanel::stateText(const QString& service) const {
  const auto it = rows_.find(service);
  return it == rows_.end() ? QString() : linkWord(it->second.link);
}

QString DevicePanel::lineText(const QString& service) const {
  const auto it = rows_.find(service);
  if (it == rows_.end()) return {};
  return QStringLiteral("%1: %2 - %3")
      .arg(serviceTitle(service), it->second.name, linkWord(it->second.link));
}

QString DevicePanel::lostText() const { return lost_->text(); }

}  // namespace pdk::monitor
