#include "plugins/modbus_common/modbus_link.hpp"

#include <modbus.h>

#include <cerrno>
#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::plugins::modbus {

namespace {

void setTimeout(modbus_t* context, double seconds) {
  const double whole = std::floor(seconds);
  modbus_set_response_timeout(context, static_cast<std::uint32_t>(whole),
                              static_cast<std::uint32_t>((seconds - whole) * 1e6));
}

bool isModbusException(int err) { return err > MODBUS_ENOBASE && err < MODBUS_ENOBASE + 20; }

}  // namespace

ModbusLink::ModbusLink(LinkSettings settings) : settings_(std::move(settings)) {}

ModbusLink::~ModbusLink() { close(); }

std::string ModbusLink::where() const {
  return formatText("%s at %s:%d (unit %d)", settings_.device.c_str(), settings_.host.c_str(),
                    settings_.port, settings_.unitId);
}

bool ModbusLink::isOpen() const {
  std::lock_guard lock(mutex_);
  return wanted_;
}

Status ModbusLink::open(std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, where() + ": connect cancelled");
  std::lock_guard lock(mutex_);
  closeLocked();
  wanted_ = true;
  auto status = connectLocked();
  if (!status) wanted_ = false;
  return status;
}

void ModbusLink::close() {
  std::lock_guard lock(mutex_);
  wanted_ = false;
  closeLocked();
}

void ModbusLink::closeLocked() {
  if (!context_) return;
  modbus_close(context_);
  modbus_free(context_);
  context_ = nullptr;
}

Status ModbusLink::connectLocked() {
  const std::string port = std::to_string(settings_.port);
  context_ = modbus_new_tcp_pi(settings_.host.c_str(), port.c_str());
  if (!context_)
    return fail(ErrorCode::InvalidParameter,
                where() + ": cannot use this address (" + modbus_strerror(errno) +
                    "); check the parameters host and port");
  modbus_set_slave(context_, settings_.unitId);
  // libmodbus bounds its TCP connect by the response time-out.
  setTimeout(context_, settings_.connectTimeout);
  if (modbus_connect(context_) != 0) {
    const int err = errno;
    closeLocked();
    const std::string why = err == ECONNREFUSED ? "nothing listens there (connection refused)"
                            : err == ETIMEDOUT || err == EINPROGRESS
                                ? formatText("no answer within %.0f ms",
                                             settings_.connectTimeout * 1e3)
                                : std::string(modbus_strerror(err));
    return fail(ErrorCode::NotFound,
                "no Modbus TCP device found: " + where() + ": " + why +
                    "; check that the PLC is powered and on the network and that the parameters "
                    "host and port name it");
  }
  setTimeout(context_, settings_.responseTimeout);
  return {};
}

Error ModbusLink::requestError(int err, std::string_view operation, int address,
                               std::string_view what) {
  const std::string request =
      formatText("%.*s %d (%.*s)", static_cast<int>(operation.size()), operation.data(), address,
                 static_cast<int>(what.size()), what.data());
  if (isModbusException(err))
    return Error{ErrorCode::InvalidParameter,
                 where() + " refused " + request + ": " + modbus_strerror(err) +
                     "; the register map does not fit the PLC program, set '" + std::string(what) +
                     "' to the address the program uses"};
  // The stream may hold a late answer now: start over with a fresh connection next time.
  closeLocked();
  if (err == ETIMEDOUT)
    return Error{ErrorCode::Timeout,
                 formatText("%s did not answer %s within %.0f ms; the link counts as lost, check "
                            "the network and the PLC",
                            where().c_str(), request.c_str(), settings_.responseTimeout * 1e3)};
  return Error{ErrorCode::NotConnected, "link to " + where() + " lost during " + request + " (" +
                                            modbus_strerror(err) +
                                            "); check the network cable and the PLC"};
}

template <class Request>
Status ModbusLink::run(std::string_view operation, int address, std::string_view what,
                       Request&& request) {
  std::lock_guard lock(mutex_);
  if (!wanted_) return fail(ErrorCode::NotConnected, where() + " is not connected");
  if (!context_) {
    if (auto reconnected = connectLocked(); !reconnected)
      return fail(ErrorCode::NotConnected,
                  "link to " + where() + " is lost and reconnecting failed: " +
                      reconnected.error().message);
  }
  if (request(context_) < 0) return std::unexpected(requestError(errno, operation, address, what));
  return {};
}

Result<std::vector<bool>> ModbusLink::readCoils(int address, int count, std::string_view what) {
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(count));
  auto status = run("reading coil", address, what, [&](modbus_t* c) {
    return modbus_read_bits(c, address, count, bits.data());
  });
  if (!status) return std::unexpected(status.error());
  return std::vector<bool>(bits.begin(), bits.end());
}

Result<std::vector<bool>> ModbusLink::readInputs(int address, int count, std::string_view what) {
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(count));
  auto status = run("reading discrete input", address, what, [&](modbus_t* c) {
    return modbus_read_input_bits(c, address, count, bits.data());
  });
  if (!status) return std::unexpected(status.error());
  return std::vector<bool>(bits.begin(), bits.end());
}

Result<std::vector<std::uint16_t>> ModbusLink::readHoldingRegisters(int address, int count,
                                                                    std::string_view what) {
  std::vector<std::uint16_t> values(static_cast<std::size_t>(count));
  auto status = run("reading holding register", address, what, [&](modbus_t* c) {
    return modbus_read_registers(c, address, count, values.data());
  });
  if (!status) return std::unexpected(status.error());
  return values;
}

Result<std::vector<std::uint16_t>> ModbusLink::readInputRegisters(int address, int count,
                                                                  std::string_view what) {
  std::vector<std::uint16_t> values(static_cast<std::size_t>(count));
  auto status = run("reading input register", address, what, [&](modbus_t* c) {
    return modbus_read_input_registers(c, address, count, values.data());
  });
  if (!status) return std::unexpected(status.error());
  return values;
}

Status ModbusLink::writeCoil(int address, bool on, std::string_view what) {
  return run("writing coil", address, what,
             [&](modbus_t* c) { return modbus_write_bit(c, address, on ? 1 : 0); });
}

Status ModbusLink::writeRegisters(int address, std::span<const std::uint16_t> values,
                                  std::string_view what) {
  return run("writing holding register", address, what, [&](modbus_t* c) {
    return modbus_write_registers(c, address, static_cast<int>(values.size()), values.data());
  });
}

}  // namespace pdk::plugins::modbus
