// Runs the walking engine's bench image (tests/avr/walk_engine_bench) in
// simavr and reads its report, on the host: shared by the simavr test and
// host/bench/bench_walk_avr.cpp.
#pragma once
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "tests/avr/walk_engine_bench/report.hpp"

namespace tests {

struct WalkEngineImage {
  bool done = false;
  std::string error;
  walk_engine_bench::Report report{};
};

inline WalkEngineImage run_walk_engine_image() {
  WalkEngineImage run;
  try {
    const std::string elf = host::simavr::avr_image_dir() + "/walk_engine_bench.elf";
    auto symbols = host::simavr::data_symbols(elf);
    if (!symbols.count("walk_engine_bench_report")) throw std::runtime_error("no walk_engine_bench_report in " + elf);
    const uint16_t base = symbols.at("walk_engine_bench_report");
    mcu::host::Scheduler scheduler;
    host::simavr::AvrChip chip(scheduler, elf, "walk");
    chip.power_on();
    // 300 steps; 30 s of simulated time at the most.
    const uint16_t done = static_cast<uint16_t>(base + offsetof(walk_engine_bench::Report, done));
    for (int slice = 0; slice < 3000 && !chip.data(done); ++slice)
      scheduler.run_until(scheduler.now() + 10 * mcu::host::kMs);
    uint8_t bytes[sizeof(walk_engine_bench::Report)];
    for (std::size_t i = 0; i < sizeof bytes; ++i) bytes[i] = chip.data(static_cast<uint16_t>(base + i));
    std::memcpy(&run.report, bytes, sizeof bytes);  // both little-endian, same layout
    run.done = run.report.done != 0;
    if (!run.done) run.error = "the image did not finish in 30 s";
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

}  // namespace tests
