#include <avr/interrupt.h>
#include <avr/sleep.h>
#include "../hal/system.hpp"

// wake()'s flag; extern "C" for the UART's interrupts written in assembly
// (mcu/avr/uart.cpp, an image without armed answers).
extern "C" {
volatile bool mcu_woken;
}

namespace mcu {

void wake() { mcu_woken = true; }

// sei; sleep: the instruction after sei always runs before an interrupt, so a
// wake-up between the check and the sleep cannot be lost.
void idle() {
  set_sleep_mode(SLEEP_MODE_IDLE);
  cli();
  while (!mcu_woken) {
    sleep_enable();
    sei();
    sleep_cpu();
    sleep_disable();
    cli();
  }
  mcu_woken = false;
  sei();
}

}  // namespace mcu
