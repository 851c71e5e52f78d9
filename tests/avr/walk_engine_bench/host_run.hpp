// Runs the walking engine's bench image (tests/avr/walk_engine_bench) in
// simavr and reads its report, on the host: shared by the simavr test and
// host/bench/bench_walk_avr.cpp.
#pragma once
#include "tests/avr/report_image.hpp"
#include "tests/avr/walk_engine_bench/report.hpp"

namespace tests {

using WalkEngineImage = ReportImage<walk_engine_bench::Report>;

// 300 steps; 30 s of simulated time at the most.
inline WalkEngineImage run_walk_engine_image() {
  return run_report_image<walk_engine_bench::Report>("walk_engine_bench", 30000);
}

}  // namespace tests
