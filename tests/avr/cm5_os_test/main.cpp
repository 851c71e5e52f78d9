// The scheduler's test image for simavr (tests/simavr/cm5_os_simavr_test.cpp):
// cm5_os/os with one scenario's threads, chosen by PINA at reset, results in
// cm5_test (report.hpp). Timer1 free-running measures times (the os uses
// Timer3): at 2 MHz for sleeps, at 16 MHz for switches.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

#include "os/event.hpp"
#include "os/mutex.hpp"
#include "os/scheduler.hpp"
#include "report.hpp"

extern "C" {
__attribute__((used)) volatile Cm5TestReport cm5_test;
}

namespace {

constexpr uint16_t kStack = 128;
volatile Cm5TestReport& report = cm5_test;

void timer1_start(uint8_t clock_select) {
  TCCR1A = 0;
  TCCR1B = clock_select;
}
uint16_t now_counts() { return TCNT1; }

void keep_min_max(uint8_t min_index, uint8_t max_index, uint16_t d) {
  if (report.value[min_index] == 0 || d < report.value[min_index]) report.value[min_index] = d;
  if (d > report.value[max_index]) report.value[max_index] = d;
}

// --- preemption: two busy threads of one priority ---
void busy(void* arg) {
  uint8_t i = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(arg));
  for (;;) report.count[i] = report.count[i] + 1;
}

// --- sleep and wake ---
volatile uint16_t g_stamp;
os::ThreadId g_dozer;
os::Event g_event;
os::Event g_never;

void sleeper(void*) {
  for (uint8_t turn = 0; turn < 20; ++turn) {
    for (volatile uint16_t spin = 0; spin < turn * 100u; spin = spin + 1) {
    }  // another phase against the tick each turn
    uint16_t t0 = now_counts();
    os::sleep(10);
    keep_min_max(kSleepMinCounts, kSleepMaxCounts, static_cast<uint16_t>(now_counts() - t0));
    report.value[kSleepTurns] = static_cast<uint16_t>(turn + 1);
  }
  report.value[kIdleStackUsed] = os::stack_used(0);
  report.done = 1;
  for (;;) os::sleep(1000);
}

void dozer(void*) {
  for (;;) {
    os::sleep(os::kMaxTimeout);
    uint16_t d = static_cast<uint16_t>(now_counts() - g_stamp);
    if (d > report.value[kWakeLatencyMax]) report.value[kWakeLatencyMax] = d;
    report.count[1] = report.count[1] + 1;
  }
}

void waker(void*) {
  for (;;) {
    os::sleep(7);
    g_stamp = now_counts();
    os::wake(g_dozer);
  }
}

volatile uint16_t g_signal_stamp;
void producer(void*) {
  for (;;) {
    os::sleep(3);
    g_signal_stamp = now_counts();
    os::signal(g_event);
  }
}

void consumer(void*) {
  for (;;) {
    if (!os::wait(g_event, os::kForever)) continue;
    uint16_t d = static_cast<uint16_t>(now_counts() - g_signal_stamp);
    if (d > report.value[kEventLatencyMax]) report.value[kEventLatencyMax] = d;
    report.count[2] = report.count[2] + 1;
  }
}

void timeouter(void*) {
  uint16_t t0 = os::ticks();
  bool signalled = os::wait(g_never, 5);
  report.value[kTimeoutTicks] = static_cast<uint16_t>(os::ticks() - t0);
  report.value[kTimeoutResult] = signalled ? 1 : 0;
}

// --- priority inversion: low owns, middle hogs, high waits ---
os::Mutex g_mutex;
os::ThreadId g_low;

void low(void*) {
  os::lock(g_mutex);
  uint16_t until = static_cast<uint16_t>(os::ticks() + 5);
  while (static_cast<int16_t>(os::ticks() - until) < 0) {
    uint8_t p = os::priority(os::current());
    if (p > report.value[kLowInherited]) report.value[kLowInherited] = p;
  }
  os::unlock(g_mutex);
  for (;;) report.count[0] = report.count[0] + 1;
}

void middle(void*) {
  report.value[kMiddleBase] = os::priority(os::current());
  os::sleep(1);
  for (;;) report.count[1] = report.count[1] + 1;
}

void high(void*) {
  os::sleep(2);
  uint16_t t0 = os::ticks();
  os::lock(g_mutex);
  report.value[kHighWaitTicks] = static_cast<uint16_t>(os::ticks() - t0);
  report.value[kHighGotIt] = 1;
  os::unlock(g_mutex);
  report.value[kLowAfterUnlock] = os::priority(g_low);
  report.done = 1;
  for (;;) os::sleep(1000);
}

