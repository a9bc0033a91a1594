#pragma once
// ModbusLink: one Modbus TCP connection to a PLC or bus coupler through libmodbus.
//
// Every request is bounded by the response time-out and the connect by the connect time-out, so
// no call blocks past them. Failures are typed errors that name the device, its address and the
// parameter the address came from: NotFound when nothing answers at connect, Timeout when a
// request gets no answer, NotConnected when the link broke, InvalidParameter when the device
// refuses an address or function (the register map does not fit its program). After a broken
// link the next request reconnects once. Thread-safe: requests from several threads (a motion
// and a halt) are serialised.

#include <cstdint>
#include <mutex>
#include <span>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.hpp"
#include "plugins/modbus_common/link_settings.hpp"

typedef struct _modbus modbus_t;

namespace pdk::plugins::modbus {

class ModbusLink {
 public:
  explicit ModbusLink(LinkSettings settings = {});
  ~ModbusLink();
  ModbusLink(const ModbusLink&) = delete;
  ModbusLink& operator=(const ModbusLink&) = delete;

  /// Connects (closing an open connection first). Aborted when `stop` is already requested.
  Status open(std::stop_token stop = {});
  /// Closes the connection; later requests fail with NotConnected until open(). Idempotent.
  void close();
  /// Whether open() succeeded and close() was not called since (the link may have broken).
  bool isOpen() const;
  /// "PlcRobotControl at 127.0.0.1:502 (unit 1)": how messages name the device.
  std::string where() const;
  const LinkSettings& settings() const { return settings_; }

  // `what` names the map entry an address came from ("map.busy"), for the error message.
  Result<std::vector<bool>> readCoils(int address, int count, std::string_view what);
  Result<std::vector<bool>> readInputs(int address, int count, std::string_view what);
  Result<std::vector<std::uint16_t>> readHoldingRegisters(int address, int count,
                                                          std::string_view what);
  Result<std::vector<std::uint16_t>> readInputRegisters(int address, int count,
                                                        std::string_view what);
  Status writeCoil(int address, bool on, std::string_view what);
  Status writeRegisters(int address, std::span<const std::uint16_t> values, std::string_view what);

 private:
  /// Runs one request, reconnecting first when the link broke; `request` returns libmodbus's
  /// result (-1 on failure, errno set).
  template <class Request>
  Status run(std::string_view operation, int address, std::string_view what, Request&& request);
  Status connectLocked();
  void closeLocked();
  Error requestError(int err, std::string_view operation, int address, std::string_view what);

  LinkSettings settings_;
  mutable std::mutex mutex_;
  modbus_t* context_ = nullptr;
  bool wanted_ = false;  ///< open() was called and close() not since
};

}  // namespace pdk::plugins::modbus
