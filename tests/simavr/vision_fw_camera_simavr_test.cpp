// The real vision_fw image in simavr with its camera on the pins and the
// camera's register file on the TWI (host/simavr/twi_part.hpp over
// simavr's TWI master, host/vision/camera_registers.hpp): the image's own
// TWI driver (mcu/avr/twi.cpp) sends the start-up table at reset, writes
// and reads a register on a bus command between frames (brightness seen
// in the regions, equal to the host build's), and a camera that does not
// acknowledge or holds SCL low gives camera_status's error while the
// module keeps answering PING and running frames.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/simavr/twi_part.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/camera_registers.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "support/camera_startup.hpp"
#include "support/region_keys.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"

namespace {

using host::vision::CameraRegisters;
using mcu::host::kMs;
namespace reg = vision_fw::reg;

class SimavrVisionCamera : public ::testing::Test {
 protected:
  static constexpr uint8_t kId = 200;

  SimavrVisionCamera()
      : bus(scheduler), master_port(scheduler, bus), master(master_port), frame(host::vision::busy_field_frame(1)) {
    chip = std::make_unique<host::simavr::AvrChip>(scheduler, host::vision::vision_fw_elf(), "vision");
    host::simavr::CameraTiming timing;
    timing.line_cycles = 16000;  // as the bus tests: room for the master's packets
    camera_pins = std::make_unique<host::simavr::CameraPart>(*chip, timing);
    camera_pins->set_frame(frame.stream);
    camera_pins->set_frame_filter([this](std::vector<uint8_t>& stream) { camera.apply(stream); });
    twi = std::make_unique<host::simavr::TwiPart>(*chip, camera);
    chip->attach(bus);
  }
  void power_on() {
    chip->power_on();
    master.timeout_us = 2000;
    master.retries = 80;
    run_for(5 * kMs);
  }
  void SetUp() override { power_on(); }
  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }
  uint8_t read_byte(uint8_t address) {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(kId, address, 1, &v), dxl::Result::kOk) << "address " << int(address);
    return v;
  }
  bool write(uint8_t address, std::vector<uint8_t> bytes, uint8_t error = 0) {
    if (master.write(kId, address, bytes.data(), static_cast<uint8_t>(bytes.size())) != dxl::Result::kOk) return false;
    return master.last_error() == error;
  }
  // camera_status once the request no longer waits (it runs at a frame's end).
  uint8_t settled_status() {
    uint8_t s = read_byte(reg::camera_status);
    for (int i = 0; i < 100 && (s & 0x7F) >= vision_fw::kCameraReadWaiting && (s & 0x7F) <= vision_fw::kCameraWriteWaiting; ++i) {
      run_for(5 * kMs);
      s = read_byte(reg::camera_status);
    }
    return s;
  }
  void wait_frames(int n, mcu::host::Time step = 5 * kMs) {
    for (int i = 0; i < n; ++i) {
      uint8_t before = read_byte(reg::frame_counter);
      while (read_byte(reg::frame_counter) == before) run_for(step);
    }
  }
  // One frame's regions, read in the blanking after a frame's end (13 ms
  // from the last line to the next VSYNC's end: polled every millisecond).
  std::vector<vision_fw::RegionResult> bus_regions() {
    for (int attempt = 0; attempt < 5; ++attempt) {
      wait_frames(1, kMs);
      host::vision::BusRegions got = host::vision::read_bus_regions(master, kId);
      if (got.result == dxl::Result::kOk && !got.torn) return region_keys::sorted(got.regions);
    }
    ADD_FAILURE() << "no whole frame's regions";
    return {};
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster master_port;
  host::Master master;
  host::world::CameraFrame frame;
  CameraRegisters camera;
  std::unique_ptr<host::simavr::AvrChip> chip;
  std::unique_ptr<host::simavr::CameraPart> camera_pins;
  std::unique_ptr<host::simavr::TwiPart> twi;
};

TEST_F(SimavrVisionCamera, SendsTheStartUpTableAtResetThenReadsCameraRegister) {
  EXPECT_EQ(camera.writes(), test::expected_camera_startup());
  EXPECT_EQ(camera.reg(CameraRegisters::kComB), 0x21);
  EXPECT_EQ(camera.reg(CameraRegisters::kComC), 0x24);
  EXPECT_EQ(camera.reg(CameraRegisters::kClock), 0x01);
  EXPECT_EQ(camera.reg(CameraRegisters::kVsyncEnd), 0x86);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_value), 0x80) << "brightness, read at the first frame's end";
  EXPECT_EQ(camera.reads(), 1u);
  EXPECT_GT(twi->messages(), 9u * 4) << "START, sub-address, value, STOP a register";
}

