// cm5_os's image as the bus master of a small bench: three servos with
// motor models (servo_fw, ids 1-3, the third on 5 V: below its voltage
// limit) and an IO board (io_fw, id 100), either all on the host backend or
// all as the real AVR images in simavr. The bus listener notes when each
// SYNC_WRITE starts, for the control cycle's jitter; the CM5's report
// (cm5_os/report.hpp) is read from its RAM. Used by the tests
// (tests/support/cm5_bus_rig.hpp) and make bench (cm5_os.control_jitter_us).
#pragma once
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
#include "mcu/host/mcu.hpp"

extern const mcu::host::Firmware servo_fw_firmware;
extern const mcu::host::Firmware io_fw_firmware;
extern const mcu::host::Firmware cm5_os_firmware;

namespace host {

class Cm5Rig {
 public:
  enum class Backend { kHost, kSimavr };

 private:
  Backend backend_;

 public:
  static constexpr uint8_t kServos = 3;
  static constexpr uint8_t kIoId = 100;
  static constexpr uint8_t kLowVoltageServo = 3;  // runs on 5 V: below its 6 V limit

  explicit Cm5Rig(Backend backend) : backend_(backend), bus(scheduler), bench(scheduler) {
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
      if (d > worst) worst = d;
    }
    return worst;
  }

  mcu::host::Scheduler scheduler;
  Bus bus;                                        // outlives the chips
  std::vector<std::unique_ptr<mcu::host::Chip>> chips;  // outlive the bench
  world::Bench bench;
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

}  // namespace host
