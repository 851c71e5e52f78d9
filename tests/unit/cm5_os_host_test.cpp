// cm5_os's kernel on its host port (os/host): the same os/*.cpp as on the
// ATmega128, each thread a coroutine stepped by a simulated MCU in simulated
// time. One scenario per power-on, chosen by g_scenario; results in the
// MCU's own Report (read through Mcu::firmware_state).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "mcu/host/mcu.hpp"
#include "os/event.hpp"
#include "os/kernel.hpp"
#include "os/mutex.hpp"
#include "os/scheduler.hpp"
#include "os_firmware.hpp"

namespace {

using mcu::host::kMs;
using mcu::host::kUs;
using mcu::host::Mcu;
using mcu::host::Scheduler;
using mcu::host::Time;

enum Scenario : uint8_t { kPreemption = 1, kSleepWake, kKill, kMutexContention, kInversion, kOverflow, kInterrupt };
Scenario g_scenario;  // read at init, as the AVR test image reads PINA

struct Report {
  uint32_t count[4];
  Time stamp[8];
  int32_t value[16];
  uint8_t inside;       // threads inside the critical section now
  uint8_t most_inside;  // the most seen at once
  uint64_t trace;       // FNV-1a of (time, thread) at every step
  os::ThreadId id[6];
  os::Event event;
  os::Event never;
  os::Mutex mutex;
  os::Event many[6];
  uint8_t isr_accepted;  // signal_from_isr calls that were queued
  uint8_t isr_refused;
  bool done;
};
Report& report() { return mcu::instance<Report>(); }
Time now() { return Mcu::current().scheduler().now(); }
void trace(uint8_t what) {
  Report& r = report();
  uint64_t h = r.trace == 0 ? 1469598103934665603ull : r.trace;
  uint64_t t = static_cast<uint64_t>(now());
  for (int i = 0; i < 8; ++i) h = (h ^ ((t >> (8 * i)) & 0xFF)) * 1099511628211ull;
  r.trace = (h ^ what) * 1099511628211ull;
}
uint8_t arg_index(void* arg) { return static_cast<uint8_t>(reinterpret_cast<uintptr_t>(arg)); }
void* index_arg(uint8_t i) { return reinterpret_cast<void*>(static_cast<uintptr_t>(i)); }

// --- preemption: two busy threads of one priority, a higher one waking every 5 ms ---
void spinner(void* arg) {
  uint8_t i = arg_index(arg);
  for (;;) {
    os::busy(37);  // work the tick preempts in the middle of
    report().count[i] = report().count[i] + 1;
    trace(i);
  }
}
void periodic(void*) {
  for (int n = 0; n < 20; ++n) {
    os::sleep(5);
    Time late = now() % kMs;  // a tick falls on whole ms (the clock's phase is 0)
    if (late > report().value[0]) report().value[0] = static_cast<int32_t>(late);
    report().count[2] = report().count[2] + 1;
    trace(2);
  }
  report().done = true;
}

// --- sleep, wake, events ---
void sleeper(void*) {
  Report& r = report();
  r.value[0] = INT32_MAX;
  for (int turn = 0; turn < 10; ++turn) {
    os::busy(static_cast<uint16_t>(turn * 97));  // another phase against the tick each turn
    Time t0 = now();
    os::sleep(10);
    int32_t us = static_cast<int32_t>((now() - t0) / kUs);
    if (us < r.value[0]) r.value[0] = us;
    if (us > r.value[1]) r.value[1] = us;
  }
  // wait(event, 5) with nobody signalling: false after 4-5 ms
  Time t0 = now();
  r.value[2] = os::wait(r.never, 5) ? 1 : 0;
  r.value[3] = static_cast<int32_t>((now() - t0) / kUs);
  r.done = true;
  for (;;) os::sleep(1000);
}
void dozer(void*) {  // priority 3: sleeps "for ever", woken by the waker
  for (;;) {
    os::sleep(30000);
    report().stamp[1] = now();
    report().count[1] = report().count[1] + 1;
    os::wait(report().event, os::kForever);
    report().stamp[3] = now();
    report().count[2] = report().count[2] + 1;
  }
}
void waker(void*) {  // priority 2
  os::sleep(3);
  os::busy(250);
  report().stamp[0] = now();
  report().value[4] = os::wake(report().id[1]) ? 1 : 0;  // dozer runs before this returns
  report().value[5] = report().count[1] == 1 ? 1 : 0;
  report().value[6] = os::wake(report().id[1]) ? 1 : 0;  // not sleeping now: false
  os::busy(100);
  report().stamp[2] = now();
  os::signal(report().event);
  report().value[7] = report().count[2] == 1 ? 1 : 0;
  for (;;) os::sleep(1000);
}

// --- kill and assign ---
void worker(void* arg) {
  for (;;) {
    os::busy(50);
    report().count[arg_index(arg)] = report().count[arg_index(arg)] + 1;
  }
}
void owner(void*) {
  os::lock(report().mutex);
  for (;;) os::busy(100);  // keeps the mutex until killed
}
void waiter(void*) {
  os::sleep(2);
  os::lock(report().mutex);  // blocks: owner has it
  report().value[3] = 1;
  os::unlock(report().mutex);
  for (;;) os::sleep(1000);
}
void reassigned(void*) {
  report().value[4] = 1;
  report().count[3] = report().count[3] + 1;
}
void killer(void*) {
  Report& r = report();
  os::sleep(5);
  os::kill(r.id[0]);
  r.value[0] = static_cast<int32_t>(r.count[0]);
  r.value[2] = static_cast<int32_t>(os::state(r.id[0]));
  os::kill(r.id[1]);  // the owner: its waiter gets the mutex
  os::sleep(5);
  r.value[1] = static_cast<int32_t>(r.count[0]);
  r.value[5] = os::assign(r.id[0], &reassigned, nullptr) ? 1 : 0;
  r.value[6] = os::assign(r.id[2], &reassigned, nullptr) ? 1 : 0;  // the waiter is not dormant: false
  os::sleep(2);
  r.done = true;
  for (;;) os::sleep(1000);
}

// --- contention: three equal threads on one mutex ---
void contender(void* arg) {
  Report& r = report();
  for (;;) {
    os::lock(r.mutex);
    r.inside = static_cast<uint8_t>(r.inside + 1);
    if (r.inside > r.most_inside) r.most_inside = r.inside;
    os::busy(700);  // the tick falls inside the section: the others must wait
    r.inside = static_cast<uint8_t>(r.inside - 1);
    r.count[arg_index(arg)] = r.count[arg_index(arg)] + 1;
    os::unlock(r.mutex);
    os::busy(200);
  }
}

// --- priority inversion: low owns, middle hogs, high waits ---
void low(void*) {
  Report& r = report();
  os::lock(r.mutex);
  os::busy(5000);  // a 5 ms section; high asks in the middle of it
  r.value[1] = os::priority(os::current());  // inherited
  os::unlock(r.mutex);
  r.value[2] = os::priority(os::current());  // back to its own
  for (;;) os::sleep(1000);
}
void middle(void*) {
  os::sleep(1);
  for (int n = 0; n < 100; ++n) {  // hogs the CPU for 10 ms
    os::busy(100);
    report().count[1] = report().count[1] + 1;
  }
}
void high(void*) {
  Report& r = report();
  os::sleep(2);
  Time asked = now();
  os::lock(r.mutex);
  r.value[0] = static_cast<int32_t>((now() - asked) / kUs);
  r.value[3] = 1;
  os::unlock(r.mutex);
  r.done = true;
  for (;;) os::sleep(1000);
}

// --- stack overflow: a recursion that yields at every level ---
int dive(int level) {
  volatile uint8_t frame[200];
  frame[0] = static_cast<uint8_t>(level);
  report().value[4] = level;
  os::yield();
  if (level > 100000) return frame[0];  // never: the kernel stops it first
  return dive(level + 1) + frame[0];
}
void diver(void*) { dive(0); }
void neighbour(void* arg) {
  volatile uint32_t pattern[16];
  for (int i = 0; i < 16; ++i) pattern[i] = 0xC0FFEE00u + static_cast<uint32_t>(i);
  for (;;) {
    os::yield();
    for (int i = 0; i < 16; ++i)
      if (pattern[i] != 0xC0FFEE00u + static_cast<uint32_t>(i)) report().value[3] = report().value[3] + 1;
    report().count[arg_index(arg)] = report().count[arg_index(arg)] + 1;
    os::busy(50);
  }
}

// --- interrupts that wake threads: the receive interrupt signals ---
void listener(void*) {
  for (;;) {
    os::wait(report().event, os::kForever);
    report().count[0] = report().count[0] + 1;
    report().stamp[report().count[0] & 7] = now();
  }
}
void background(void*) {
  for (;;) {
    os::busy(50);
    report().count[1] = report().count[1] + 1;
  }
}

void setup() {
  os::init();
  Report& r = report();
  switch (g_scenario) {
    case kPreemption:
      os::create(&spinner, index_arg(0), 1, 96);
      os::create(&spinner, index_arg(1), 1, 96);
      os::create(&periodic, nullptr, 4, 96);
      break;
    case kSleepWake:
      os::create(&sleeper, nullptr, 1, 96);
      r.id[1] = os::create(&dozer, nullptr, 3, 96);
      os::create(&waker, nullptr, 2, 96);
      break;
    case kKill:
      r.id[0] = os::create(&worker, index_arg(0), 1, 96);
      r.id[1] = os::create(&owner, nullptr, 1, 96);
      r.id[2] = os::create(&waiter, nullptr, 2, 96);
      os::create(&killer, nullptr, 4, 96);
      break;
    case kMutexContention:
      for (uint8_t i = 0; i < 3; ++i) os::create(&contender, index_arg(i), 2, 96);
      break;
    case kInversion:
      os::create(&low, nullptr, 1, 96);
      os::create(&middle, nullptr, 2, 96);
      os::create(&high, nullptr, 3, 96);
      break;
    case kInterrupt:
      os::create(&listener, nullptr, 3, 96);
      os::create(&background, nullptr, 1, 96);
      break;
    case kOverflow:
      os::create(&neighbour, index_arg(0), 1, 96);
      r.id[1] = os::create(&diver, nullptr, 1, 96);
      os::create(&neighbour, index_arg(2), 1, 96);
      break;
  }
}

// The receive interrupt's handler: byte n signals the listener's event n
// times (1, 2), or 5 distinct events at once (5: one more than the queue).
void on_byte(uint8_t byte) {
  Report& r = report();
  auto count = [&](bool queued) {
    if (queued) r.isr_accepted = static_cast<uint8_t>(r.isr_accepted + 1);
    else r.isr_refused = static_cast<uint8_t>(r.isr_refused + 1);
  };
  if (byte == 5) {
    for (int i = 0; i < 5; ++i) count(os::signal_from_isr(r.many[i]));
    return;
  }
  for (uint8_t i = 0; i < byte; ++i) count(os::signal_from_isr(r.event));
}

}  // namespace

