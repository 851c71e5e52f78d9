// What the CPU does when no thread has work, and busy work, on the AVR;
// the counters the tests read from RAM.
// The idle thread (thesis 4.1.2 leaves the CPU's idle time to it): the
// lowest priority, always ready, it sleeps the CPU (idle mode: the timers
// and USARTs run) until the next interrupt; the tick then schedules.
// Sleeping with interrupts on cannot race: an interrupt that readies a
// thread reschedules from its own handler (os/avr/tick.cpp, os/avr/isr.hpp).
#include <avr/sleep.h>

#include "os/idle.hpp"
#include "os/scheduler.hpp"

extern "C" {
__attribute__((used)) volatile uint8_t os_stack_overflows;
__attribute__((used)) volatile uint32_t os_switches;
__attribute__((used)) volatile uint32_t os_idle_sleeps;
}

namespace os {
namespace idle {

void run(void*) {
  set_sleep_mode(SLEEP_MODE_IDLE);
  for (;;) {
    sleep_enable();
    sleep_cpu();
    sleep_disable();
    os_idle_sleeps = os_idle_sleeps + 1;
  }
}

}  // namespace idle

// 16 cycles a turn at 16 MHz: 4 cycles of loop and 12 of padding.
void busy(uint16_t us) {
  for (; us != 0; --us) __builtin_avr_delay_cycles(12);
}

uint32_t idle_sleeps() { return os_idle_sleeps; }

}  // namespace os
