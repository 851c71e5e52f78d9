// cm5_os's image as the bus master of a small bench: three servos with
// motor models (servo_fw, ids 1-3) and an IO board (io_fw, id 100), either
// all on the host backend or all as the real AVR images in simavr. The bus
// listener notes when each SYNC_WRITE starts, for the control cycle's
// jitter; the CM5's report (cm5_os/report.hpp) is read from its RAM.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cm5_os/report.hpp"
#include "host/bus/bus.hpp"
#include "host/sim/provision.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "host/world/bench.hpp"
#include "mcu/dxl/master.hpp"
#include "mcu/host/mcu.hpp"

extern const mcu::host::Firmware servo_fw_firmware;
extern const mcu::host::Firmware io_fw_firmware;
extern const mcu::host::Firmware cm5_os_firmware;

namespace test {

class Cm5BusRig {
 public:
  enum class Backend { kHost, kSimavr };

 private:
  Backend backend_;

 public:
  static constexpr uint8_t kServos = 3;
  static constexpr uint8_t kIoId = 100;
  static constexpr uint8_t kLowVoltageServo = 3;  // runs on 5 V: below its 6 V limit

  explicit Cm5BusRig(Backend backend) : backend_(backend), bus(scheduler), bench(scheduler) {
    using mcu::host::kUs;
    for (uint8_t id = 1; id <= kServos; ++id) {
      mcu::host::Chip& chip = add(servo_fw_firmware, "servo" + std::to_string(id), id, 1, id * 37 * kUs);
      host::models::ServoModelOptions options;
      options.seed = id;
      if (id == kLowVoltageServo) options.supply_volts = 5.0;
      bench.add(chip, host::models::ServoKind::kAx12, 2e-4, {}, options);
    }
    add(io_fw_firmware, "io", kIoId, 100, 5 * 37 * kUs);
    cm5 = &add(cm5_os_firmware, "cm5", 0, 0, 0);
    cm5_endpoint = dynamic_cast<const mcu::host::SerialEndpoint*>(cm5);
    bus.listen([this](const host::Bus::Frame& f) { note(f); });
    for (auto& chip : chips) chip->power_on();
    bench.start();
  }

  void run_for(mcu::host::Time t) { scheduler.run_until(scheduler.now() + t); }

  Cm5Report report() const {
    Cm5Report r;
    if (backend_ == Backend::kHost) {
      r = static_cast<mcu::host::Mcu*>(cm5)->firmware_state<Cm5Report>();
    } else {
      auto* avr = static_cast<host::simavr::AvrChip*>(cm5);
      auto* bytes = reinterpret_cast<uint8_t*>(&r);
      for (std::size_t i = 0; i < sizeof r; ++i) bytes[i] = avr->data(static_cast<uint16_t>(report_address_ + i));
    }
    return r;
  }

