// Runs one of the timing images (tests/avr/<image>) in simavr and reads its
// report, on the host: the report is the image's `<image>_report` struct in
// RAM (its `done` byte set last), read byte by byte once done or after
// `max_ms` of simulated time. Shared by the simavr tests and the benches.
#pragma once
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"

namespace tests {

template <class Report>
struct ReportImage {
  bool done = false;
  std::string error;
  Report report{};
};

template <class Report>
ReportImage<Report> run_report_image(const std::string& image, int max_ms) {
  ReportImage<Report> run;
  try {
    const std::string elf = host::simavr::avr_image_dir() + "/" + image + ".elf";
    const std::string symbol = image + "_report";
    auto symbols = host::simavr::data_symbols(elf);
    if (!symbols.count(symbol)) throw std::runtime_error("no " + symbol + " in " + elf);
    const uint16_t base = symbols.at(symbol);
    mcu::host::Scheduler scheduler;
    host::simavr::AvrChip chip(scheduler, elf, image);
    chip.power_on();
    const uint16_t done = static_cast<uint16_t>(base + offsetof(Report, done));
    for (int ms = 0; ms < max_ms && !chip.data(done); ms += 10)
      scheduler.run_until(scheduler.now() + 10 * mcu::host::kMs);
    uint8_t bytes[sizeof(Report)];
    for (std::size_t i = 0; i < sizeof bytes; ++i) bytes[i] = chip.data(static_cast<uint16_t>(base + i));
    std::memcpy(&run.report, bytes, sizeof bytes);  // both little-endian, same layout
    run.done = run.report.done != 0;
    if (!run.done) run.error = "the image did not finish in " + std::to_string(max_ms / 1000) + " s";
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

}  // namespace tests