CM5_FIRMWARE(cm5_os_host_test, setup, on_byte)

namespace {

class Cm5OsHost : public ::testing::Test {
 protected:
  Mcu& boot(Scenario scenario) {
    g_scenario = scenario;
    cm5 = std::make_unique<Mcu>(scheduler, cm5_os_host_test_firmware, "cm5");
    cm5->power_on();
    return *cm5;
  }
  void run_for(Time t) { scheduler.run_until(scheduler.now() + t); }
  Report& r() { return cm5->firmware_state<Report>(); }
  os::host::Counters counters() { return os::host::counters(*cm5); }

  Scheduler scheduler;
  std::unique_ptr<Mcu> cm5;
};

TEST_F(Cm5OsHost, PreemptionSharesTheCpuAndAHigherThreadRunsAtItsTick) {
  boot(kPreemption);
  run_for(120 * kMs);
  EXPECT_TRUE(r().done);
  EXPECT_EQ(r().count[2], 20u);
  EXPECT_EQ(r().value[0], 0) << "the woken thread ran at its tick, not later";
  uint32_t a = r().count[0], b = r().count[1];
  // Two threads of 37 us steps share 120 ms: about 1600 steps each.
  EXPECT_GT(a, 1400u);
  EXPECT_GT(b, 1250u);
  // Not half and half: at every 5th tick the higher thread runs and, when
  // it sleeps, the round robin goes on after it, at the first spinner
  // (the same on the AVR): 3/5 and 2/5 of those slices.
  double share = static_cast<double>(a) / (a + b);
  EXPECT_NEAR(share, 0.58, 0.04) << a << " vs " << b;
  EXPECT_NEAR(a + b, 120000 / 37, 10) << "busy() charges exactly its time";
  EXPECT_GE(counters().switches, 120u);  // a rotation a tick, and the periodic thread's
  EXPECT_EQ(counters().idle_sleeps, 0u);   // never idle with busy threads
}

TEST_F(Cm5OsHost, SleepWakeAndTimeoutsKeepTheirTimes) {
  boot(kSleepWake);
  run_for(200 * kMs);
  ASSERT_TRUE(r().done);
  EXPECT_GE(r().value[0], 9000) << "sleep(10) returns at the 10th tick from now";
  EXPECT_LE(r().value[1], 10000);
  EXPECT_LT(r().value[0], r().value[1]) << "the phases differ";
  EXPECT_EQ(r().value[2], 0) << "the wait timed out";
  EXPECT_GE(r().value[3], 4000);
  EXPECT_LE(r().value[3], 5000);
  EXPECT_EQ(r().value[4], 1);
  EXPECT_EQ(r().value[5], 1) << "the higher woken thread ran before wake() returned";
  EXPECT_EQ(r().value[6], 0) << "wake() of a thread that is not asleep";
  EXPECT_EQ(r().stamp[1], r().stamp[0]) << "kernel calls take no simulated time";
  EXPECT_EQ(r().value[7], 1) << "signal() ran the higher waiter at once";
  EXPECT_EQ(r().stamp[3], r().stamp[2]);
  EXPECT_GT(counters().idle_sleeps, 100u) << "with every thread asleep the idle thread waits";
}

TEST_F(Cm5OsHost, KillStopsAThreadHandsOverItsMutexAndAssignReusesTheSlot) {
  boot(kKill);
  run_for(30 * kMs);
  ASSERT_TRUE(r().done);
  EXPECT_GT(r().value[0], 0);
  EXPECT_EQ(r().value[1], r().value[0]) << "a killed thread does not run";
  EXPECT_EQ(r().value[2], static_cast<int32_t>(os::State::kDormant));
  EXPECT_EQ(r().value[3], 1) << "the killed owner's waiter got the mutex";
  EXPECT_EQ(r().value[5], 1);
  EXPECT_EQ(r().value[6], 0);
  EXPECT_EQ(r().value[4], 1) << "the new task ran";
  EXPECT_EQ(r().count[3], 1u) << "and ended";
}

TEST_F(Cm5OsHost, AContendedMutexLetsOneThreadInAtATimeAndEveryoneProgresses) {
  boot(kMutexContention);
  run_for(100 * kMs);
  EXPECT_EQ(r().most_inside, 1);
  uint32_t total = r().count[0] + r().count[1] + r().count[2];
  EXPECT_GT(total, 100u);  // 100 ms of 0.9 ms turns, each mostly in the section
  for (int i = 0; i < 3; ++i) EXPECT_GT(r().count[i], total / 5) << "thread " << i << " starved";
}

TEST_F(Cm5OsHost, PriorityInheritanceBoundsTheHighThreadsWait) {
  boot(kInversion);
  run_for(40 * kMs);
  ASSERT_TRUE(r().done) << "no deadlock: the high thread got the mutex";
  EXPECT_EQ(r().value[3], 1);
  // low's section: 5 ms of its CPU time from 0, middle's from 1 ms to 2 ms
  // in between; high asks at 2 ms and owns it when low's 4 ms left are done
  // (without inheritance middle's 10 ms would come first).
  EXPECT_GE(r().value[0], 3900);
  EXPECT_LE(r().value[0], 4100);
  EXPECT_EQ(r().value[1], 3) << "the owner ran at the waiter's priority";
  EXPECT_EQ(r().value[2], 1) << "and is back to its own after unlock";
  EXPECT_EQ(r().count[1], 100u) << "the middle hog ran";
}

TEST_F(Cm5OsHost, StackOverflowIsCaughtAndTheNeighboursRunOn) {
  Mcu& cm5 = boot(kOverflow);
  run_for(50 * kMs);
  const os::Thread& diver = cm5.firmware_state<os::kernel::ThreadTable>().entry[r().id[1]];
  EXPECT_EQ(diver.state, os::State::kStopped);
  EXPECT_EQ(diver.error, os::Error::kStackOverflow);
  EXPECT_EQ(counters().stack_overflows, 1);
  // 96 target bytes are 24 KB here, 8 KB of them the reserve; 200-byte frames.
  EXPECT_GT(r().value[4], 40);
  EXPECT_LT(r().value[4], 120);
  EXPECT_EQ(r().value[3], 0) << "the neighbours' frames intact";
  EXPECT_GT(r().count[0], 100u);
  EXPECT_GT(r().count[2], 100u);
  uint32_t c0 = r().count[0];
  run_for(10 * kMs);
  EXPECT_GT(r().count[0], c0) << "still running";
}

// A receive interrupt's signal is deferred to the kernel and applied at the
// interrupt's exit: the waiter runs at that instant, ahead of the busy
// lower thread, not at the next tick; two signals in one interrupt count
// twice; a fifth event in one interrupt finds the queue full and is refused.
TEST_F(Cm5OsHost, AnInterruptsSignalsWakeTheirThreadAtItsExit) {
  Mcu& cm5 = boot(kInterrupt);
  run_for(2 * kMs + 300 * kUs);  // between ticks
  ASSERT_EQ(r().count[0], 0u);
  Time at = scheduler.now();
  cm5.frame_received(1, true);  // the receive interrupt, now
  EXPECT_EQ(r().count[0], 1u);
  EXPECT_EQ(r().stamp[1], at) << "woken at the interrupt's exit";
  run_for(300 * kUs);
  cm5.frame_received(2, true);
  EXPECT_EQ(r().count[0], 3u) << "two signals: a wake and one kept";
  EXPECT_EQ(r().isr_accepted, 3);
  cm5.frame_received(5, true);
  EXPECT_EQ(r().isr_accepted, 3 + 4);
  EXPECT_EQ(r().isr_refused, 1) << "the queue holds kMaxDeferred";
  EXPECT_EQ(cm5.firmware_state<os::kernel::Kernel>().deferred_lost, 1);
  run_for(2 * kMs);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r().many[i].pending, 1) << "no waiter: kept for the next wait";
  EXPECT_EQ(r().many[4].pending, 0);
  EXPECT_GT(r().count[1], 50u) << "the lower thread ran in between";
}

