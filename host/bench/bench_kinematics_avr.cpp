// bench_kinematics_avr: one leg's kinematics on the ATmega128 in simavr, the
// real image build/avr/walk_kin_test.elf (tests/avr/walk_kin_test), Q3.28
// fixed point against float (docs/kinematics.md), mean over its 8 cases:
//   kin.pieper_leg_avr_fixed_cycles, kin.pieper_leg_avr_float_cycles
//   kin.fk_leg_avr_fixed_cycles,     kin.fk_leg_avr_float_cycles
//   kin.pik_leg_avr_fixed_cycles,    kin.pik_leg_avr_float_cycles
//   kin.mul_avr_fixed_cycles,        kin.mul_avr_float_cycles (one multiply)
//   kin.pieper_leg_avr_fixed_error_rad  worst joint against the double solution
//   RESULT <name> <value> <unit> <limit|null>
#include <cmath>
#include <cstdio>

#include "cm5_os/walk/dh.hpp"
#include "cm5_os/walk/fixed.hpp"
#include "tests/avr/walk_kin_test/host_run.hpp"

int main() {
  using namespace walk_kin_test;
  tests::WalkKinImage run = tests::run_walk_kin_image();
  if (!run.done) {
    std::fprintf(stderr, "bench_kinematics_avr: %s\n", run.error.c_str());
    return 1;
  }
  tests::WalkKinCycles c = tests::mean_cycles(run.report);
  auto result = [](const char* name, double value, const char* unit, const char* limit) {
    std::printf("RESULT %s %.6g %s %s\n", name, value, unit, limit);
  };
  // 160000 cycles: the walking engine's 10 ms cycle at 16 MHz.
  result("kin.pieper_leg_avr_fixed_cycles", c.figure[kPieperFixed], "cycles", "160000");
  result("kin.pieper_leg_avr_float_cycles", c.figure[kPieperFloat], "cycles", "160000");
  result("kin.fk_leg_avr_fixed_cycles", c.figure[kFkFixed], "cycles", "null");
  result("kin.fk_leg_avr_float_cycles", c.figure[kFkFloat], "cycles", "null");
  result("kin.pik_leg_avr_fixed_cycles", c.figure[kPikFixed], "cycles", "null");
  result("kin.pik_leg_avr_float_cycles", c.figure[kPikFloat], "cycles", "null");
  result("kin.mul_avr_fixed_cycles", run.report.primitive_cycles[kMulFixed], "cycles", "null");
  result("kin.mul_avr_float_cycles", run.report.primitive_cycles[kMulFloat], "cycles", "null");
  double worst = 0;
  for (int n = 0; n < kCases; ++n)
    for (int j = 0; j < kJoints; ++j)
      worst = std::fmax(worst, std::fabs(walk::Fixed::from_raw(run.report.fixed_joints[n][j]).to_double() -
                                         kCaseJoints[n][j] / 1024.0));
  result("kin.pieper_leg_avr_fixed_error_rad", worst, "rad", "0.005");
  return run.report.cases_ok == kCases ? 0 : 1;
}
