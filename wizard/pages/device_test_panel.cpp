#include "wizard/pages/device_test_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "engine/params/schema.hpp"
#include "engine/plugin/device_info.hpp"

namespace pdk::wizard {
namespace {

/// The longest a test may take: the device's connect time-out (in its schema's unit, ms or s)
/// plus 5 s to open the link and read the state; 5 s without one.
int limitMs(const plugin::Implementation* impl, const nlohmann::json& params) {
  double connectMs = 0;
  const auto it = params.find("connect_timeout");
  if (impl && it != params.end() && it->is_number()) {
    for (const auto& d : impl->schema)
      if (d.key == "connect_timeout") connectMs = it->get<double>() * (d.unit == "s" ? 1000.0 : 1.0);
  }
  return static_cast<int>(connectMs + 5000.0);
}

}  // namespace

DeviceTestPanel::DeviceTestPanel(const plugin::Registry& registry, std::function<Request()> request,
                                 QWidget* parent)
    : QWidget(parent), registry_(registry), request_(std::move(request)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  button_ = new QPushButton(tr("Test connection"));
  button_->setObjectName("test_connection");
  button_->setToolTip(tr("Connects to the device with the parameters above, reads its state and "
                         "disconnects again."));
  result_ = new QLabel;
  result_->setObjectName("test_connection_result");
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(button_, 0, Qt::AlignTop);
  layout->addWidget(result_, 1);
  limit_ = new QTimer(this);
  limit_->setSingleShot(true);
  connect(button_, &QPushButton::clicked, this, &DeviceTestPanel::start);
  connect(&watcher_, &QFutureWatcher<DeviceCheck>::finished, this, [this] {
    if (!running_) return;  // past the time limit: already answered
    limit_->stop();
    const DeviceCheck check = watcher_.result();
    show(check.connected, QString::fromStdString(check.text));
  });
  connect(limit_, &QTimer::timeout, this, [this] {
    if (!running_) return;
    if (stop_) stop_->request_stop();
    show(false, tr("Not connected: the device did not answer within %1 s. Check that it is on "
                   "and wired and its address above, then test again.")
                    .arg(limit_->interval() / 1000));
  });
}

DeviceTestPanel::~DeviceTestPanel() {
  if (stop_) stop_->request_stop();
  watcher_.waitForFinished();  // bounded: the devices' time-outs, cut short by the stop
}

void DeviceTestPanel::clear() {
  if (!running_) result_->clear();
}

void DeviceTestPanel::start() {
  if (running_ || watcher_.isRunning()) return;
  auto request = std::make_shared<Request>(request_());
  running_ = true;
  button_->setEnabled(false);
  result_->setStyleSheet("color: #555;");
  const auto* impl = registry_.find(request->service, request->plugin);
  const QString where = impl ? QString::fromStdString(plugin::deviceAddress(*impl, request->params))
                             : QString();
  result_->setText(tr("Connecting to %1 at %2 ...").arg(QString::fromStdString(request->plugin), where));
  stop_ = std::make_shared<std::stop_source>();
  const plugin::Registry* registry = &registry_;
  watcher_.setFuture(QtConcurrent::run([registry, request, stop = stop_] {
    return checkDeviceConnection(*registry, request->service, request->plugin, request->params,
                                 request->cell, request->dataDir, stop->get_token());
  }));
  limit_->start(limitMs(impl, params::withDefaults(impl ? impl->schema : params::Schema{},
                                                    request->params)));
}

void DeviceTestPanel::show(bool connected, const QString& text) {
  running_ = false;
  // The button comes back when the worker is done, so two tests never run at once.
  if (watcher_.isFinished()) button_->setEnabled(true);
  else connect(&watcher_, &QFutureWatcher<DeviceCheck>::finished, button_,
               [this] { button_->setEnabled(true); }, Qt::SingleShotConnection);
  result_->setStyleSheet(connected ? "color: #1b7a2e;" : "color: #b00020;");
  result_->setText(text);
  emit finished(connected, text);
}

}  // namespace pdk::wizard
