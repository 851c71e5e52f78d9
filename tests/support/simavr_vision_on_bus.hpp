// A real vision image (build/avr/vision_fw.elf, or vision_fw_edges.elf) in
// simavr on the virtual bus, the simulated camera on its pins showing the busy field view:
// the fixture of the image's bus tests (tests/simavr/vision_fw_*_test.cpp).
#pragma once
#include <gtest/gtest.h>
#include <cstdint>
#include <memory>
#include <string>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/simavr_frames.hpp"
#include "support/packets.hpp"
#include "vision_fw/control_table.hpp"

class SimavrVisionOnBus : public ::testing::Test {
 protected:
  static constexpr uint8_t kId = 200;  // the module's factory ID

  // Which image runs, its camera's clock and how patiently the master
  // polls it: the module hears the bus between camera lines and in the
  // vertical blanking, so a try that finds it reading lines gets no answer
  // and the master retries for longer than a frame.
  struct Firmware {
    std::string elf;
    const char* name;
    host::simavr::CameraTiming timing;
    uint32_t timeout_us;
    uint8_t retries;
  };
  // vision_fw: lines of 16,000 cycles, not the default 14,000 the busy
  // view's worst line needs alone: the master's packets during the frame
  // cost the module cycles (docs/vision_fw.md), and no line may be lost to
  // them. Retries over a frame (140 ms).
  static Firmware vision_fw_image() {
    host::simavr::CameraTiming timing;
    timing.line_cycles = 16000;
    return Firmware{host::vision::vision_fw_elf(), "vision", timing, 2000, 80};
  }
  // vision_fw_edges: its slower camera clock; retries over a frame (370 ms).
  static Firmware vision_fw_edges_image() {
    return Firmware{host::vision::vision_fw_edges_elf(), "vision_edges", host::vision::edges_camera_timing(), 5000, 100};
  }

  explicit SimavrVisionOnBus(const Firmware& image = vision_fw_image())
      : bus(scheduler), master_port(scheduler, bus), master(master_port), frame(host::vision::busy_field_frame(1)) {
    chip = std::make_unique<host::simavr::AvrChip>(scheduler, image.elf, image.name);
    camera = std::make_unique<host::simavr::CameraPart>(*chip, image.timing);
    camera->set_frame(frame.stream);
    chip->attach(bus);
    chip->power_on();
    master.timeout_us = image.timeout_us;
    master.retries = image.retries;
    run_for(5 * mcu::host::kMs);
  }
  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }
  uint8_t read_byte(uint8_t address) {
    uint8_t v = 0xEE;
    EXPECT_EQ(master.read(kId, address, 1, &v), dxl::Result::kOk) << "address " << int(address);
    return v;
  }

  // For `duration`, back to back: four bad-checksum WRITEs of min_pixels
  // 99 and a good one of 7, unanswered (status_return_level 1, so the
  // module never talks over the flood). Bytes that come while a line is
  // read overrun the USART; the packets they cut must be dropped whole.
  void flood_with_cut_writes(mcu::host::Time duration) {
    ASSERT_EQ(master.write_byte(kId, vision_fw::reg::status_return_level, 1), dxl::Result::kOk);
    test::Bytes good = test::instruction(kId, dxl::kWrite, {vision_fw::reg::min_pixels, 7});
    test::Bytes bad = test::instruction(kId, dxl::kWrite, {vision_fw::reg::min_pixels, 99});
    bad.back() = static_cast<uint8_t>(bad.back() ^ 0x5A);
    test::Bytes burst;
    for (int i = 0; i < 4; ++i) burst.insert(burst.end(), bad.begin(), bad.end());
    burst.insert(burst.end(), good.begin(), good.end());
    const mcu::host::Time end = scheduler.now() + duration;
    while (scheduler.now() < end) {
      master_port.send(burst.data(), static_cast<uint8_t>(burst.size()));
      run_for(burst.size() * 10 * mcu::host::kUs + 20 * mcu::host::kUs);
      master_port.discard_input();
    }
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster master_port;
  host::Master master;
  host::world::CameraFrame frame;
  std::unique_ptr<host::simavr::AvrChip> chip;
  std::unique_ptr<host::simavr::CameraPart> camera;
};
