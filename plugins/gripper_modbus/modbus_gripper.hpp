#pragma once
// ModbusGripper: a vacuum or magnet gripper whose valves and sensors sit on a Modbus TCP bus
// coupler or PLC (a Schmalz vacuum generator, an electro-permanent magnet).
//
// Grip: blow-off off, vacuum (or magnet) on, then the grip check: the part present / vacuum ok
// input must come within grip_timeout, else the grip is LostPart and the tool is switched off
// again. Release: vacuum off, then a blow-off pulse. While a part is carried a monitor thread
// polls the part present input and reports a loss at once (a warning in the log; state() then
// says the part is gone). halt() and a lost link leave every output as it is: a vacuum or magnet
// that holds a part keeps holding it. The I/O map is a parameter (tool_map.hpp, docs/devices.md).

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "engine/params/schema.hpp"
#include "engine/services/gripper_control.hpp"
#include "plugins/gripper_modbus/tool_map.hpp"
#include "plugins/modbus_common/modbus_link.hpp"

namespace pdk::plugins {

class ModbusGripper : public GripperControl {
 public:
  static params::Schema schema();
  ~ModbusGripper() override;
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Status connect(std::stop_token stop) override;
  void disconnect() override;

  Result<ToolResult> command(const ToolCommand& command, std::stop_token stop) override;
  Result<ToolState> state() override;
  void halt() override;

 private:
  struct Inputs {
    bool partPresent = false;
    bool supplyOk = true;
    double vacuumKpa = 0;
  };
  Result<Inputs> readInputs();
  Result<ToolResult> grip(const std::stop_token& stop);
  Result<ToolResult> release(const std::stop_token& stop);
  /// Writes the on coil (and the off coil of a bistable valve).
  Status switchTool(bool on);
  Status checkSupply(const Inputs& inputs) const;
  /// Waits `seconds`; false when halted or stopped meanwhile.
  bool pause(double seconds, const std::stop_token& stop);
  /// Body of the monitor thread: reports a part lost while carrying.
  void watchCarriedPart(std::stop_token stop);
  /// Records a loss noticed by the monitor or by state(), logging it once.
  void noteLoss(const Inputs& inputs);
  ToolState toolState(const Inputs& inputs) const;
  bool isConnected() const;
  std::string toolName() const { return magnet_ ? "magnet gripper" : "vacuum gripper"; }

  modbus::LinkSettings linkSettings_;
  std::unique_ptr<modbus::ModbusLink> link_;
  ToolMap map_;
  bool magnet_ = false;
  double gripTimeout_ = 1.0;
  double blowOffTime_ = 0.2;
  double pollPeriod_ = 0.01;
  double monitorPeriod_ = 0.02;
  std::function<void(LogLevel, const std::string&)> log_;

  mutable std::mutex mutex_;  // guards the flags below
  bool connected_ = false;
  bool onCommanded_ = false;  ///< what PickingDK last wrote to the on coil
  bool carrying_ = false;     ///< a grip succeeded and no release followed
  std::atomic<bool> halted_{false};
  std::mutex waitMutex_;
  std::condition_variable wake_;
  std::jthread monitor_;
};

}  // namespace pdk::plugins
