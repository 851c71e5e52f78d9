// cm5_os's scheduler on the ATmega128 in simavr: the test image
// build/avr/cm5_os_test.elf (tests/avr/cm5_os_test/main.cpp), one scenario
// per power-on chosen by port A's pins, its results read from RAM at the
// address avr-nm gives for cm5_test (tests/avr/cm5_os_test/report.hpp).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "tests/avr/cm5_os_test/report.hpp"

namespace {

using host::simavr::AvrChip;
using mcu::host::kMs;
using mcu::host::Time;

// os::State and os::Error (cm5_os/os/thread.hpp) as numbers.
constexpr uint16_t kStateDormant = 0, kStateStopped = 5;
constexpr uint16_t kErrorStackOverflow = 1;
constexpr double kCyclesPerTick = 16000;  // 1 kHz at 16 MHz

class Cm5OsSimavr : public ::testing::Test {
 protected:
  void boot(Cm5Scenario scenario) {
    std::string elf = host::simavr::avr_image_dir() + "/cm5_os_test.elf";
    symbols = host::simavr::data_symbols(elf);
    ASSERT_TRUE(symbols.count("cm5_test")) << "no cm5_test in " << elf;
    chip = std::make_unique<AvrChip>(scheduler, elf, "cm5");
    chip->power_on();
    // At cycle 0, before main() reads PINA. (Levels set before power_on do
    // not reach PINA on this first reset: simavr filters the re-raise.)
    for (uint8_t bit = 0; bit < 8; ++bit) chip->set_input_pin('A', bit, (scenario >> bit) & 1);
  }
  void run_for(Time t) { scheduler.run_until(scheduler.now() + t); }
  uint16_t u16(uint16_t address) const { return static_cast<uint16_t>(chip->data(address) | chip->data(address + 1) << 8); }
  uint32_t u32(uint16_t address) const { return u16(address) | static_cast<uint32_t>(u16(address + 2)) << 16; }
  uint16_t report_at(size_t offset) const { return static_cast<uint16_t>(symbols.at("cm5_test") + offset); }
  uint32_t count(int i) const { return u32(report_at(offsetof(Cm5TestReport, count) + 4 * i)); }
  uint16_t value(Cm5Value v) const { return u16(report_at(offsetof(Cm5TestReport, value) + 2 * v)); }
  bool done() const { return chip->data(report_at(offsetof(Cm5TestReport, done))) != 0; }
  uint8_t scenario() const { return chip->data(report_at(offsetof(Cm5TestReport, scenario))); }
  uint32_t symbol_u32(const char* name) const { return u32(symbols.at(name)); }
  uint8_t symbol_u8(const char* name) const { return chip->data(symbols.at(name)); }

