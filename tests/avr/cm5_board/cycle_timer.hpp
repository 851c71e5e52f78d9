// A 32-bit count of CPU cycles for the ATmega128 test images (Timer1 at
// the CPU clock, its overflows counted by an interrupt): the images that
// time code in simavr (walk_kin_test, walk_engine_bench) include it once,
// in their main.cpp, which also gets the overflow interrupt from here.
#pragma once
#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

namespace cycle_timer {

static volatile uint16_t g_overflows;

// Timer1 free-running at the CPU clock, its overflow interrupt on.
inline void start() {
  TCCR1A = 0;
  TCCR1B = 1 << CS10;  // clk/1
  TIMSK |= 1 << TOIE1;
}

// Cycles since start(), with interrupts enabled around it.
inline uint32_t now() {
  const uint8_t sreg = SREG;
  cli();
  uint16_t low = TCNT1;
  uint16_t high = g_overflows;
  if ((TIFR & (1 << TOV1)) && low < 0x8000) ++high;  // wrapped, handler not run yet
  SREG = sreg;
  return static_cast<uint32_t>(high) << 16 | low;
}

}  // namespace cycle_timer

ISR(TIMER1_OVF_vect) { cycle_timer::g_overflows = static_cast<uint16_t>(cycle_timer::g_overflows + 1); }
