// Runs the kinematics' test image (tests/avr/walk_kin_test) in simavr and
// reads its report, on the host: shared by the simavr test and the bench.
#pragma once
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "tests/avr/walk_kin_test/report.hpp"

namespace tests {

struct WalkKinImage {
  bool done = false;
  std::string error;
  walk_kin_test::Report report{};
};

inline WalkKinImage run_walk_kin_image() {
  WalkKinImage run;
  try {
    const std::string elf = host::simavr::avr_image_dir() + "/walk_kin_test.elf";
    auto symbols = host::simavr::data_symbols(elf);
    if (!symbols.count("walk_kin_test_report")) throw std::runtime_error("no walk_kin_test_report in " + elf);
    const uint16_t base = symbols.at("walk_kin_test_report");
    mcu::host::Scheduler scheduler;
    host::simavr::AvrChip chip(scheduler, elf, "kin");
    chip.power_on();
    for (int slice = 0; slice < 200 && !chip.data(base); ++slice)
      scheduler.run_until(scheduler.now() + 10 * mcu::host::kMs);
    uint8_t bytes[sizeof(walk_kin_test::Report)];
    for (std::size_t i = 0; i < sizeof bytes; ++i) bytes[i] = chip.data(static_cast<uint16_t>(base + i));
    std::memcpy(&run.report, bytes, sizeof bytes);  // both little-endian, same layout
    run.done = run.report.done != 0;
    if (!run.done) run.error = "the image did not finish in 2 s";
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

struct WalkKinCycles {
  double figure[walk_kin_test::kFigures];
};

inline WalkKinCycles mean_cycles(const walk_kin_test::Report& report) {
  WalkKinCycles c{};
  for (int n = 0; n < walk_kin_test::kCases; ++n)
    for (int f = 0; f < walk_kin_test::kFigures; ++f) c.figure[f] += report.cycles[n][f] / double(walk_kin_test::kCases);
  return c;
}

}  // namespace tests
