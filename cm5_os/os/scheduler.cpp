// The scheduler (thesis 4.1.2, fig. 4.3): the static thread table, the
// stack pool, picking the next thread, sleep, wake, assign, kill.
#include "scheduler.hpp"

#include "event.hpp"
#include "idle.hpp"
#include "kernel.hpp"
#include "mcu/hal/system.hpp"

namespace os {
namespace kernel {

static_assert(kMaxThreads <= 8 && kMaxPriority <= 7, "the masks are 8 bits");
// A byte's lowest and highest set bit (0 for none), in flash: 512 bytes of
// the 128 KB for a pick without loops.
const uint8_t kLowestBit[256] MCU_FLASH = {
    0, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    5, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    6, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    5, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    7, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    5, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    6, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
    5, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0, 4, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0,
};
const uint8_t kHighestBit[256] MCU_FLASH = {
    0, 0, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4,
    5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
    6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6,
    6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
};
const uint8_t kBit[8] MCU_FLASH = {1, 2, 4, 8, 16, 32, 64, 128};

namespace {

inline __attribute__((always_inline)) uint8_t lowest_bit_index(uint8_t m) { return mcu::flash_read(&kLowestBit[m]); }
inline __attribute__((always_inline)) uint8_t highest_bit_index(uint8_t m) { return mcu::flash_read(&kHighestBit[m]); }
inline __attribute__((always_inline)) uint8_t bit_of(uint8_t i) { return mcu::flash_read(&kBit[i]); }

// Fixed priorities, round robin among equals: of the highest ready level,
// the next thread after the running one in table order (cyclically) wins;
// without rotation the running thread is kept unless beaten. The same
// choice as a scan of the table from the running thread on.
inline __attribute__((always_inline)) Thread* pick(Kernel& k, bool rotate, uint8_t* to_bit) {
  uint8_t top = k.ready_at[highest_bit_index(k.ready_levels)];  // never 0: idle is ready
  if (!rotate && (top & k.running_bit)) {
    *to_bit = k.running_bit;
    return k.running;
  }
  // Bits above the running one's: -(2 << i) in 8 bits (0 for i = 7).
  uint8_t after = static_cast<uint8_t>(top & static_cast<uint8_t>(-static_cast<uint8_t>(k.running_bit << 1)));
  uint8_t m = after != 0 ? after : top;
  *to_bit = static_cast<uint8_t>(m & static_cast<uint8_t>(-m));
  return &thread_table()[lowest_bit_index(m)];
}

void ready_add(Kernel& k, uint8_t priority, uint8_t bit) {
  k.ready_at[priority] = static_cast<uint8_t>(k.ready_at[priority] | bit);
  k.ready_levels = static_cast<uint8_t>(k.ready_levels | bit_of(priority));
}

void ready_remove(Kernel& k, uint8_t priority, uint8_t bit) {
  uint8_t left = static_cast<uint8_t>(k.ready_at[priority] & ~bit);
  k.ready_at[priority] = left;
  if (left == 0) k.ready_levels = static_cast<uint8_t>(k.ready_levels & ~bit_of(priority));
}

void stop_overflowed(Thread* t) {
  leave_mutex_wait(t);
  release_mutexes(t);
  set_state(t, State::kStopped);
  t->waiting_on = nullptr;
  t->error = Error::kStackOverflow;
  port::count_overflow();
}

void make_dormant(Thread* t) {
  leave_mutex_wait(t);
  release_mutexes(t);
  set_state(t, State::kDormant);
  t->waiting_on = nullptr;
}

void start_task(Thread* t, Entry entry, void* arg) {
  paint(t);
  t->sp = port::prepare_context(t->id, t->stack_bottom, t->stack_bytes, entry, arg);
  arm_canary(t);
  t->priority = t->base_priority;  // not ready yet (dormant or stopped): set_state files it
  t->error = Error::kNone;
  t->flags = 0;
  t->waiting_on = nullptr;
  t->held = nullptr;
  set_state(t, State::kReady);
}

// The sleepers and timed waits whose tick has come; the earliest of the rest.
// Only the timed set's threads are looked at, and only on a tick that is due.
void wake_due(Kernel& k, uint16_t now) {
  uint16_t earliest = kMaxTimeout + 1;
  for (uint8_t m = k.timed_mask; m != 0; m = static_cast<uint8_t>(m & (m - 1))) {
    Thread* t = &thread_table()[lowest_bit_index(m)];
    int16_t left = static_cast<int16_t>(t->wake_at - now);
    if (left <= 0) {
      bool timeout = t->state == State::kWaitEvent;
      unblock(t);
      if (timeout) t->flags = kTimedOut;
    } else if (static_cast<uint16_t>(left) < earliest) {
      earliest = static_cast<uint16_t>(left);
    }
  }
  k.next_wake = static_cast<uint16_t>(now + earliest);
}

}  // namespace

uint16_t now() { return k().tick_count; }

void set_state(Thread* t, State state) {
  Kernel& k = kernel::k();
  uint8_t bit = bit_of(t->id);
  k.timed_mask = static_cast<uint8_t>(k.timed_mask & ~bit);  // set_timed puts it back
  bool was_ready = t->state == State::kReady;
  t->state = state;
  if (state == State::kReady) {
    if (!was_ready) ready_add(k, t->priority, bit);
  } else if (was_ready) {
    ready_remove(k, t->priority, bit);
  }
}

void set_priority(Thread* t, uint8_t priority) {
  if (t->priority == priority) return;
  if (t->state == State::kReady) {
    Kernel& k = kernel::k();
    uint8_t bit = bit_of(t->id);
    ready_remove(k, t->priority, bit);
    ready_add(k, priority, bit);
  }
  t->priority = priority;
}

void set_timed(Thread* t, uint16_t wake_at) {
  Kernel& k = kernel::k();
  t->wake_at = wake_at;
  if (k.timed_mask == 0 || static_cast<int16_t>(wake_at - k.next_wake) < 0) k.next_wake = wake_at;
  k.timed_mask = static_cast<uint8_t>(k.timed_mask | bit_of(t->id));
}

// The stack check of the running thread (os/stack_check.cpp); the tick
// runs it with interrupts on, a thread's kernel call in its section.
void check_stack() {
  Thread* t = k().running;
  if (t->state != State::kStopped && !stack_ok(t)) stop_overflowed(t);
}

void switch_next(bool rotate) {
  Kernel& k = kernel::k();
  Thread* from = k.running;
  uint8_t to_bit;
  Thread* to = pick(k, rotate, &to_bit);
  if (to == from) return;
  k.running = to;
  k.running_id = to->id;
  k.running_bit = to_bit;
  port::count_switch();
  if (from->state == State::kStopped || from->state == State::kDormant) port::load_context(to->sp, to->id);
  port::switch_context(&from->sp, from->id, to->sp, to->id);
}

void reschedule(bool rotate) {
  check_stack();
  // Lets a pending interrupt in between the bookkeeping and the switch, so
  // neither half keeps it waiting long (a thread calls with interrupts on).
  // simavr 1.6 does not take an interrupt in so short a window (docs/cm5_os.md).
  // An interrupt taken here may switch this thread out: it is consistent
  // (ready, blocked or dead), and the pick below, when it runs again, still holds.
  port::interrupt_window();
  switch_next(rotate);
}

bool block(State state, void* object, uint16_t timeout) {
  Kernel& k = kernel::k();
  Thread* t = k.running;
  set_state(t, state);
  t->waiting_on = object;
  t->flags = 0;
  if (timeout != kForever) {
    if (timeout > kMaxTimeout) timeout = kMaxTimeout;
    t->flags = kTimed;
    set_timed(t, static_cast<uint16_t>(k.tick_count + timeout));
  }
  reschedule(false);
  return (t->flags & kTimedOut) == 0;
}

void unblock(Thread* t) {
  set_state(t, State::kReady);
  t->waiting_on = nullptr;
  t->flags = 0;
}

// Among equal priorities the first after the running thread in table order
// (cyclically), as the pick rotates: a mutex that equal threads take in
// turn goes round them all, not back and forth between the first two.
Thread* first_waiter(State state, const void* object) {
  Kernel& k = kernel::k();
  Thread* best = nullptr;
  uint8_t i = k.running_id;
  for (uint8_t n = 0; n < k.thread_count; ++n) {
    i = static_cast<uint8_t>(i + 1 == k.thread_count ? 0 : i + 1);
    Thread* t = &thread_table()[i];
    if (t->state == state && t->waiting_on == object && (best == nullptr || t->priority > best->priority)) best = t;
  }
  return best;
}

void tick() {
  Kernel& k = kernel::k();
  k.in_tick = 1;
  uint16_t now = static_cast<uint16_t>(k.tick_count + 1);
  k.tick_count = now;
  if (k.timed_mask != 0 && static_cast<int16_t>(now - k.next_wake) >= 0) wake_due(k, now);
}

void tick_switch() {
  Kernel& k = kernel::k();
  k.in_tick = 0;
  if (k.deferred_count != 0) apply_deferred();
  if (k.in_isr) {
    k.switch_pending = 1;  // the interrupt under us switches at its exit
    return;
  }
  switch_next(true);
}

bool apply_deferred() {
  Kernel& k = kernel::k();
  uint8_t n = k.deferred_count;
  if (n == 0) return false;
  for (uint8_t i = 0; i < n; ++i) signal_locked(*k.deferred[i]);
  k.deferred_count = 0;
  return true;
}

void isr_exit() {
  Kernel& k = kernel::k();
  k.in_isr = 0;
  if (k.in_tick) return;  // the tick applies them at its switch
  bool rotate = k.switch_pending != 0;
  if (!apply_deferred() && !rotate) return;
  k.switch_pending = 0;
  switch_next(rotate);
}

}  // namespace kernel

using namespace kernel;

void init() {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  for (uint8_t i = 0; i < kMaxThreads; ++i) thread_table()[i] = Thread();
  k.thread_count = 0;
  k.pool_used = 0;
  for (uint8_t p = 0; p <= kMaxPriority; ++p) k.ready_at[p] = 0;
  k.ready_levels = k.timed_mask = 0;
  k.in_tick = 0;
  k.in_isr = 0;
  k.switch_pending = 0;
  k.deferred_count = 0;
  create(&idle::run, nullptr, 1, kIdleStackBytes);
  thread_table()[0].base_priority = 0;
  set_priority(&thread_table()[0], 0);
  k.running = &thread_table()[0];
  k.running_id = 0;
  k.running_bit = 1;
}

ThreadId create(Entry entry, void* arg, uint8_t priority, uint16_t stack_bytes) {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  if (k.thread_count == kMaxThreads || priority == 0 || priority > kMaxPriority || stack_bytes < kMinStackBytes ||
      stack_bytes > kStackPoolBytes - k.pool_used)
    return kNoThread;
  Thread* t = &thread_table()[k.thread_count];
  t->id = k.thread_count;
  t->stack_bottom = k.stack_pool + static_cast<port::StackBytes>(k.pool_used) * port::kStackScale;
  t->stack_bytes = static_cast<port::StackBytes>(static_cast<port::StackBytes>(stack_bytes) * port::kStackScale);
  k.pool_used = static_cast<uint16_t>(k.pool_used + stack_bytes);
  t->base_priority = priority;
  start_task(t, entry, arg);
  return k.thread_count++;
}

bool assign(ThreadId id, Entry entry, void* arg) {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  if (id >= k.thread_count || id == 0) return false;
  Thread* t = &thread_table()[id];
  if (t->state != State::kDormant && t->state != State::kStopped) return false;
  start_task(t, entry, arg);
  reschedule(false);
  return true;
}

void start() {
  port::interrupts_off();
  Kernel& k = kernel::k();
  Thread* first = &thread_table()[lowest_bit_index(k.ready_at[highest_bit_index(k.ready_levels)])];  // the first of the highest
  k.running = first;
  k.running_id = first->id;
  k.running_bit = bit_of(first->id);
  port::start(first->sp, first->id);  // main()'s stack is left for good (AVR)
}

// The port's yield (an assembly fast path on the AVR, os/avr/yield.cpp)
// comes here when it cannot take the short way.
void kernel::yield_slow() {
  mcu::CriticalSection cs;
  reschedule(true);
}

void sleep(uint16_t ticks) {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  if (ticks == 0) {
    reschedule(true);
    return;
  }
  if (ticks > kMaxTimeout) ticks = kMaxTimeout;
  set_state(k.running, State::kSleeping);
  set_timed(k.running, static_cast<uint16_t>(k.tick_count + ticks));
  reschedule(false);
}

bool wake(ThreadId id) {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  if (id >= k.thread_count || thread_table()[id].state != State::kSleeping) return false;
  unblock(&thread_table()[id]);
  reschedule(false);
  return true;
}

void kill(ThreadId id) {
  mcu::CriticalSection cs;
  Kernel& k = kernel::k();
  if (id >= k.thread_count || id == 0) return;
  Thread* t = &thread_table()[id];
  if (t->state == State::kDormant) return;
  make_dormant(t);
  reschedule(false);  // the handed-over mutexes may have readied a higher thread
}

ThreadId current() { return k().running_id; }

uint16_t ticks() {
  mcu::CriticalSection cs;
  return k().tick_count;
}

State state(ThreadId id) { return id < k().thread_count ? thread_table()[id].state : State::kDormant; }
Error error(ThreadId id) { return id < k().thread_count ? thread_table()[id].error : Error::kNone; }
uint8_t priority(ThreadId id) { return id < k().thread_count ? thread_table()[id].priority : 0; }
uint16_t us_into_tick() { return port::us_into_tick(); }
uint8_t stack_overflows() { return port::stack_overflows(); }
uint32_t switches() { return port::switches(); }

}  // namespace os

extern "C" __attribute__((used)) void os_thread_exit() {
  os::port::interrupts_off();
  os::kill(os::current());
  for (;;) {
  }
}
