// What the scheduler shares with Event, Mutex, the tick and the backends
// (os/avr, os/host); not for threads. Everything here runs with interrupts
// off, unless it says otherwise.
#pragma once
#include <stdint.h>
#include "config.hpp"
#include "mcu/hal/system.hpp"
#include "os_port.hpp"
#include "thread.hpp"

namespace os {

struct Event;

namespace kernel {

// Events an interrupt signalled (signal_from_isr), not yet applied: the
// kernel applies them at the interrupt's exit, or at the tick's switch when
// the interrupt came during the tick's bookkeeping (docs/cm5_os.md,
// Interrupts that wake threads).
constexpr uint8_t kMaxDeferred = 4;

// The kernel's whole state: one object per CM5 (mcu::instance), a static
// object at a fixed address on the AVR, one per simulated MCU on the host.
// The thread table (thesis fig. 4.3) is an object of its own, so its size,
// the RAM a thread costs, reads off the image (make bench).
struct ThreadTable {
  Thread entry[kMaxThreads];
};
struct Kernel {
  uint8_t thread_count;
  Thread* running;
  uint8_t running_id;   // running->id
  uint8_t running_bit;  // 1 << running_id
  // The ready set, kept at every state change (set_state) and priority
  // change (set_priority): ready_at[p] bit i is thread i ready at
  // priority p, ready_levels bit p says ready_at[p] is not empty. So the
  // pick is two table look-ups, not a scan (docs/cm5_os.md, Scheduling).
  uint8_t ready_at[kMaxPriority + 1];
  uint8_t ready_levels;
  // Threads sleeping or in a timed wait, and a tick at or before the earliest
  // of their wake_at: the tick looks at them only when that tick has come.
  uint8_t timed_mask;
  uint16_t next_wake;
  volatile uint16_t tick_count;
  uint16_t pool_used;  // bytes of the pool given out, in target bytes
  // Set while the tick's bookkeeping runs with interrupts on: an interrupt
  // then only queues its signals (deferred) for the tick to apply.
  volatile uint8_t in_tick;
  // Set while an interrupt that ends in isr_exit() runs (the bus's bottom
  // half, which waits for a burst's next byte with interrupts on): a tick
  // taken inside it does not switch, isr_exit does.
  uint8_t in_isr;
  uint8_t switch_pending;
  uint8_t deferred_count;
  Event* deferred[kMaxDeferred];
  uint8_t deferred_lost;  // signals dropped because the queue was full
  uint8_t stack_pool[kStackPoolBytes * port::kStackScale];
};

inline Kernel& k() { return mcu::instance<Kernel>(); }
// A byte's lowest and highest set bit, and 1 << i (os/scheduler.cpp, in flash).
extern const uint8_t kLowestBit[256];
extern const uint8_t kHighestBit[256];
extern const uint8_t kBit[8];
inline Thread* thread_table() { return mcu::instance<ThreadTable>().entry; }

// The only writers of Thread::state and Thread::priority: they keep the
// ready set, the top level and the timed set (sleepers, timed waits).
void set_state(Thread* t, State state);
void set_priority(Thread* t, uint8_t priority);

// Picks the thread to run and switches to it. rotate: among threads of the
// running one's priority, the next one runs (the time slice, yield);
// otherwise the running thread keeps the CPU unless a higher one is ready.
// Checks the running thread's stack first (os/stack_check.cpp). From a
// thread (interrupts on before its section): lets interrupts in for a
// moment between the check and the switch.
void reschedule(bool rotate);
// yield() the long way: the stack check, the pick over every level.
void yield_slow();
// The halves of reschedule: the running thread's stack check (stops it on
// overflow), and the pick and the switch (interrupts off).
void check_stack();
void switch_next(bool rotate);
// Blocks the running thread in `state` on `object` (timeout 0: none).
// Returns false when the timeout ended the wait.
bool block(State state, void* object, uint16_t timeout);
// Puts the running thread, just blocked in `state`, on the tick's timed set
// until `wake_at` (sleep, a wait with a timeout).
void set_timed(Thread* t, uint16_t wake_at);
// Readies a blocked thread (the object it waited on is done with it).
void unblock(Thread* t);
// The highest-priority thread blocked in `state` on `object`, or nullptr.
Thread* first_waiter(State state, const void* object);
// The 1 kHz tick's bookkeeping (from its interrupt, with interrupts on: no
// other interrupt touches the kernel, they defer to it): the tick count, the
// sleeps and timeouts that are due (after check_stack). The interrupt then
// calls tick_switch(), with interrupts off: the deferred signals, the time slice.
void tick();
void tick_switch();
// An interrupt's exit (interrupts off): applies the signals it deferred and
// lets a thread they readied run, or the time slice of a tick taken inside
// it. Not during the tick's bookkeeping (in_tick): the tick applies them.
void isr_exit();
// Applies the deferred signals; true if any.
bool apply_deferred();
uint16_t now();

// Stack canaries (os/stack_check.cpp).
void arm_canary(Thread* t);
// Fills the area with a pattern, for stack_used().
void paint(Thread* t);
bool stack_ok(const Thread* t);
// Mutexes (os/mutex.cpp): hands over every mutex t owns, and takes t out of
// the wait of the mutex it blocks on, as when it dies.
void release_mutexes(Thread* t);
void leave_mutex_wait(Thread* t);
// Event::signal's work, for a thread and for the deferred signals.
bool signal_locked(Event& event);

}  // namespace kernel
}  // namespace os
