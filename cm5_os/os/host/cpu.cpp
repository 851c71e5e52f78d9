// cm5_os's host port (os/host/os_port.hpp): each thread a ucontext coroutine
// on its own stack from the kernel's pool, stepped by the simulated MCU.
// The simulator's event (the MCU's poll) resumes the running thread; the
// thread gives the CPU back only where it waits (os::busy, the idle
// thread), and serves the tick and the interrupts there, on its own stack,
// as the AVR does in its interrupts: so the kernel's code is the AVR's.
#include <ucontext.h>

#include <cstdio>
#include <cstdlib>

#include "mcu/hal/clock.hpp"
#include "mcu/host/mcu.hpp"
#include "os/host/cpu.hpp"
#include "os/idle.hpp"
#include "os/kernel.hpp"
#include "os/scheduler.hpp"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#define OS_HOST_ASAN 1
#else
#define OS_HOST_ASAN 0
#endif

extern "C" void os_thread_exit();

namespace os {
namespace host {
namespace {

using mcu::host::Mcu;
using mcu::host::Time;

// Per simulated CM5, zeroed at its reset like the kernel.
struct Cpu {
  ucontext_t simulator;  // the MCU's event that runs the CPU
  ucontext_t threads[kMaxThreads];
  Entry entry[kMaxThreads];
  void* arg[kMaxThreads];
  const void* simulator_stack;  // its bounds, for ASan's fiber switches
  size_t simulator_stack_size;
  bool started;
  bool leaving_simulator;
  uint8_t half_ticks;     // HAL ticks (2 kHz) not yet an OS tick
  uint8_t ticks_pending;  // OS ticks not yet served
  int64_t last_tick_at;   // simulated time of the last OS tick
  uint32_t busy_generation;  // the busy end that counts (older ones are stale)
  uint32_t switches;
  uint8_t stack_overflows;
  uint32_t idle_sleeps;
};

Cpu& cpu() { return mcu::instance<Cpu>(); }
Time now() { return Mcu::current().scheduler().now(); }

// Switches coroutines, telling ASan about the stack change (its fiber API).
// save nullptr: the running one ends.
void jump(ucontext_t* save, const ucontext_t* to, const void* to_stack, size_t to_size) {
#if OS_HOST_ASAN
  void* fake_stack = nullptr;
  __sanitizer_start_switch_fiber(save != nullptr ? &fake_stack : nullptr, to_stack, to_size);
#else
  (void)to_stack;
  (void)to_size;
#endif
  if (save == nullptr) {
    setcontext(to);
    std::abort();
  }
  if (swapcontext(save, to) != 0) std::abort();
#if OS_HOST_ASAN
  const void* from_stack = nullptr;
  size_t from_size = 0;
  __sanitizer_finish_switch_fiber(fake_stack, &from_stack, &from_size);
  Cpu& c = cpu();
  if (c.leaving_simulator) {
    c.leaving_simulator = false;
    c.simulator_stack = from_stack;
    c.simulator_stack_size = from_size;
  }
#endif
}

void jump_to_thread(ucontext_t* save, uint8_t id) {
  const Thread& t = kernel::thread_table()[id];
  jump(save, &cpu().threads[id], t.stack_bottom, t.stack_bytes);
}

// A new thread's first code, on its own stack.
void trampoline() {
#if OS_HOST_ASAN
  const void* from_stack = nullptr;
  size_t from_size = 0;
  __sanitizer_finish_switch_fiber(nullptr, &from_stack, &from_size);
  Cpu& c0 = cpu();
  if (c0.leaving_simulator) {
    c0.leaving_simulator = false;
    c0.simulator_stack = from_stack;
    c0.simulator_stack_size = from_size;
  }
#endif
  uint8_t id = kernel::k().running_id;
  cpu().entry[id](cpu().arg[id]);
  os_thread_exit();
}

// The tick and the interrupts taken at a wait, on the running thread's
// stack, as the AVR's interrupts run on it: the tick's check, bookkeeping
// and switch (os/avr/tick.cpp), then an interrupt's exit (deferred signals).
void serve_interrupts() {
  Cpu& c = cpu();
  while (c.ticks_pending != 0) {
    c.ticks_pending = static_cast<uint8_t>(c.ticks_pending - 1);
    kernel::k().in_tick = 1;
    kernel::check_stack();
    kernel::tick();
    kernel::tick_switch();
  }
  kernel::isr_exit();
}

// The running thread hands the CPU to the simulator until an interrupt.
void wait_for_interrupt() {
  Cpu& c = cpu();
  jump(&c.threads[kernel::k().running_id], &c.simulator, c.simulator_stack, c.simulator_stack_size);
}

void busy_end(uint32_t generation) {
  if (generation == cpu().busy_generation) mcu::wake();
}

}  // namespace

void run() {
  Cpu& c = cpu();
  if (!c.started) return;
  c.half_ticks = static_cast<uint8_t>(c.half_ticks + mcu::clock::take_ticks());
  if (c.half_ticks >= 2) c.last_tick_at = now();
  c.ticks_pending = static_cast<uint8_t>(c.ticks_pending + c.half_ticks / 2);
  c.half_ticks = static_cast<uint8_t>(c.half_ticks % 2);
  c.leaving_simulator = true;
  jump_to_thread(&c.simulator, kernel::k().running_id);
}

Counters counters(mcu::host::Mcu& cm5) {
  Cpu& c = cm5.firmware_state<Cpu>();
  return Counters{c.switches, c.stack_overflows, c.idle_sleeps};
}

void uart_receive(uint8_t byte, void (*receive)(uint8_t)) {
  receive(byte);
  if (kernel::k().deferred_count != 0) mcu::wake();
}

}  // namespace host

namespace port {

uint16_t us_into_tick() {
  int64_t us = (host::now() - host::cpu().last_tick_at) / mcu::host::kUs;
  return static_cast<uint16_t>(us < 0 ? 0 : us > 999 ? 999 : us);
}

void yield() { kernel::yield_slow(); }

void count_switch() { host::cpu().switches = host::cpu().switches + 1; }
void count_overflow() { host::cpu().stack_overflows = static_cast<uint8_t>(host::cpu().stack_overflows + 1); }
uint8_t stack_overflows() { return host::cpu().stack_overflows; }
uint32_t switches() { return host::cpu().switches; }

void switch_context(uint8_t**, uint8_t id_from, uint8_t*, uint8_t id_to) {
  host::jump_to_thread(&host::cpu().threads[id_from], id_to);
}

void load_context(uint8_t*, uint8_t id_to) {
  host::jump_to_thread(nullptr, id_to);
  std::abort();
}

uint8_t* prepare_context(uint8_t id, uint8_t* bottom, StackBytes bytes, void (*entry)(void*), void* arg) {
  host::Cpu& c = host::cpu();
  ucontext_t& context = c.threads[id];
  if (getcontext(&context) != 0) std::abort();
  context.uc_stack.ss_sp = bottom;
  context.uc_stack.ss_size = bytes;
  context.uc_link = nullptr;
  makecontext(&context, &host::trampoline, 0);
  c.entry[id] = entry;
  c.arg[id] = arg;
  return bottom + bytes;
}

void start(uint8_t*, uint8_t) {
  host::cpu().started = true;
  mcu::clock::init();
  mcu::wake();  // the first thread runs at this event's poll
}

}  // namespace port

namespace idle {

void run(void*) {
  for (;;) {
    host::wait_for_interrupt();
    host::cpu().idle_sleeps = host::cpu().idle_sleeps + 1;
    host::serve_interrupts();
  }
}

}  // namespace idle

void busy(uint16_t us) {
  using mcu::host::Time;
  Time left = static_cast<Time>(us) * mcu::host::kUs;
  while (left > 0) {
    host::Cpu& c = host::cpu();
    Time started = host::now();
    c.busy_generation = c.busy_generation + 1;
    mcu::host::Mcu::current().interrupt_after(left, &host::busy_end, c.busy_generation);
    host::wait_for_interrupt();
    left -= host::now() - started;  // the CPU was this thread's until now
    host::serve_interrupts();      // may run others; the time they take is not ours
  }
}

uint32_t idle_sleeps() { return host::cpu().idle_sleeps; }

}  // namespace os