// The same scenario twice gives the same run, step for step; and two CM5s
// in one process are two independent kernels.
TEST_F(Cm5OsHost, TwoRunsAreIdenticalAndTwoCm5sAreIndependent) {
  boot(kPreemption);
  run_for(60 * kMs);
  Report first = r();
  uint32_t first_switches = counters().switches;
  uint64_t first_events = scheduler.events_run();

  Scheduler again;
  g_scenario = kPreemption;
  Mcu repeat(again, cm5_os_host_test_firmware, "cm5");
  repeat.power_on();
  g_scenario = kMutexContention;
  Mcu other(again, cm5_os_host_test_firmware, "other");  // a second CM5 beside it
  other.power_on();
  again.run_until(60 * kMs);
  Report& second = repeat.firmware_state<Report>();
  EXPECT_NE(first.trace, 0u);
  EXPECT_EQ(second.trace, first.trace);
  EXPECT_EQ(std::memcmp(second.count, first.count, sizeof first.count), 0);
  EXPECT_EQ(os::host::counters(repeat).switches, first_switches);
  EXPECT_GT(again.events_run(), first_events) << "the other CM5 ran too";
  EXPECT_EQ(other.firmware_state<Report>().most_inside, 1);
  EXPECT_GT(other.firmware_state<Report>().count[0], 10u);
}

}  // namespace
