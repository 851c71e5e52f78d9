// The walking engine on the ATmega128: the real image
// build/avr/walk_engine_bench.elf (tests/avr/walk_engine_bench) in simavr
// walks the same closed loop as the host build of the same code (float on
// both): the same steps, the same goals to a few mrad.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "tests/avr/walk_engine_bench/closed_loop.hpp"
#include "tests/avr/walk_engine_bench/host_run.hpp"

namespace {

TEST(WalkEngineSimavr, TheAvrWalksTheSameStepsAsTheHostBuild) {
  tests::WalkEngineImage avr = tests::run_walk_engine_image();
  ASSERT_TRUE(avr.done) << avr.error;
  walk_engine_bench::ClosedLoop<float> host;
  for (uint16_t n = 0; n < walk_engine_bench::kSteps; ++n) {
    host.sense();
    host.step();
    host.act();
  }
  EXPECT_GE(host.engine.state().steps, 4u) << "the loop walks: steps are taken in 3 s";
  EXPECT_EQ(avr.report.steps_taken, host.engine.state().steps);
  // avr-libc's float functions against glibc's: the same to a few mrad.
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < walk::kLegServos; ++j)
      EXPECT_NEAR(avr.report.last_goal_mrad[s][j], host.out.joints[s][j] * 1000.0f, 5.0) << "side " << s << " servo " << j;
  // The cycles are make bench's figure (walk.control_cycle_cycles); here
  // only that they were measured at all.
  EXPECT_GT(avr.report.max_cycles, 1000u) << "a step that took no time measured nothing";
  EXPECT_GE(avr.report.max_cycles, avr.report.total_cycles / walk_engine_bench::kSteps);
}

}  // namespace
