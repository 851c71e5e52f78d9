// The host build of vision_fw with its camera's register file on the TWI
// (host/vision/camera_registers.hpp through mcu::host::Mcu::attach_twi):
// the start-up table sent at power-on, a register written and read over
// the bus (and brightness seen in the frame's regions), a bad register
// refused, and a camera that does not acknowledge or holds the clock low
// reported while the module keeps answering and running frames; the
// dxl tool setting and reading them by name through a pty.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "host/bus/pty_bridge.hpp"
#include "support/child_process.hpp"
#include "support/camera_startup.hpp"

#include "host/vision/bus_regions.hpp"
#include "host/vision/camera_registers.hpp"
#include "host/vision/frame_regions.hpp"
#include "support/packets.hpp"
#include "support/region_keys.hpp"
#include "support/vision_module_on_bus.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"

namespace test {
namespace {

using host::vision::CameraRegisters;
using mcu::host::kMs;
namespace reg = vision_fw::reg;

class VisionCamera : public VisionModuleOnBus {
 protected:
  void SetUp() override {
    feed.set_frame_filter([this](std::vector<uint8_t>& stream) { camera.apply(stream); });
    module = std::make_unique<mcu::host::Mcu>(scheduler, vision_fw_firmware, "vision", 512);
    vision_fw::camera::set_feed(*module, &feed);  // the module's own camera
    module->attach(bus);
    module->attach_twi(&camera);
    module->power_on();
    run_for(5 * kMs);
  }
  // The request's outcome: camera_status once it no longer waits.
  uint8_t settled_status() {
    uint8_t s = read_byte(reg::camera_status);
    for (int i = 0; i < 100 && (s == vision_fw::kCameraReadWaiting || s == vision_fw::kCameraWriteWaiting); ++i) {
      run_for(2 * kMs);
      s = read_byte(reg::camera_status);
    }
    return s;
  }
  void wait_frames(int n) {
    for (int i = 0; i < n; ++i) {
      uint8_t before = read_byte(reg::frame_counter);
      while (read_byte(reg::frame_counter) == before) run_for(10 * kMs);
    }
  }
  std::vector<vision_fw::RegionResult> bus_regions() {
    host::vision::BusRegions got = host::vision::read_bus_regions(master, kId);
    EXPECT_EQ(got.result, dxl::Result::kOk);
    EXPECT_FALSE(got.torn);
    return region_keys::sorted(got.regions);
  }

  CameraRegisters camera;
};

TEST_F(VisionCamera, SendsTheStartUpTableAtPowerOnThenReadsCameraRegister) {
  EXPECT_EQ(camera.writes(), test::expected_camera_startup());
  EXPECT_EQ(camera.reg(CameraRegisters::kComB), 0x21);
  EXPECT_EQ(camera.reg(CameraRegisters::kComC), 0x24);
  EXPECT_EQ(camera.reg(CameraRegisters::kClock), 0x01);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_register), CameraRegisters::kBrightness);
  EXPECT_EQ(read_byte(reg::camera_value), 0x80) << "brightness as read at the first poll";
  // A module reset sends the table again, from the camera's soft reset.
  camera.set_reg(CameraRegisters::kBrightness, 0x33);
  camera.clear_log();
  module->power_off();
  module->power_on();
  run_for(5 * kMs);
  EXPECT_EQ(camera.writes(), test::expected_camera_startup());
  EXPECT_EQ(camera.reg(CameraRegisters::kBrightness), 0x80);
}

TEST_F(VisionCamera, WritesAndReadsACameraRegisterOverTheBus) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.clear_log();
  // camera_register and camera_value in one WRITE: set brightness.
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_register, 0x06, 0xC0})), status(kId, 0));
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.reg(0x06), 0xC0);
  EXPECT_EQ(camera.writes(), (std::vector<CameraRegisters::Write>{{0x06, 0xC0}}));
  EXPECT_EQ(read_byte(reg::camera_value), 0xC0) << "read back";
  // A register the camera changed itself (its auto exposure): read.
  camera.set_reg(CameraRegisters::kExposure, 0x3A);
  ASSERT_EQ(master.write_byte(kId, reg::camera_register, CameraRegisters::kExposure), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_value), 0x3A);
  // camera_value alone writes the register camera_register names; a
  // read-only one reads back as the camera has it.
  ASSERT_EQ(master.write_byte(kId, reg::camera_value, 0x20), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.reg(CameraRegisters::kExposure), 0x20);
  ASSERT_EQ(master.write_byte(kId, reg::camera_register, CameraRegisters::kManufacturerHigh), dxl::Result::kOk);
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  ASSERT_EQ(master.write_byte(kId, reg::camera_value, 0x00), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_value), 0x7F);
}

TEST_F(VisionCamera, BrightnessSetOverTheBusChangesTheFramesRegions) {
  auto dark = region_keys::sorted(host::vision::stream_regions(frame.stream, vision_fw::kDefaultLut, 4));
  vision_fw::camera::set_feed(&feed);  // stream_regions used the process's one camera feed
  wait_frames(1);
  EXPECT_EQ(region_keys::keys(bus_regions()), region_keys::keys(dark));
  ASSERT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_register, 0x06, 0xB0})), status(kId, 0));  // Y + 3
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  std::vector<uint8_t> brighter = frame.stream;
  camera.apply(brighter);
  auto expected = region_keys::sorted(host::vision::stream_regions(brighter, vision_fw::kDefaultLut, 4));
  vision_fw::camera::set_feed(&feed);
  ASSERT_NE(region_keys::keys(expected), region_keys::keys(dark)) << "the offset must change some class";
  wait_frames(2);  // the frame under way had the old stream
  EXPECT_EQ(region_keys::keys(bus_regions()), region_keys::keys(expected));
}

