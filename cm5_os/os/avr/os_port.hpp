// cm5_os's AVR port: what the portable kernel (os/*.cpp) asks of the chip.
// The switch is os_context_switch (os/avr/context.cpp), the tick Timer3
// (os/avr/tick.cpp); everything here is inline, so the kernel's pick and
// switch compile to what they were before the host port existed.
#pragma once
#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>
#include "context.hpp"

extern "C" {
// For the RAM readers (tests, a debugger): overflows caught since reset,
// switches done, wake-ups of the idle thread.
extern volatile uint8_t os_stack_overflows;
extern volatile uint32_t os_switches;
extern volatile uint32_t os_idle_sleeps;
}

namespace os {
namespace port {

using StackBytes = uint16_t;
// A thread's stack area is its size in bytes, here as on the chip.
constexpr uint8_t kStackScale = 1;
// The room a preemption needs below a thread's own frames (os/config.hpp).
constexpr uint16_t kReserveBytes = 48;

// os_switches + 1: 7 cycles unless a byte carries (the C version takes 20).
inline __attribute__((always_inline)) void count_switch() {
  asm volatile(
      "lds __tmp_reg__, os_switches\n\t"
      "inc __tmp_reg__\n\t"
      "sts os_switches, __tmp_reg__\n\t"
      "brne 1f\n\t"
      "lds __tmp_reg__, os_switches+1\n\t"
      "inc __tmp_reg__\n\t"
      "sts os_switches+1, __tmp_reg__\n\t"
      "brne 1f\n\t"
      "lds __tmp_reg__, os_switches+2\n\t"
      "inc __tmp_reg__\n\t"
      "sts os_switches+2, __tmp_reg__\n\t"
      "brne 1f\n\t"
      "lds __tmp_reg__, os_switches+3\n\t"
      "inc __tmp_reg__\n\t"
      "sts os_switches+3, __tmp_reg__\n\t"
      "1:\n\t" ::: "memory");
}
inline void count_overflow() { os_stack_overflows = static_cast<uint8_t>(os_stack_overflows + 1); }
inline uint8_t stack_overflows() { return os_stack_overflows; }
inline uint32_t switches() { return os_switches; }

// Lets a pending interrupt in between a kernel call's bookkeeping and its
// switch (the AVR runs the instruction after sei, then the interrupt).
inline __attribute__((always_inline)) void interrupt_window() { asm volatile("sei\n\tnop\n\tnop\n\tcli" ::: "memory"); }
inline __attribute__((always_inline)) void interrupts_off() { cli(); }

extern "C" void os_yield();  // os/avr/yield.cpp

// yield(): a call to the assembly fast path. Every register but r1 (zero),
// r28 and r29 (os_switch_raw keeps them) counts as clobbered, so the
// compiler saves around it only what its caller keeps live, not the 18
// call-saved registers a function would have to.
inline __attribute__((always_inline)) void yield() {
  asm volatile("call os_yield"
               :
               :
               : "r0", "r2", "r3", "r4", "r5", "r6", "r7", "r8", "r9", "r10", "r11", "r12", "r13", "r14", "r15",
                 "r16", "r17", "r18", "r19", "r20", "r21", "r22", "r23", "r24", "r25", "r26", "r27", "r30", "r31",
                 "memory");
}

// Saves the running context in *from_sp, resumes to_sp's (interrupts off).
inline __attribute__((always_inline)) void switch_context(uint8_t** from_sp, uint8_t id_from, uint8_t* to_sp, uint8_t id_to) {
  (void)id_from;
  (void)id_to;
  os_context_switch(from_sp, to_sp);
}
[[noreturn]] inline void load_context(uint8_t* to_sp, uint8_t id_to) {
  (void)id_to;
  os_context_load(to_sp);
}
// A new task's first frame on the area [bottom, bottom + bytes).
inline uint8_t* prepare_context(uint8_t id, uint8_t* bottom, StackBytes bytes, void (*entry)(void*), void* arg) {
  (void)id;
  return context::initial_frame(bottom, bytes, entry, arg);
}
// Timer3 counts 4 us steps from 0 at each tick (os/avr/tick.cpp).
inline uint16_t us_into_tick() { return static_cast<uint16_t>(TCNT3 * 4u); }
inline const uint8_t* stack_pointer() { return reinterpret_cast<const uint8_t*>(SP); }

// Starts the tick and the first thread, leaving main()'s stack for good.
[[noreturn]] void start(uint8_t* first_sp, uint8_t first_id);

}  // namespace port
}  // namespace os
