// The host build of vision_fw on the virtual bus, its camera the busy field
// view at the simulated camera's rate (8.2 frames a second): the fixture of
// the module's host tests (tests/firmware/vision_*_test.cpp).
#pragma once
#include <gtest/gtest.h>
#include <cstdint>
#include <memory>

#include "host/vision/frame_feed.hpp"
#include "host/vision/frame_regions.hpp"
#include "mcu/host/mcu.hpp"
#include "support/device_on_bus.hpp"

extern const mcu::host::Firmware vision_fw_firmware;

namespace test {

class VisionModuleOnBus : public DeviceOnBus {
 protected:
  static constexpr uint8_t kId = 200;  // the module's factory ID

  VisionModuleOnBus()
      : frame(host::vision::busy_field_frame(1)), feed(frame.stream, scheduler, 122 * mcu::host::kMs) {}
  void SetUp() override {
    module = std::make_unique<mcu::host::Mcu>(scheduler, vision_fw_firmware, "vision", 512);
    vision_fw::camera::set_feed(*module, &feed);  // the module's own camera
    module->attach(bus);
    module->power_on();
    run_for(5 * mcu::host::kMs);
  }
  uint8_t read_byte(uint8_t address) {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(kId, address, 1, &v), dxl::Result::kOk) << "address " << int(address);
    return v;
  }

  host::world::CameraFrame frame;
  host::vision::PacedFeed feed;
  std::unique_ptr<mcu::host::Mcu> module;
};

}  // namespace test