TEST_F(SimavrVisionCamera, WritesAndReadsACameraRegisterOnCommand) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.clear_log();
  twi->clear_message_cycles();
  ASSERT_TRUE(write(reg::camera_register, {CameraRegisters::kSaturation, 0x55}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.writes(), (std::vector<CameraRegisters::Write>{{CameraRegisters::kSaturation, 0x55}}));
  EXPECT_EQ(read_byte(reg::camera_value), 0x55) << "read back";
  camera.set_reg(CameraRegisters::kExposure, 0x3A);  // the camera's auto exposure moved it
  ASSERT_TRUE(write(reg::camera_register, {CameraRegisters::kExposure}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_value), 0x3A);
  EXPECT_EQ(read_byte(reg::late_lines), 0) << "the transfers ran between frames";
  // Every byte of them in the vertical blanking: after the frame's last
  // line was read (its HREF low), before the next frame's first line
  // (never inside READ Line, nor between two lines of a frame).
  const host::simavr::CameraTiming& t = camera_pins->timing();
  const uint64_t last_line_read = (t.first_active_line + 119) * t.line_cycles + 320 * t.cycles_per_byte;
  const uint64_t first_line = t.first_active_line * t.line_cycles;
  ASSERT_GE(twi->message_cycles().size(), 2u * 4 + 4);
  for (uint64_t cycle : twi->message_cycles()) {
    uint64_t in_frame = cycle % t.frame_cycles();
    EXPECT_TRUE(in_frame >= last_line_read || in_frame < first_line) << "a TWI message at cycle " << in_frame << " of a frame";
  }
  // Past the camera's file: refused, nothing changed.
  camera.clear_log();
  ASSERT_TRUE(write(reg::camera_register, {vision_fw::kCameraLastRegister + 1, 0x12}, dxl::kRangeError));
  run_for(20 * kMs);
  EXPECT_EQ(read_byte(reg::camera_register), CameraRegisters::kExposure);
  EXPECT_EQ(read_byte(reg::camera_status), vision_fw::kCameraDone);
  EXPECT_TRUE(camera.writes().empty());
  EXPECT_EQ(camera.reads(), 0u);
}

TEST_F(SimavrVisionCamera, BrightnessOnCommandGivesTheHostBuildsRegionsOfTheBrighterStream) {
  auto dark = host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4);
  EXPECT_EQ(region_keys::keys(bus_regions()), region_keys::keys(region_keys::sorted(dark)));
  ASSERT_TRUE(write(reg::camera_register, {CameraRegisters::kBrightness, 0xB0}));  // Y + 3
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  std::vector<uint8_t> brighter = frame.stream;
  camera.apply(brighter);
  auto expected = region_keys::sorted(host::vision::stream_regions(brighter, vision_fw::kDefaultLut, 4));
  ASSERT_NE(region_keys::keys(expected), region_keys::keys(region_keys::sorted(dark)));
  wait_frames(1);  // the frame under way at the request had the old stream
  EXPECT_EQ(region_keys::keys(bus_regions()), region_keys::keys(expected));
}

TEST_F(SimavrVisionCamera, ACameraThatDoesNotAnswerIsReportedAndFramesGoOn) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.set_present(false);
  ASSERT_TRUE(write(reg::camera_value, {0x40}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraNoAnswer);
  EXPECT_EQ(camera.reg(CameraRegisters::kBrightness), 0x80);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  uint8_t frames = read_byte(reg::frame_counter);
  wait_frames(2);
  EXPECT_NE(read_byte(reg::frame_counter), frames);
  EXPECT_GE(read_byte(reg::result_count), 10);
  camera.set_present(true);
  ASSERT_TRUE(write(reg::camera_value, {0x40}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.reg(CameraRegisters::kBrightness), 0x40);
}

TEST_F(SimavrVisionCamera, ABusHeldLowTimesOutAndFramesGoOn) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.set_holds_clock_low(true);
  ASSERT_TRUE(write(reg::camera_register, {CameraRegisters::kGain}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraBusStuck);
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  wait_frames(2);
  EXPECT_GE(read_byte(reg::result_count), 10);
  EXPECT_EQ(read_byte(reg::late_lines), 0);
  // Let go: the TWI, reset after the timeout, works again.
  camera.set_holds_clock_low(false);
  ASSERT_TRUE(write(reg::camera_value, {0x66}));
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.reg(CameraRegisters::kGain), 0x66);
  EXPECT_EQ(read_byte(reg::camera_value), 0x66);
  std::printf("vision_fw with camera requests: %d B of stack margin\n", chip->stack_margin());
  EXPECT_GE(chip->stack_margin(), 8);
}

TEST_F(SimavrVisionCamera, NoCameraAtResetStillRunsFrames) {
  chip->power_off();
  camera.set_present(false);
  camera.clear_log();
  power_on();
  EXPECT_EQ(read_byte(reg::camera_status), vision_fw::kCameraNoAnswer);
  EXPECT_TRUE(camera.writes().empty());
  wait_frames(2);
  EXPECT_GE(read_byte(reg::result_count), 10);
  chip->power_off();
  camera.set_present(true);
  camera.set_holds_clock_low(true);
  power_on();
  EXPECT_EQ(read_byte(reg::camera_status), vision_fw::kCameraBusStuck);
  wait_frames(2);
  EXPECT_GE(read_byte(reg::result_count), 10);
}

}  // namespace
