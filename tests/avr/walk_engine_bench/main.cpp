// The walking engine's bench image for simavr (ATmega128, no OS): the
// cm5_os walking engine in Fix16 (Q15.16), as the CM5 runs it, for 3 s of 10 ms
// control cycles walking forward at 0.4 m/s in closed_loop.hpp's loop, each
// step timed by Timer1 at the CPU clock. The figure is one
// control cycle's engine work (issue 6: at most 1 ms = 16,000 cycles of the
// 10 ms cycle), in walk_engine_bench_report, then `done`; and per part of
// the cycle (walk_probe.hpp), this image's walk_part_done marking each
// part's end (its own time between its timer reads not in the cycle's).
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

#include "closed_loop.hpp"
#include "mcu/hal/multiply.hpp"
#include "cycle_timer.hpp"
#include "report.hpp"

extern "C" {
__attribute__((used)) volatile walk_engine_bench::Report walk_engine_bench_report;
}

namespace {

using cycle_timer::now;

walk_engine_bench::ClosedLoop<walk_engine_bench::AvrReal> g_loop;
uint32_t g_overhead;   // cycles of one now()
uint32_t g_part_start;  // when the part now ending began
uint32_t g_part_cycles[walk::kWalkParts];  // this step's, per part
uint32_t g_probe_cycles;  // this step's in the probe between its timer reads (not the engine's)

}  // namespace

// The engine's profiler hook (walk_probe.hpp): the cycles since the last
// mark, added to the part's (a part may end more than once a step).
void walk::walk_part_done(walk::WalkPart part) {
  const uint32_t t = now();
  g_part_cycles[static_cast<uint8_t>(part)] += t - g_part_start - g_overhead;
  g_part_start = now();
  g_probe_cycles += g_part_start - t;
}

int main() {
  cycle_timer::start();
  sei();
  const uint32_t overhead = [] {
    uint32_t a = now();
    return now() - a;
  }();
  g_overhead = overhead;

  uint32_t max = 0, total = 0;
  for (uint16_t n = 0; n < walk_engine_bench::kSteps; ++n) {
    g_loop.sense();
    const uint32_t start = now();
    g_part_start = start;
    g_probe_cycles = 0;
    for (uint8_t p = 0; p < walk::kWalkParts; ++p) g_part_cycles[p] = 0;
    asm volatile("" ::: "memory");
    g_loop.step();
    asm volatile("" ::: "memory");
    // The engine's work: the probes' own between their timer reads taken
    // off (their calls and returns stay in).
    uint32_t took = now() - start - overhead - g_probe_cycles;
    if (took > max) max = took;
    total += took;
    for (uint8_t p = 0; p < walk::kWalkParts; ++p) {
      if (g_part_cycles[p] > walk_engine_bench_report.part_max_cycles[p])
        walk_engine_bench_report.part_max_cycles[p] = g_part_cycles[p];
      walk_engine_bench_report.part_total_cycles[p] += g_part_cycles[p];
    }
    g_loop.act();
  }
  walk_engine_bench_report.max_cycles = max;
  walk_engine_bench_report.total_cycles = total;
  walk_engine_bench_report.steps_taken = g_loop.engine.state().steps;
  for (uint8_t s = 0; s < 2; ++s)
    for (uint8_t j = 0; j < walk::kLegServos; ++j)
      walk_engine_bench_report.last_goal_mrad[s][j] = walk_engine_bench::mrad(g_loop.out.joints[s][j]);
  for (uint8_t i = 0; i < walk_engine_bench::kProducts; ++i) {
    // Through volatile: taken at run time, not folded.
    volatile int32_t a = mcu::flash_read(&walk_engine_bench::kProductCases[i][0]);
    volatile int32_t b = mcu::flash_read(&walk_engine_bench::kProductCases[i][1]);
    walk_engine_bench_report.products[i] = mcu::multiply_q16(a, b);
  }
  walk_engine_bench_report.done = 1;
  cli();
  for (;;) sleep_cpu();
}
