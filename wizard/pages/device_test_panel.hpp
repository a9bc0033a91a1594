#pragma once
// The "Test connection" button under a device's form and the line that says how it went. The
// test runs on a thread of Qt's pool, so the wizard never waits for a device.

#include <functional>
#include <memory>
#include <stop_token>

#include <QFutureWatcher>
#include <QWidget>

#include "wizard/device_check.hpp"

class QLabel;
class QPushButton;
class QTimer;

namespace pdk::wizard {

class DeviceTestPanel : public QWidget {
  Q_OBJECT

 public:
  /// What one test needs, taken on the GUI thread when the button is pressed.
  struct Request {
    ServiceType service = ServiceType::RobotControl;
    std::string plugin;
    nlohmann::json params;
    cell::Cell cell;
    std::filesystem::path dataDir;
  };

  DeviceTestPanel(const plugin::Registry& registry, std::function<Request()> request,
                  QWidget* parent = nullptr);
  ~DeviceTestPanel() override;

  QPushButton* button() const { return button_; }
  QLabel* resultLabel() const { return result_; }
  bool running() const { return running_; }
  /// Forgets the last result (another plugin was chosen).
  void clear();

 signals:
  void finished(bool connected, const QString& text);

 private:
  void start();
  void show(bool connected, const QString& text);

  const plugin::Registry& registry_;
  std::function<Request()> request_;
  QPushButton* button_ = nullptr;
  QLabel* result_ = nullptr;
  QTimer* limit_ = nullptr;
  QFutureWatcher<DeviceCheck> watcher_;
  std::shared_ptr<std::stop_source> stop_;
  bool running_ = false;
};

}  // namespace pdk::wizard