  mcu::host::Scheduler scheduler;
  std::unique_ptr<AvrChip> chip;
  std::map<std::string, uint16_t> symbols;
};

// Two busy threads of one priority never yield: only the tick's round robin
// lets both run, about half the CPU each, a switch a millisecond.
TEST_F(Cm5OsSimavr, PreemptionSharesTheCpuBetweenBusyThreads) {
  boot(kScenarioPreemption);
  run_for(50 * kMs);
  EXPECT_EQ(chip->mcu_name(), "atmega128");
  EXPECT_EQ(scenario(), kScenarioPreemption);
  uint32_t a0 = count(0), b0 = count(1), switches0 = symbol_u32("os_switches");
  run_for(100 * kMs);
  uint32_t a = count(0) - a0, b = count(1) - b0, switches = symbol_u32("os_switches") - switches0;
  EXPECT_GT(a, 10000u);
  EXPECT_GT(b, 10000u);
  double share = static_cast<double>(a) / (a + b);
  EXPECT_GT(share, 0.4) << a << " vs " << b;
  EXPECT_LT(share, 0.6) << a << " vs " << b;
  EXPECT_GE(switches, 98u);  // one per tick
  EXPECT_LE(switches, 102u);
  EXPECT_EQ(symbol_u32("os_idle_sleeps"), 0u);  // never idle with busy threads
  EXPECT_EQ(chip->sleep_cycles(), 0u);
}

// sleep(10) returns at the 10th tick: 9 to 10 ms later whatever the phase;
// wake() and signal() run the higher woken thread at once; a wait times out
// after its ticks; with every thread asleep the idle thread sleeps the CPU.
TEST_F(Cm5OsSimavr, SleepAndWakeKeepTheirTimes) {
  boot(kScenarioSleepWake);
  run_for(250 * kMs);
  ASSERT_TRUE(done()) << "turns " << value(kSleepTurns);
  const double us_per_count = 0.5;  // Timer1 at 2 MHz
  EXPECT_GE(value(kSleepMinCounts) * us_per_count, 9000.0);
  EXPECT_LE(value(kSleepMaxCounts) * us_per_count, 10050.0);
  EXPECT_GT(count(1), 25u);  // woken by another thread every 7 ms
  EXPECT_LT(value(kWakeLatencyMax) * us_per_count, 50.0);
  EXPECT_GT(count(2), 60u);  // an event every 3 ms
  EXPECT_LT(value(kEventLatencyMax) * us_per_count, 50.0);
  EXPECT_EQ(value(kTimeoutResult), 0);
  EXPECT_GE(value(kTimeoutTicks), 5);
  EXPECT_LE(value(kTimeoutTicks), 6);
  EXPECT_GT(symbol_u32("os_idle_sleeps"), 200u);
  // The idle thread's stack: its own few bytes and the preemptions on top,
  // which the 48-byte reserve (os/config.hpp) must cover.
  std::printf("RESULT cm5_os.idle_stack_bytes %u bytes\n", value(kIdleStackUsed));
  EXPECT_GT(value(kIdleStackUsed), 30);
  EXPECT_LE(value(kIdleStackUsed), 48 + 8);
  double asleep = static_cast<double>(chip->sleep_cycles()) / chip->cycles();
  EXPECT_GT(asleep, 0.8) << "CPU asleep " << asleep * 100 << " %";
}

// Priority inversion: the low thread owns the mutex, a middle one hogs the
// CPU, the high one asks. Inheritance runs the owner at the high priority
// (over the middle hog) until it unlocks and hands over: the high thread
// owns it when the low one's 5 ticks of work end. Without inheritance it
// would wait forever.
TEST_F(Cm5OsSimavr, MutexInheritanceBoundsTheHighThreadsWait) {
  boot(kScenarioMutexInheritance);
  run_for(20 * kMs);
  ASSERT_TRUE(done()) << "the high thread never got the mutex";
  EXPECT_EQ(value(kHighGotIt), 1);
  EXPECT_GE(value(kHighWaitTicks), 2);
  EXPECT_LE(value(kHighWaitTicks), 4);
  EXPECT_EQ(value(kLowInherited), 3);   // the high thread's priority
  EXPECT_EQ(value(kLowAfterUnlock), 1);  // back to its own
  EXPECT_EQ(value(kMiddleBase), 2);
  EXPECT_GT(count(1), 1000u);  // the middle thread ran meanwhile
}

// kill() stops a busy thread for good and hands a killed owner's mutex to
// its waiter; assign() gives the dead thread's slot and stack a new task.
TEST_F(Cm5OsSimavr, KillStopsAThreadAndReleasesItsMutex) {
  boot(kScenarioKill);
  run_for(30 * kMs);
  ASSERT_TRUE(done());
  EXPECT_GT(value(kKilledCountAtKill), 100);
  EXPECT_EQ(value(kKilledCountLater), value(kKilledCountAtKill));
  EXPECT_EQ(static_cast<uint16_t>(count(0)), value(kKilledCountAtKill));
  EXPECT_EQ(value(kKilledState), kStateDormant);
  EXPECT_EQ(value(kWaiterGotMutex), 1);
  EXPECT_EQ(value(kReassigned), 1);
  uint32_t second = count(1);
  EXPECT_GT(second, 100u);
  run_for(5 * kMs);
  EXPECT_GT(count(1), second);  // the new task runs
}

// A thread recursing without end is stopped at a switch, when its stack
// pointer reaches the preemption reserve above its canary, and reported;
// the threads whose stacks lie below and above it run on, their stack
// data intact.
TEST_F(Cm5OsSimavr, StackOverflowIsCaughtWithoutHarmingNeighbours) {
  boot(kScenarioStackOverflow);
  run_for(60 * kMs);
  ASSERT_TRUE(done());
  EXPECT_EQ(value(kOverflowError), kErrorStackOverflow);
  EXPECT_EQ(value(kOverflowState), kStateStopped);
  EXPECT_EQ(value(kOverflowCount), 1);
  EXPECT_EQ(symbol_u8("os_stack_overflows"), 1);
  EXPECT_GE(value(kDeepestLevel), 3);  // dive() saves the registers yield() clobbers: about 26 bytes a level
  EXPECT_LT(value(kDeepestLevel), 20);
  EXPECT_EQ(value(kPatternFailures), 0);
  EXPECT_EQ(value(kNeighbourErrors), 0);
  uint32_t n0 = count(0), n1 = count(1);
  run_for(10 * kMs);
  EXPECT_GT(count(0), n0 + 100);
  EXPECT_GT(count(1), n1 + 100);
  EXPECT_EQ(value(kPatternFailures), 0);
  std::printf("overflow caught at recursion level %u\n", value(kDeepestLevel));
  EXPECT_GT(chip->stack_margin(), 0);
}

// The cycles, measured on the image's own Timer1 at 16 MHz. yield(): one
// thread's timer read before yield() to the other's after its yield()
// returned: the scheduler's pick, the canary check and the 89-cycle
// os_context_switch. Preemption: a busy thread's last timer read to the
// higher thread woken by the tick: the interrupt, the sleep bookkeeping of
// every thread, the pick and both halves of the switch.
TEST_F(Cm5OsSimavr, ContextSwitchCycles) {
  boot(kScenarioSwitchCycles);
  run_for(55 * kMs);
  ASSERT_TRUE(done());
  EXPECT_GT(value(kYieldSamples), 500);
  EXPECT_GT(value(kPreemptSamples), 20);
  uint16_t yield_min = value(kYieldMinCycles), preempt_min = value(kPreemptMinCycles);
  std::printf("RESULT cm5_os.yield_switch_cycles %u cycles (max %u)\n", yield_min, value(kYieldMaxCycles));
  std::printf("RESULT cm5_os.preempt_switch_cycles %u cycles (max %u)\n", preempt_min, value(kPreemptMaxCycles));
  EXPECT_GT(yield_min, 25);  // at least os_switch_raw itself
  EXPECT_LT(yield_min, 130);  // 119 in assembly (261 in C; docs/cm5_os.md, Cycles)
  EXPECT_GT(preempt_min, yield_min);
  EXPECT_LT(value(kPreemptMaxCycles), 1200);
  (void)kCyclesPerTick;
}

// How long an interrupt waits: a Timer1 compare every 1009 cycles (CTC)
// under the switch scenario's yields, sleeps, kills and preemptions, its
// handler's read of TCNT1 (counted from the match). At 1 Mbps the USART has two bytes of buffer, 320
// cycles: a receive interrupt must never wait that long (the bus master,
// thesis 4.1.2: the CM5 talks to the servos over the 1 Mbps bus).
TEST_F(Cm5OsSimavr, InterruptLatencyIsMeasuredAndBounded) {
  boot(kScenarioIrqLatency);
  run_for(55 * kMs);
  ASSERT_TRUE(done());
  EXPECT_GT(value(kIrqSamples), 800);  // 55 ms / 1009 cycles: 872
  EXPECT_GT(value(kYieldSamples), 500);  // the yields and preemptions ran under it
  EXPECT_GT(value(kPreemptSamples), 20);
  uint16_t min = value(kIrqLatencyMinCycles), max = value(kIrqLatencyMaxCycles);
  std::printf("RESULT cm5_os.irq_latency_cycles %u cycles (max %u, held off at most %u)\n", min, max, max - min);
  EXPECT_GT(min, 4);  // the response and the handler's own entry
  // Under two USART bytes at 1 Mbps (320 cycles): the kernel call's window
  // between its bookkeeping and its switch is two instructions, which
  // simavr takes an interrupt in (docs/cm5_os.md, Tick): 248 measured.
  EXPECT_LT(max, 320);
}

}  // namespace
