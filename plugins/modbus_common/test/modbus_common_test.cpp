// The shared Modbus TCP link against the PLC emulator on loopback: reads and writes, the typed
// errors for a device that is not there, an address the PLC refuses and a cut link, and the
// fixed-point joint values.

#include <gtest/gtest.h>

#include <cmath>

#include "plugins/modbus_common/fixed_point.hpp"
#include "plugins/modbus_common/modbus_link.hpp"
#include "tests/devices/loopback_port.hpp"
#include "tests/devices/plc_emulator_process.hpp"

using namespace pdk;
using namespace pdk::plugins::modbus;
using pdk::test_devices::PlcEmulator;

namespace {

LinkSettings at(int port) {
  LinkSettings s;
  s.device = "TestDevice";
  s.port = port;
  return s;
}

}  // namespace

TEST(FixedPoint, RoundTripsInBothWordOrdersWithinHalfACount) {
  const std::vector<double> q = {0.5, -1.0, 3.14159265, -2147.0, 0.0};
  for (const auto order : {WordOrder::HighFirst, WordOrder::LowFirst}) {
    std::vector<std::uint16_t> registers;
    ASSERT_TRUE(encodeFixed(q, 1e6, order, registers));
    ASSERT_EQ(registers.size(), 2 * q.size());
    const auto back = decodeFixed(registers, 1e6, order);
    ASSERT_EQ(back.size(), q.size());
    for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(back[i], q[i], 0.5e-6);
  }
  std::vector<std::uint16_t> registers;
  ASSERT_TRUE(encodeFixed(std::vector<double>{-1.0}, 1e6, WordOrder::HighFirst, registers));
  EXPECT_EQ(registers[0], 0xFFF0) << "-1000000 is 0xFFF0BDC0, high word first";
  EXPECT_EQ(registers[1], 0xBDC0);
  EXPECT_FALSE(encodeFixed(std::vector<double>{3000.0}, 1e6, WordOrder::HighFirst, registers))
      << "3e9 counts do not fit in 32 bits";
  EXPECT_FALSE(encodeFixed(std::vector<double>{NAN}, 1e6, WordOrder::HighFirst, registers));
}

TEST(ModbusLink, NoDeviceIsNotFoundNamingTheAddress) {
  ModbusLink link(at(test_devices::unusedLoopbackPort()));
  auto opened = link.open();
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, ErrorCode::NotFound) << opened.error().describe();
  EXPECT_NE(opened.error().message.find("TestDevice at 127.0.0.1:"), std::string::npos)
      << opened.error().message;
  EXPECT_FALSE(link.isOpen());
  auto read = link.readInputs(0, 1, "map.busy");
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, ErrorCode::NotConnected);
}

TEST(ModbusLink, StopRequestedBeforeConnectIsAborted) {
  std::stop_source stop;
  stop.request_stop();
  ModbusLink link(at(1));
  auto opened = link.open(stop.get_token());
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error().code, ErrorCode::Aborted);
}

class ModbusLinkOnEmulator : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string problem;
    emulator_ = PlcEmulator::start({{0.5, -1.0}}, problem);
    ASSERT_TRUE(emulator_) << problem;
    link_ = std::make_unique<ModbusLink>(at(emulator_->port()));
    ASSERT_TRUE(link_->open());
  }
  std::unique_ptr<PlcEmulator> emulator_;
  std::unique_ptr<ModbusLink> link_;
};

TEST_F(ModbusLinkOnEmulator, ReadsAndWritesTheProcessImage) {
  auto joints = link_->readInputRegisters(10, 4, "map.actual_joints");
  ASSERT_TRUE(joints) << joints.error().describe();
  const auto q = decodeFixed(*joints, 1e6, WordOrder::HighFirst);
  EXPECT_NEAR(q[0], 0.5, 1e-6);
  EXPECT_NEAR(q[1], -1.0, 1e-6);
  ASSERT_TRUE(link_->writeCoil(8, true, "outputs.bin_vibrator"));
  auto coil = link_->readCoils(8, 1, "outputs.bin_vibrator");
  ASSERT_TRUE(coil);
  EXPECT_TRUE(coil->front());
  const std::uint16_t override[] = {40};
  ASSERT_TRUE(link_->writeRegisters(2, override, "map.override"));
  auto back = link_->readHoldingRegisters(2, 1, "map.override");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->front(), 40);
}

TEST_F(ModbusLinkOnEmulator, AnAddressThePlcRefusesNamesTheMapEntry) {
  auto read = link_->readInputs(5000, 1, "map.busy");
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, ErrorCode::InvalidParameter) << read.error().describe();
  EXPECT_NE(read.error().message.find("map.busy"), std::string::npos) << read.error().message;
  EXPECT_TRUE(link_->readInputs(0, 1, "map.busy")) << "a refused request leaves the link usable";
}

TEST_F(ModbusLinkOnEmulator, ACutLinkIsNotConnectedAndReconnectsWhenItIsBack) {
  ASSERT_TRUE(emulator_->setRig(pdk::test_devices::kRigCutLinkMs, 1500));
  // The cut takes effect within a PLC scan; requests then fail with a typed error.
  Result<std::vector<bool>> read;
  for (int i = 0; i < 100; ++i) {
    read = link_->readInputs(0, 1, "map.busy");
    if (!read) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(read) << "the link was not cut";
  EXPECT_EQ(read.error().code, ErrorCode::NotConnected) << read.error().describe();
  EXPECT_NE(read.error().message.find("TestDevice at 127.0.0.1"), std::string::npos);
  bool back = false;
  for (int i = 0; i < 100 && !back; ++i) {
    back = link_->readInputs(0, 1, "map.busy").has_value();
    if (!back) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(back) << "the link reconnects once the PLC listens again";
}
