// The 1 kHz tick that preempts threads (thesis 4.1.2). Timer3, the one the
// HAL's ATmega128 backend leaves free (mcu/avr/chip.hpp: Timer2 the HAL
// tick, Timer0 the return delay, Timer1 PWM): CTC, /64, 250 counts.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "os/kernel.hpp"
#include "tick.hpp"

namespace {
constexpr uint16_t kPrescaler = 64;
constexpr uint16_t kCounts = static_cast<uint16_t>(F_CPU / kPrescaler / os::kTickHz);
static_assert(F_CPU / kPrescaler % os::kTickHz == 0, "the tick is exact");
static_assert(kCounts == 250, "16 MHz / 64 / 1 kHz");
}  // namespace

// The two halves of the tick: the bookkeeping runs with interrupts on, the
// pick and the switch with them off (os::kernel::tick, os::kernel::reschedule).
// The stack check comes first, from the interrupt's own frame, so the
// bookkeeping's frames do not count against the thread's reserve.
extern "C" __attribute__((used)) void os_tick_check() { os::kernel::check_stack(); }
extern "C" __attribute__((used)) void os_tick() { os::kernel::tick(); }
extern "C" __attribute__((used)) void os_tick_switch() { os::kernel::tick_switch(); }

namespace os {
namespace port {

void start(uint8_t* first_sp, uint8_t) {
  tick::start();
  os_context_load(first_sp);
}

}  // namespace port
namespace tick {

void start() {
  TCCR3A = 0;
  TCNT3 = 0;
  OCR3A = kCounts - 1;
  TCCR3B = (1 << WGM32) | (1 << CS31) | (1 << CS30);  // CTC on OCR3A, clk/64
  ETIFR = 1 << OCF3A;
  ETIMSK |= 1 << OCIE3A;
}

}  // namespace tick
}  // namespace os

// Naked: the frame is the one any interrupt calling C code saves, written
// out so its cycles are counted (and RAMPZ kept per thread, for elpm):
// 16 bytes (r0, SREG, RAMPZ, r1, r18-r27, r30, r31) on top of the return
// address. Interrupts go back on for the bookkeeping (the stack check, the
// tick count, the sleepers due), so a USART byte waits at most for the save, the
// switch and the restore, not for the whole tick (docs/cm5_os.md, Tick).
// No other interrupt touches the kernel, and the next tick is 1 ms away,
// so nothing re-enters it. os_tick_switch() may switch threads
// (os_context_switch); this epilogue then restores the other thread's
// registers from its own stack, with interrupts off until reti.
// entry 4 + jmp 3 + save 35 + sei 1 ... cli 1 + call 4 ... ret 4 + restore 34 + reti 4.
ISR(TIMER3_COMPA_vect, ISR_NAKED) {
  asm volatile(
      "push r0\n\t"
      "in r0, __SREG__\n\t"
      "push r0\n\t"
      "in r0, %[rampz]\n\t"
      "push r0\n\t"
      "push r1\n\t"
      "clr r1\n\t"
      "push r18\n\t push r19\n\t push r20\n\t push r21\n\t push r22\n\t push r23\n\t"
      "push r24\n\t push r25\n\t push r26\n\t push r27\n\t push r30\n\t push r31\n\t"
      "ldi r24, 1\n\t"
      "sts %[in_tick], r24\n\t" /* interrupts that signal now defer to os_tick_switch */
      "sei\n\t"
      "call os_tick_check\n\t"
      "call os_tick\n\t"
      "cli\n\t"
      "call os_tick_switch\n\t"
      "pop r31\n\t pop r30\n\t pop r27\n\t pop r26\n\t pop r25\n\t pop r24\n\t"
      "pop r23\n\t pop r22\n\t pop r21\n\t pop r20\n\t pop r19\n\t pop r18\n\t"
      "pop r1\n\t"
      "pop r0\n\t"
      "out %[rampz], r0\n\t"
      "pop r0\n\t"
      "out __SREG__, r0\n\t"
      "pop r0\n\t"
      "reti\n\t" ::[rampz] "I"(_SFR_IO_ADDR(RAMPZ)), [in_tick] "i"(&os::kernel::k().in_tick));
}