// --- kill ---
os::ThreadId g_victim;
os::ThreadId g_holder;
os::Mutex g_held;

void holder(void*) {
  os::lock(g_held);
  for (;;) os::sleep(os::kMaxTimeout);
}

void waiter(void*) {
  os::sleep(1);
  os::lock(g_held);
  report.value[kWaiterGotMutex] = 1;
  os::unlock(g_held);
  for (;;) os::sleep(1000);
}

void killer(void*) {
  os::sleep(5);
  os::kill(g_victim);
  report.value[kKilledCountAtKill] = static_cast<uint16_t>(report.count[0]);
  os::kill(g_holder);
  os::sleep(5);
  report.value[kKilledCountLater] = static_cast<uint16_t>(report.count[0]);
  report.value[kKilledState] = static_cast<uint16_t>(os::state(g_victim));
  report.value[kReassigned] = os::assign(g_victim, &busy, reinterpret_cast<void*>(1)) ? 1 : 0;
  os::sleep(5);
  report.done = 1;
  for (;;) os::sleep(1000);
}

// --- stack overflow: the diver between two neighbours ---
os::ThreadId g_diver;
os::ThreadId g_neighbour[2];

void neighbour(void* arg) {
  uint8_t i = static_cast<uint8_t>(reinterpret_cast<uintptr_t>(arg));
  volatile uint8_t pattern[16];  // in the outermost frame: next to the area's top
  for (uint8_t k = 0; k < sizeof pattern; ++k) pattern[k] = static_cast<uint8_t>(k * 7 + 1);
  for (;;) {
    for (uint8_t k = 0; k < sizeof pattern; ++k)
      if (pattern[k] != static_cast<uint8_t>(k * 7 + 1)) report.value[kPatternFailures] = report.value[kPatternFailures] + 1;
    report.count[i] = report.count[i] + 1;
    os::yield();
  }
}

__attribute__((noinline)) void dive(uint8_t level) {
  volatile uint8_t pad[8];
  pad[0] = level;
  report.value[kDeepestLevel] = level;
  os::yield();
  dive(static_cast<uint8_t>(level + 1));
  pad[1] = pad[0];  // keeps the frame: no tail call
}

void diver(void*) { dive(1); }

void monitor(void*) {
  os::sleep(50);
  report.value[kOverflowError] = static_cast<uint16_t>(os::error(g_diver));
  report.value[kOverflowState] = static_cast<uint16_t>(os::state(g_diver));
  report.value[kOverflowCount] = os_stack_overflows;
  report.value[kNeighbourErrors] =
      static_cast<uint16_t>(static_cast<uint8_t>(os::error(g_neighbour[0])) | static_cast<uint8_t>(os::error(g_neighbour[1])));
  report.done = 1;
  for (;;) os::sleep(1000);
}

// --- the switch's cycles ---
volatile uint16_t g_yield_stamp;
volatile os::ThreadId g_yield_from;
volatile uint16_t g_busy_stamp;
os::ThreadId g_ping[2];

// Interrupts off from the stamp to the read after yield(): yield() keeps
// SREG per thread, so the other ping, resumed inside its own yield(), reads
// TCNT1 before any tick can preempt it. (Without that, a ping preempted
// just after its yield() returned was resumed there by the tick's
// epilogue: a mixed, shorter path, which the minimum picked up: the 185
// cycles reported before.) Not in the latency scenario, which measures
// what the kernel keeps interrupts off for.
void ping(void*) {
  const bool closed = report.scenario == kScenarioSwitchCycles;
  for (;;) {
    if (closed) cli();
    g_yield_from = os::current();
    g_yield_stamp = now_counts();
    os::yield();
    uint16_t d = static_cast<uint16_t>(now_counts() - g_yield_stamp);
    if (closed) sei();
    if (g_yield_from == os::current()) continue;  // the other one is dead: no switch
    keep_min_max(kYieldMinCycles, kYieldMaxCycles, d);
    report.value[kYieldSamples] = report.value[kYieldSamples] + 1;
  }
}

void stamper(void*) {
  for (;;) g_busy_stamp = now_counts();
}

void woken(void*) {
  os::sleep(25);
  for (;;) {
    os::sleep(1);
    uint16_t d = static_cast<uint16_t>(now_counts() - g_busy_stamp);
    keep_min_max(kPreemptMinCycles, kPreemptMaxCycles, d);
    report.value[kPreemptSamples] = report.value[kPreemptSamples] + 1;
  }
}