  // The largest deviation of a SYNC_WRITE-to-SYNC_WRITE period from 10 ms,
  // over the periods after the first `skip` cycles.
  double jitter_us(std::size_t skip = 2) const {
    double worst = 0;
    for (std::size_t i = skip + 1; i < sync_starts.size(); ++i) {
      double period_us = static_cast<double>(sync_starts[i] - sync_starts[i - 1]) / mcu::host::kUs;
      double d = period_us > 10000 ? period_us - 10000 : 10000 - period_us;
      if (d > 50) std::printf("control period %zu: %.1f us at %.3f ms\n", i, period_us, static_cast<double>(sync_starts[i]) / mcu::host::kMs);
      if (d > worst) worst = d;
    }
    return worst;
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;                                        // outlives the chips
  std::vector<std::unique_ptr<mcu::host::Chip>> chips;  // outlive the bench
  host::world::Bench bench;
  mcu::host::Chip* cm5 = nullptr;
  const mcu::host::SerialEndpoint* cm5_endpoint = nullptr;
  std::vector<mcu::host::Time> sync_starts;  // first byte of each SYNC_WRITE from the CM5
  uint64_t cm5_bytes = 0;

 private:
  mcu::host::Chip& add(const mcu::host::Firmware& firmware, const std::string& name, uint8_t id, uint8_t factory_id,
                       mcu::host::Time phase) {
    std::unique_ptr<mcu::host::Chip> chip;
    if (backend_ == Backend::kHost) {
      chip = std::make_unique<mcu::host::Mcu>(scheduler, firmware, name, 512, phase);
    } else {
      std::string elf = host::simavr::avr_image_dir() + "/" + firmware.name + ".elf";
      chip = host::simavr::make_avr_chip(scheduler, elf, name, phase);
      if (&firmware == &cm5_os_firmware) {
        auto symbols = host::simavr::data_symbols(elf);
        if (!symbols.count(CM5_REPORT_SYMBOL)) throw std::runtime_error("no Cm5Report in " + elf);
        report_address_ = symbols.at(CM5_REPORT_SYMBOL);
      }
    }
    if (id != 0) {
      host::ServoSettings settings;
      settings.id = id;
      settings.factory_id = factory_id;
      settings.return_delay = 0;
      std::string error;
      std::vector<uint8_t> image = host::provisioned_eeprom(firmware, settings, error);
      if (image.empty() || !chip->load_eeprom(image)) throw std::runtime_error(name + ": " + error);
    }
    chip->attach(bus);
    chips.push_back(std::move(chip));
    return *chips.back();
  }

  // FF FF FE LEN 83: a SYNC_WRITE starts at the first FF.
  void note(const host::Bus::Frame& f) {
    if (f.from != cm5_endpoint || f.garbled) return;
    ++cm5_bytes;
    for (int i = 0; i < 4; ++i) last_[i] = last_[i + 1];
    last_[4] = {f.byte, f.start};
    if (last_[0].byte == 0xFF && last_[1].byte == 0xFF && last_[2].byte == 0xFE && last_[4].byte == 0x83)
      sync_starts.push_back(last_[0].start);
  }

  struct Seen {
    uint8_t byte;
    mcu::host::Time start;
  };
  uint16_t report_address_ = 0;
  Seen last_[5] = {};
};

// What both tiers assert of a run of `seconds`: the scan, the cycle, the
// servos following the goals, the reads, the IO board, the missing vision
// module, the low-voltage servo's error bit.
inline void expect_bus_master_runs(Cm5BusRig& rig, double seconds) {
  using mcu::host::kMs;
  double low[Cm5BusRig::kServos], high[Cm5BusRig::kServos];
  for (int i = 0; i < Cm5BusRig::kServos; ++i) low[i] = high[i] = rig.bench.servo(i).position_counts();
  int steps = static_cast<int>(seconds * 1000 / 20);
  for (int s = 0; s < steps; ++s) {
    rig.run_for(20 * kMs);
    for (int i = 0; i < Cm5BusRig::kServos; ++i) {
      double p = rig.bench.servo(i).position_counts();
      if (p < low[i]) low[i] = p;
      if (p > high[i]) high[i] = p;
    }
  }
  Cm5Report r = rig.report();
  ASSERT_EQ(r.scan_done, 1);
  ASSERT_EQ(r.found, 4) << "three servos and the IO board; the vision module is not on the bus";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.ids[i], i + 1);
    EXPECT_EQ(r.models[i], 12);
  }
  EXPECT_EQ(r.ids[3], Cm5BusRig::kIoId);
  EXPECT_EQ(r.models[3], 0x5101);
  // A SYNC_WRITE every 10 ms from the first cycle on.
  double expected_cycles = seconds * 100;
  EXPECT_GT(r.cycles, expected_cycles * 0.9);
  EXPECT_LT(r.cycles, expected_cycles + 1);
  EXPECT_GE(rig.sync_starts.size() + 1, r.cycles);
  // The goals sweep 412-612 in 2 s: every servo follows most of it (the
  // one on 5 V more slowly).
  for (int i = 0; i < Cm5BusRig::kServos; ++i) {
    bool weak = i + 1 == Cm5BusRig::kLowVoltageServo;
    EXPECT_LT(low[i], weak ? 470 : 440) << "servo " << i + 1;
    EXPECT_GT(high[i], 560) << "servo " << i + 1;
  }
  EXPECT_GT(r.reads_ok, static_cast<uint32_t>(seconds * 1000));  // well over a read a millisecond
  EXPECT_EQ(r.reads_failed, 0u);
  EXPECT_GT(r.io_reads_ok, static_cast<uint32_t>(seconds * 200));
  EXPECT_GT(r.vision_timeouts, 2);
  EXPECT_EQ(r.vision_result, static_cast<uint8_t>(dxl::Result::kTimeout));
  for (int i = 0; i < Cm5BusRig::kServos; ++i) {
    if (i + 1 == Cm5BusRig::kLowVoltageServo) EXPECT_EQ(r.errors[i] & 1, 1) << "the input voltage bit came up";
    else EXPECT_EQ(r.errors[i], 0) << "servo " << i + 1;
    EXPECT_GT(r.position[i], 380);
    EXPECT_LT(r.position[i], 650);
  }
  EXPECT_EQ(rig.bus.collisions(), 0u);
}

}  // namespace test