TEST_F(VisionCamera, RefusesARegisterPastTheCamerasFile) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.clear_log();
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_register, vision_fw::kCameraLastRegister + 1})),
            status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_register, 0x50, 0x12})), status(kId, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_status, 0})), status(kId, dxl::kRangeError));
  run_for(5 * kMs);
  EXPECT_EQ(read_byte(reg::camera_register), CameraRegisters::kBrightness);
  EXPECT_EQ(read_byte(reg::camera_value), 0x80);
  EXPECT_EQ(read_byte(reg::camera_status), vision_fw::kCameraDone);
  EXPECT_TRUE(camera.writes().empty());
  EXPECT_EQ(camera.reads(), 0u);
}

TEST_F(VisionCamera, ReportsACameraThatDoesNotAnswerAndKeepsRunning) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.set_present(false);
  ASSERT_EQ(exchange(instruction(kId, dxl::kWrite, {reg::camera_value, 0x40})), status(kId, 0));
  EXPECT_EQ(settled_status(), vision_fw::kCameraNoAnswer);
  EXPECT_EQ(camera.reg(0x06), 0x80);
  EXPECT_EQ(exchange(instruction(kId, dxl::kPing)), status(kId, 0));
  wait_frames(2);
  // Back on the bus: the next request goes through.
  camera.set_present(true);
  ASSERT_EQ(master.write_byte(kId, reg::camera_value, 0x40), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(camera.reg(0x06), 0x40);
}

TEST_F(VisionCamera, ReportsABusHeldLowAndKeepsRunning) {
  ASSERT_EQ(settled_status(), vision_fw::kCameraDone);
  camera.set_holds_clock_low(true);
  ASSERT_EQ(master.write_byte(kId, reg::camera_register, CameraRegisters::kGain), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraBusStuck);
  EXPECT_EQ(exchange(instruction(kId, dxl::kPing)), status(kId, 0));
  wait_frames(2);
  camera.set_holds_clock_low(false);
  ASSERT_EQ(master.write_byte(kId, reg::camera_register, CameraRegisters::kGain), dxl::Result::kOk);
  EXPECT_EQ(settled_status(), vision_fw::kCameraDone);
  EXPECT_EQ(read_byte(reg::camera_value), 0x00);
}

TEST_F(VisionCamera, RunsFramesWithNoCameraOnTheBusAtPowerOn) {
  camera.set_present(false);
  module->power_off();
  camera.clear_log();
  module->power_on();
  run_for(5 * kMs);
  EXPECT_EQ(read_byte(reg::camera_status), vision_fw::kCameraNoAnswer) << "the table's first write failed";
  EXPECT_TRUE(camera.writes().empty());
  wait_frames(2);
  EXPECT_GE(read_byte(reg::result_count), 10);
}

// `dxl` as a process through a pty onto the bus (docs/tools.md): the
// registers by name and by address, as the docs' example has them.
class VisionCameraDxl : public VisionCamera {
 protected:
  struct Run {
    int exit_code = -1;
    std::string out, err;
  };
  std::vector<Run> dxl(const std::vector<std::vector<std::string>>& commands) {
    host::PtyBridge bridge(scheduler, bus, 1);
    std::string error;
    std::vector<Run> runs;
    if (!bridge.open(&error)) {
      ADD_FAILURE() << error;
      return runs;
    }
    std::atomic<bool> stop{false};
    host::PtyRunOptions options;
    options.stop = &stop;
    std::thread loop([&] { host::run_pty_bridge(scheduler, bridge, options); });
    for (const auto& command : commands) {
      std::vector<std::string> all = {"--port", bridge.path(), "--timeout", "100", "--retries", "5"};
      all.insert(all.end(), command.begin(), command.end());
      child::ChildProcess tool;
      Run run;
      if (tool.start(child::host_dir() + "/dxl", all, error)) {
        int status = 0;
        if (!tool.wait_for_exit(std::chrono::milliseconds(20000), status)) {
          ADD_FAILURE() << "dxl still running after 20 s";
          tool.signal(SIGKILL);
          tool.wait_for_exit(std::chrono::milliseconds(2000), status);
        }
        run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        run.out = tool.stdout_text();
        run.err = tool.stderr_text();
      } else {
        ADD_FAILURE() << error;
      }
      runs.push_back(run);
      std::this_thread::sleep_for(std::chrono::milliseconds(300));  // frames go by: the request runs at one's end
    }
    stop = true;
    loop.join();
    return runs;
  }
};

TEST_F(VisionCameraDxl, SetsAndReadsTheCamerasRegistersByName) {
  std::vector<Run> runs = dxl({{"write", "200", "33", "6", "192"},
                               {"read", "200", "camera_status"},
                               {"read", "200", "camera_value"},
                               {"write", "200", "camera_register", "80"}});
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].exit_code, 0) << runs[0].err;
  EXPECT_EQ(runs[1].exit_code, 0) << runs[1].err;
  EXPECT_NE(runs[1].out.find("camera_status 0"), std::string::npos) << runs[1].out;
  EXPECT_EQ(runs[2].exit_code, 0) << runs[2].err;
  EXPECT_NE(runs[2].out.find("camera_value 192"), std::string::npos) << runs[2].out;
  EXPECT_NE(runs[3].exit_code, 0) << "0x50 is past the camera's file: " << runs[3].out;
  EXPECT_EQ(camera.reg(CameraRegisters::kBrightness), 192);
}

}  // namespace
}  // namespace test
