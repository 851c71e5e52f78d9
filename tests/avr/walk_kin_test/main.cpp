// The leg kinematics' test image for simavr (ATmega128, no OS): for each case
// of report.hpp, FK, Pieper IK and PIK of one leg in Q3.28 fixed point and
// in float (the same templates of cm5_os/walk), each timed by Timer1 at the
// CPU clock; the answers and cycle counts in walk_kin_test, then `done`.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

#include "walk/dh.hpp"
#include "walk/fixed.hpp"
#include "walk/kin_math.hpp"
#include "walk/pieper.hpp"
#include "walk/pik.hpp"
#include "cycle_timer.hpp"
#include "report.hpp"

extern "C" {
__attribute__((used)) volatile walk_kin_test::Report walk_kin_test_report;
}

namespace {

using namespace walk_kin_test;

using cycle_timer::now;

uint32_t g_overhead;

// The compiler must not move work across the time stamps.
#define MEASURE(figure, statement)                            \
  do {                                                        \
    const uint32_t start = now();                      \
    asm volatile("" ::: "memory");                            \
    statement;                                                \
    asm volatile("" ::: "memory");                            \
    cycles[figure] = now() - start - g_overhead;       \
  } while (0)

template <typename Real>
void to_real(const int16_t in[kJoints], Real out[kJoints]) {
  for (uint8_t j = 0; j < kJoints; ++j) out[j] = Real(in[j]) / 1024;
}
// Exact: a 1/1024 rad count is 2^18 Q3.28 steps.
template <>
void to_real<walk::Fixed>(const int16_t in[kJoints], walk::Fixed out[kJoints]) {
  for (uint8_t j = 0; j < kJoints; ++j) out[j] = walk::Fixed::from_raw(static_cast<int32_t>(in[j]) * (int32_t(1) << 18));
}

// One format's FK, IK and PIK of one case; the joints IK gave in `joints`.
template <typename Real>
bool run_case(uint8_t n, uint32_t* cycles, Figure first, Real joints[kJoints], walk::Pose<Real>& sole) {
  const walk::Side side = n % 2 ? walk::Side::kRight : walk::Side::kLeft;
  Real q[kJoints];
  to_real(kCaseJoints[n], q);
  MEASURE(first + 0, walk::leg_fk(side, q, sole));
  walk::IkStatus status;
  MEASURE(first + 1, status = walk::pieper_leg(side, sole, joints));
  walk::LegPik<Real> pik;
  Real from_pik[kJoints];
  MEASURE(first + 2, (walk::joints_to_pik(joints, pik), walk::pik_to_joints(pik, from_pik)));
  for (uint8_t j = 0; j < kJoints; ++j)
    if (!(from_pik[j] == joints[j])) return false;  // PIK and back is exact in fixed point
  return status == walk::IkStatus::kOk;
}

volatile float g_float_in = 0.7f;
volatile int32_t g_fixed_in = 187904819;  // 0.7

void primitives(uint32_t* cycles) {
  const walk::Fixed x = walk::Fixed::from_raw(g_fixed_in), y = walk::Fixed::from_raw(g_fixed_in / 3);
  const float xf = g_float_in, yf = g_float_in / 3;
  volatile int32_t sink_fixed;
  volatile float sink_float;
  MEASURE(kMulFixed, sink_fixed = (x * y).raw);
  MEASURE(kSinFixed, sink_fixed = walk::km::sin(x).raw);
  MEASURE(kAtan2Fixed, sink_fixed = walk::km::atan2(y, x).raw);
  MEASURE(kSqrtFixed, sink_fixed = walk::km::sqrt(x).raw);
  MEASURE(kFromDouble, sink_fixed = walk::Fixed(static_cast<double>(xf)).raw);
  MEASURE(kMulFloat, sink_float = xf * yf);
  MEASURE(kSinFloat, sink_float = walk::km::sin(xf));
  MEASURE(kAtan2Float, sink_float = walk::km::atan2(yf, xf));
  MEASURE(kSqrtFloat, sink_float = walk::km::sqrt(xf));
  (void)sink_fixed;
  (void)sink_float;
}

}  // namespace

int main() {
  volatile Report& report = walk_kin_test_report;
  cycle_timer::start();
  sei();
  {
    uint32_t cycles[1];
    g_overhead = 0;
    MEASURE(0, (void)0);
    g_overhead = cycles[0];
  }
  {
    uint32_t cycles[kPrimitives];
    primitives(cycles);
    for (uint8_t p = 0; p < kPrimitives; ++p) report.primitive_cycles[p] = cycles[p];
  }
  uint8_t ok = 0;
  for (uint8_t n = 0; n < kCases; ++n) {
    uint32_t cycles[kFigures];
    walk::Fixed fixed[kJoints];
    float real[kJoints];
    walk::Pose<walk::Fixed> fixed_sole;
    walk::Pose<float> float_sole;
    bool fixed_ok = run_case(n, cycles, kFkFixed, fixed, fixed_sole);
    bool float_ok = run_case(n, cycles, kFkFloat, real, float_sole);
    // float PIK is exact too: only sums and halvings of the same values
    ok = static_cast<uint8_t>(ok + (fixed_ok && float_ok));
    for (uint8_t f = 0; f < kFigures; ++f) report.cycles[n][f] = cycles[f];
    for (uint8_t j = 0; j < kJoints; ++j) {
      report.fixed_joints[n][j] = fixed[j].raw;
      report.float_joints[n][j] = real[j];
    }
    for (uint8_t i = 0; i < 3; ++i) report.fixed_sole[n][i] = fixed_sole.p[i].raw;
  }
  report.cases_ok = ok;
  report.done = 1;
  cli();
  for (;;) sleep_mode();
}