void irq_latency_start();

void switch_controller(void*) {
  // The first thread to run: main()'s set-up (painting the stacks with
  // interrupts off) is not measured.
  if (report.scenario == kScenarioIrqLatency) irq_latency_start();
  os::sleep(20);
  os::kill(g_ping[0]);
  os::kill(g_ping[1]);
  os::sleep(30);
  report.done = 1;
  for (;;) os::sleep(1000);
}

// --- interrupt latency: how long interrupts are kept off ---
// Timer1 in CTC mode, a compare every 1009 cycles: a period prime to the
// tick's 16000 cycles, so the compare falls on every phase of the tick, the
// yields and the sleeps in turn (19-cycle steps over the run), and long
// enough that the handler takes under 10 % of the CPU. TCNT1 counts from 0
// at the match, so the handler's read of it is its latency. (simavr keeps
// OCR1A writes in normal mode to the next overflow: a moving OCR1A does
// not work there.) The threads' own Timer1 stamps wrap then: this
// scenario does not report them.
constexpr uint16_t kIrqPeriod = 1009;

void irq_latency_start() {
  TCCR1B = 0;
  TCNT1 = 0;
  OCR1A = kIrqPeriod - 1;
  TIFR = 1 << OCF1A;
  TIMSK |= 1 << OCIE1A;
  TCCR1B = (1 << WGM12) | (1 << CS10);  // CTC on OCR1A, clk/1
}

void* as_arg(uint8_t i) { return reinterpret_cast<void*>(static_cast<uintptr_t>(i)); }

}  // namespace

int main() {
  report.scenario = PINA;  // DDRA is 0 from reset (a write would drop simavr's pin levels)
  os::init();
  switch (report.scenario) {
    case kScenarioPreemption:
      os::create(&busy, as_arg(0), 2, kStack);
      os::create(&busy, as_arg(1), 2, kStack);
      break;
    case kScenarioSleepWake:
      timer1_start(1 << CS11);  // 2 MHz
      os::create(&sleeper, nullptr, 1, kStack);
      g_dozer = os::create(&dozer, nullptr, 3, kStack);
      os::create(&waker, nullptr, 2, kStack);
      os::create(&producer, nullptr, 2, kStack);
      os::create(&consumer, nullptr, 3, kStack);
      os::create(&timeouter, nullptr, 5, kStack);
      break;
    case kScenarioMutexInheritance:
      os::create(&high, nullptr, 3, kStack);
      os::create(&middle, nullptr, 2, kStack);
      g_low = os::create(&low, nullptr, 1, kStack);
      break;
    case kScenarioKill:
      g_victim = os::create(&busy, as_arg(0), 2, kStack);
      g_holder = os::create(&holder, nullptr, 3, kStack);
      os::create(&waiter, nullptr, 4, kStack);
      os::create(&killer, nullptr, 5, kStack);
      break;
    case kScenarioStackOverflow:
      g_neighbour[0] = os::create(&neighbour, as_arg(0), 2, kStack);
      g_diver = os::create(&diver, nullptr, 2, kStack);
      g_neighbour[1] = os::create(&neighbour, as_arg(1), 2, kStack);
      os::create(&monitor, nullptr, 3, kStack);
      break;
    case kScenarioSwitchCycles:
      timer1_start(1 << CS10);  // 16 MHz
      g_ping[0] = os::create(&ping, nullptr, 2, kStack);
      g_ping[1] = os::create(&ping, nullptr, 2, kStack);
      os::create(&stamper, nullptr, 1, kStack);
      os::create(&woken, nullptr, 3, kStack);
      os::create(&switch_controller, nullptr, 4, kStack);
      break;
    case kScenarioIrqLatency:  // Timer1 from the first thread on (irq_latency_start)
      g_ping[0] = os::create(&ping, nullptr, 2, kStack);
      g_ping[1] = os::create(&ping, nullptr, 2, kStack);
      os::create(&stamper, nullptr, 1, kStack);
      os::create(&woken, nullptr, 3, kStack);
      os::create(&switch_controller, nullptr, 4, kStack);
      break;
    default:
      break;
  }
  os::start();
}

// Only kScenarioIrqLatency enables it. Runs on the interrupted thread's stack.
ISR(TIMER1_COMPA_vect) {
  uint16_t late = TCNT1;
  keep_min_max(kIrqLatencyMinCycles, kIrqLatencyMaxCycles, late);
  report.value[kIrqSamples] = report.value[kIrqSamples] + 1;
}
