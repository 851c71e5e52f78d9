// The CSBP engines on cm5_os's threads on the host backend (os/host: each
// thread a coroutine stepped by a simulated CM5 in simulated time): the
// fall scenario the ATmega128 image runs in simavr (tests/avr/cm5_csbp/
// fall_scenario.hpp), here with the same code on the host, twice, and two
// CM5s side by side.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "mcu/hal/system.hpp"
#include "mcu/host/mcu.hpp"
#include "os_firmware.hpp"
#include "tests/avr/cm5_csbp/fall_scenario.hpp"

namespace {

using mcu::host::kMs;
using mcu::host::Mcu;
using mcu::host::Scheduler;

struct HostState {
  FallScenario scenario;
  Cm5CsbpReport report;
};

void setup() {
  os::init();
  HostState& s = mcu::instance<HostState>();
  fall_scenario_start(s.scenario, s.report);
}

void no_bus(uint8_t) {}

}  // namespace

CM5_FIRMWARE(csbp_threads_test, setup, no_bus)

namespace {

// Runs a CM5 until the attacker kicked again after its fall, at most 20 s.
Cm5CsbpReport run(Scheduler& scheduler, Mcu& cm5) {
  cm5.power_on();
  for (int i = 0; i < 200 && !cm5.firmware_state<HostState>().report.kicked_after; ++i)
    scheduler.run_until(scheduler.now() + 100 * kMs);
  Cm5CsbpReport r;
  std::memcpy(&r, &cm5.firmware_state<HostState>().report, sizeof r);
  return r;
}

TEST(CsbpThreads, AFallInterruptsTheKickAndTheRoleStandsTheRobotUpOnTheHostBackend) {
  Scheduler scheduler;
  Mcu cm5(scheduler, csbp_threads_test_firmware, "cm5");
  const Cm5CsbpReport r = run(scheduler, cm5);
  EXPECT_TRUE(r.threads_ok);
  EXPECT_TRUE(r.kick_started);
  EXPECT_GT(r.kick_progress_at_fall, 30);
  EXPECT_TRUE(r.kick_failed_fell) << "the Kick behaviour failed with the fall's reason";
  EXPECT_TRUE(r.stand_up_started);
  EXPECT_TRUE(r.recovered);
  EXPECT_TRUE(r.kicked_after) << "role " << int(r.role) << " behaviour " << int(r.behaviour) << " motion "
                              << int(r.motion) << " at " << r.now_ms_low << " ms";
  EXPECT_EQ(r.overflows, 0);
  for (int i = 0; i < kStackCount; ++i) EXPECT_LE(r.stack_used[i] + 48, r.stack_size[i]) << "stack " << i;
}

TEST(CsbpThreads, TheSameRunTwiceAndTwoCm5sSideBySide) {
  Scheduler first;
  Mcu a(first, csbp_threads_test_firmware, "cm5");
  const Cm5CsbpReport ra = run(first, a);
  Scheduler second;
  Mcu b(second, csbp_threads_test_firmware, "cm5");
  Mcu c(second, csbp_threads_test_firmware, "other");
  c.power_on();
  const Cm5CsbpReport rb = run(second, b);
  EXPECT_EQ(ra.now_ms_low, rb.now_ms_low) << "deterministic: the kick after the fall at the same millisecond";
  EXPECT_EQ(ra.kick_progress_at_fall, rb.kick_progress_at_fall);
  EXPECT_EQ(0, std::memcmp(ra.stack_used, rb.stack_used, sizeof ra.stack_used));
  EXPECT_TRUE(c.firmware_state<HostState>().report.kick_started) << "the other CM5 runs its own planner";
}

}  // namespace
