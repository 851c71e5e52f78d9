// The walking engine on the ATmega128: the real image
// build/avr/walk_engine_bench.elf (tests/avr/walk_engine_bench) in simavr
// walks the same closed loop as the host build of the same code: in Fix16
// (Q15.16, the AVR's type) the same goals to the mrad, and within 5 mrad of
// the host's double engine with the same steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "tests/avr/walk_engine_bench/closed_loop.hpp"
#include "mcu/hal/multiply.hpp"
#include "tests/avr/walk_engine_bench/host_run.hpp"

namespace {

template <typename Real>
walk_engine_bench::ClosedLoop<Real> walked() {
  walk_engine_bench::ClosedLoop<Real> loop;
  for (uint16_t n = 0; n < walk_engine_bench::kSteps; ++n) {
    loop.sense();
    loop.step();
    loop.act();
  }
  return loop;
}

TEST(WalkEngineSimavr, TheAvrWalksTheSameStepsAsTheHostBuild) {
  tests::WalkEngineImage avr = tests::run_walk_engine_image();
  ASSERT_TRUE(avr.done) << avr.error;
  const walk_engine_bench::ClosedLoop<walk_engine_bench::AvrReal> host = walked<walk_engine_bench::AvrReal>();
  const walk_engine_bench::ClosedLoop<double> exact = walked<double>();
  EXPECT_GE(exact.engine.state().steps, 4u) << "the loop walks: steps are taken in 3 s";
  EXPECT_EQ(avr.report.steps_taken, host.engine.state().steps);
  EXPECT_EQ(host.engine.state().steps, exact.engine.state().steps);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < walk::kLegServos; ++j) {
      // Fix16 is integer arithmetic: the AVR's and the host's bits agree.
      EXPECT_EQ(avr.report.last_goal_mrad[s][j], walk_engine_bench::mrad(host.out.joints[s][j]))
          << "side " << s << " servo " << j;
      // Q15.16 against double: 2^-16 rad steps, the sigmoid's table
      // (docs/walking.md), within 5 mrad after 300 closed-loop cycles.
      EXPECT_NEAR(avr.report.last_goal_mrad[s][j], exact.out.joints[s][j] * 1000.0, 5.0)
          << "side " << s << " servo " << j;
    }
  // The product itself at its edges: the AVR's MUL sequence against the
  // host's int64, floor(a b / 2^16 + 1/2) modulo 2^32.
  for (int i = 0; i < walk_engine_bench::kProducts; ++i) {
    const int64_t a = walk_engine_bench::kProductCases[i][0], b = walk_engine_bench::kProductCases[i][1];
    const int32_t want = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>((a * b + 0x8000) >> 16)));
    EXPECT_EQ(avr.report.products[i], want) << a << " x " << b;
    EXPECT_EQ(mcu::multiply_q16(static_cast<int32_t>(a), static_cast<int32_t>(b)), want) << a << " x " << b;
  }
  // The cycles are make bench's figure (walk.control_cycle_cycles); here
  // only that they were measured at all.
  EXPECT_GT(avr.report.max_cycles, 1000u) << "a step that took no time measured nothing";
  EXPECT_GE(avr.report.max_cycles, avr.report.total_cycles / walk_engine_bench::kSteps);
}

}  // namespace
