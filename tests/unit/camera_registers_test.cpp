// The vision module's camera's register file (host/vision/camera_registers.hpp)
// as a TWI device, and the host backend's transfers on it
// (mcu::host::twi_transfer): SCCB's sub-address and counting up, the
// read-only ID, the soft reset, registers past the file, an absent camera
// and a held clock, and brightness acting on the stream.
#include <gtest/gtest.h>

#include <vector>

#include "host/vision/camera_registers.hpp"
#include "mcu/host/twi_slave.hpp"

namespace {

using host::vision::CameraRegisters;
using Write = CameraRegisters::Write;

constexpr uint8_t kWrite = CameraRegisters::kAddress << 1, kRead = kWrite | 1;

uint8_t transfer(CameraRegisters* camera, uint8_t address_byte, std::vector<uint8_t>& bytes) {
  return mcu::host::twi_transfer(camera, address_byte, bytes.data(), static_cast<uint8_t>(bytes.size()));
}

TEST(CameraRegisters, StartsAtItsResetValues) {
  CameraRegisters camera;
  EXPECT_EQ(camera.reg(CameraRegisters::kComA), 0x24);  // YCrCb, AGC and AWB
  EXPECT_EQ(camera.reg(CameraRegisters::kComC), 0x04);  // CIF
  EXPECT_EQ(camera.reg(CameraRegisters::kClock), 0x00);
  EXPECT_EQ(camera.reg(CameraRegisters::kHrefStart), 0x38);
  EXPECT_EQ(camera.reg(CameraRegisters::kVsyncEnd), 0x96);
  EXPECT_EQ(camera.reg(CameraRegisters::kBrightness), 0x80);
  EXPECT_EQ(camera.reg(CameraRegisters::kManufacturerHigh), 0x7F);
  EXPECT_EQ(camera.reg(CameraRegisters::kManufacturerLow), 0xA2);
  EXPECT_TRUE(camera.writes().empty());
}

TEST(CameraRegisters, WritesFromTheSubAddressOnAndReadsFromTheLastOne) {
  CameraRegisters camera;
  std::vector<uint8_t> write = {0x06, 0xC0, 0x11};  // BRT, then 0x07
  ASSERT_EQ(transfer(&camera, kWrite, write), 0);
  EXPECT_EQ(camera.reg(0x06), 0xC0);
  EXPECT_EQ(camera.reg(0x07), 0x11);
  EXPECT_EQ(camera.writes(), (std::vector<Write>{{0x06, 0xC0}, {0x07, 0x11}}));
  std::vector<uint8_t> address = {0x1C}, id(2, 0);
  ASSERT_EQ(transfer(&camera, kWrite, address), 0);
  ASSERT_EQ(transfer(&camera, kRead, id), 0);
  EXPECT_EQ(id, (std::vector<uint8_t>{0x7F, 0xA2}));
  EXPECT_EQ(camera.reads(), 2u);
  EXPECT_EQ(camera.writes().size(), 2u) << "a sub-address alone writes nothing";
}

TEST(CameraRegisters, KeepsItsIdAndIgnoresRegistersPastTheFile) {
  CameraRegisters camera;
  std::vector<uint8_t> id = {0x1C, 0x00, 0x00}, past = {0x50, 0x12};
  ASSERT_EQ(transfer(&camera, kWrite, id), 0);
  ASSERT_EQ(transfer(&camera, kWrite, past), 0);
  EXPECT_EQ(camera.reg(0x1C), 0x7F);
  EXPECT_EQ(camera.reg(0x1D), 0xA2);
  std::vector<uint8_t> address = {0x50}, value = {0xEE};
  ASSERT_EQ(transfer(&camera, kWrite, address), 0);
  ASSERT_EQ(transfer(&camera, kRead, value), 0);
  EXPECT_EQ(value[0], 0x00);
}

TEST(CameraRegisters, SoftResetPutsEveryRegisterBack) {
  CameraRegisters camera;
  std::vector<uint8_t> set = {0x11, 0x01, 0x24, 0x21, 0x24}, reset = {0x12, 0x80};
  ASSERT_EQ(transfer(&camera, kWrite, set), 0);
  EXPECT_EQ(camera.reg(CameraRegisters::kComC), 0x24);
  ASSERT_EQ(transfer(&camera, kWrite, reset), 0);
  for (int a = 0; a < CameraRegisters::kRegisterCount; ++a)
    EXPECT_EQ(camera.reg(static_cast<uint8_t>(a)), CameraRegisters::reset_value(static_cast<uint8_t>(a))) << a;
}

TEST(CameraRegisters, AnAbsentCameraOrAnotherAddressIsNotAcknowledged) {
  CameraRegisters camera;
  std::vector<uint8_t> write = {0x06, 0x10};
  EXPECT_EQ(transfer(&camera, 0x42, write), 1) << "the OV7620's address";
  EXPECT_EQ(transfer(nullptr, kWrite, write), 1) << "nobody on the bus";
  camera.set_present(false);
  EXPECT_EQ(transfer(&camera, kWrite, write), 1);
  EXPECT_EQ(camera.reg(0x06), 0x80);
  camera.set_present(true);
  camera.set_holds_clock_low(true);
  EXPECT_EQ(transfer(&camera, kWrite, write), 2) << "SCL held low: a timeout";
  EXPECT_EQ(camera.reg(0x06), 0x80);
  EXPECT_TRUE(camera.writes().empty());
}

TEST(CameraRegisters, BrightnessOffsetsTheYNibblesOnly) {
  CameraRegisters camera;
  std::vector<uint8_t> stream = {1, 2, 3, 14, 5, 0, 7, 9};  // Cb Y Cr Y Cb Y Cr Y
  std::vector<uint8_t> same = stream;
  camera.apply(same);
  EXPECT_EQ(same, stream) << "0x80: no offset";
  camera.set_reg(CameraRegisters::kBrightness, 0xC0);  // +4
  std::vector<uint8_t> brighter = stream;
  camera.apply(brighter);
  EXPECT_EQ(brighter, (std::vector<uint8_t>{1, 6, 3, 15, 5, 4, 7, 13}));
  camera.set_reg(CameraRegisters::kBrightness, 0x00);  // -8
  std::vector<uint8_t> darker = stream;
  camera.apply(darker);
  EXPECT_EQ(darker, (std::vector<uint8_t>{1, 0, 3, 6, 5, 0, 7, 1}));
}

}  // namespace
