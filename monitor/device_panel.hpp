#pragma once
// The monitor's device strip: for each service of the running pipeline that talks to hardware,
// its name, address and link state (connected, connecting, lost, not connected) from the
// runner's DeviceState events, and for a lost link what happened and what to do, in plain words.

#include <map>

#include <QFrame>

#include "engine/pipeline/events.hpp"

class QHBoxLayout;
class QLabel;

namespace pdk::monitor {

class DevicePanel : public QFrame {
  Q_OBJECT

 public:
  explicit DevicePanel(QWidget* parent = nullptr);

  /// Takes DeviceState events; others are ignored.
  void onEvent(const pipeline::Event& event);
  /// Forgets every device (another archive is opened).
  void clear();

  /// The state word of a device by service key ("robot_control"): "connected", "connecting",
  /// "lost", "not connected"; empty for a service that is no device.
  QString stateText(const QString& service) const;
  /// A device's line as shown: "Robot control: SocketRobotControl at 127.0.0.1:30010 - connected".
  QString lineText(const QString& service) const;
  /// What the panel says about lost links (empty while none is lost).
  QString lostText() const;

  /// Translated state word of a link.
  static QString linkWord(pipeline::DeviceLink link);

 private:
  struct Row {
    QLabel* label = nullptr;
    pipeline::DeviceLink link = pipeline::DeviceLink::NotConnected;
    QString name;
    QString message;
  };
  void showRow(const QString& service, Row& row);
  void updateLost();

  QHBoxLayout* rowsLayout_ = nullptr;
  QLabel* lost_ = nullptr;
  std::map<QString, Row> rows_;
};

}  // namespace pdk::monitor
