// The real vision_fw image (build/avr/vision_fw.elf) in simavr on the
// virtual bus, the simulated camera on its pins showing the busy field view:
// the fixture of the image's bus tests (tests/simavr/vision_fw_*_test.cpp).
#pragma once
#include <gtest/gtest.h>
#include <cstdint>
#include <memory>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"

class SimavrVisionOnBus : public ::testing::Test {
 protected:
  static constexpr uint8_t kId = 200;  // the module's factory ID

  SimavrVisionOnBus()
      : bus(scheduler), master_port(scheduler, bus), master(master_port), frame(host::vision::busy_field_frame(1)) {
    chip = std::make_unique<host::simavr::AvrChip>(scheduler, host::vision::vision_fw_elf(), "vision");
    // Lines of 16,000 cycles, not the default 14,000 the busy view's worst
    // line needs alone: the master's packets during the frame cost the
    // module cycles (docs/vision_fw.md), and no line may be lost to them.
    host::simavr::CameraTiming timing;
    timing.line_cycles = 16000;
    camera = std::make_unique<host::simavr::CameraPart>(*chip, timing);
    camera->set_frame(frame.stream);
    chip->attach(bus);
    chip->power_on();
    // The module hears the bus between camera lines and in the vertical
    // blanking: a try that finds it reading lines gets no answer, so the
    // master retries for longer than a frame (140 ms).
    master.timeout_us = 2000;
    master.retries = 80;
    run_for(5 * mcu::host::kMs);
  }
  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }
  uint8_t read_byte(uint8_t address) {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(kId, address, 1, &v), dxl::Result::kOk) << "address " << int(address);
    return v;
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster master_port;
  host::Master master;
  host::world::CameraFrame frame;
  std::unique_ptr<host::simavr::AvrChip> chip;
  std::unique_ptr<host::simavr::CameraPart> camera;
};
