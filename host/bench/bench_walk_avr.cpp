// bench_walk_avr: the walking engine's control cycle on the ATmega128 in
// simavr, the real image build/avr/walk_engine_bench.elf
// (tests/avr/walk_engine_bench: 300 cycles walking at 0.4 m/s in Fix16,
// Q15.16; docs/walking.md):
//   walk.control_cycle_cycles       the longest cycle's engine step (limit
//                                   16000: 1 ms of the 10 ms cycle, issue 6;
//                                   the probes' own cycles between their
//                                   timer reads taken off, their calls not)
//   walk.control_cycle_mean_cycles  the mean
//   walk.part_<part>_cycles         each part's longest (walk_probe.hpp),
//                                   from different cycles: their sum is
//                                   over the longest cycle
//   RESULT <name> <value> <unit> <limit|null>
#include <cstdio>
#include "tests/avr/walk_engine_bench/host_run.hpp"

int main() {
  tests::WalkEngineImage run = tests::run_walk_engine_image();
  if (!run.done) {
    std::fprintf(stderr, "bench_walk_avr: %s\n", run.error.c_str());
    return 1;
  }
  std::printf("RESULT walk.control_cycle_cycles %u cycles 16000\n", static_cast<unsigned>(run.report.max_cycles));
  std::printf("RESULT walk.control_cycle_mean_cycles %.0f cycles null\n",
              run.report.total_cycles / double(walk_engine_bench::kSteps));
  static const char* const kParts[walk::kWalkParts] = {"command", "stance_angle", "controllers", "pattern", "joints"};
  for (uint8_t p = 0; p < walk::kWalkParts; ++p)
    std::printf("RESULT walk.part_%s_cycles %u cycles null\n", kParts[p],
                static_cast<unsigned>(run.report.part_max_cycles[p]));
  for (uint8_t p = 0; p < walk::kWalkParts; ++p)
    std::printf("RESULT walk.part_%s_mean_cycles %.0f cycles null\n", kParts[p],
                run.report.part_total_cycles[p] / double(walk_engine_bench::kSteps));
  return 0;
}
