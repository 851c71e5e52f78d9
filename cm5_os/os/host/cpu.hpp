// The host port's CPU: the simulator's side of the coroutines
// (os/host/os_port.hpp has how it differs from the AVR).
#pragma once
#include <stdint.h>

namespace mcu {
namespace host {
class Mcu;
}
}  // namespace mcu

namespace os {
namespace host {

// What os::switches() and its siblings return inside the CM5's events, for
// the simulator and the tests outside of them.
struct Counters {
  uint32_t switches;
  uint8_t stack_overflows;
  uint32_t idle_sleeps;
};
Counters counters(mcu::host::Mcu& cm5);

// One pass of the CM5's "CPU", from the MCU's poll(): takes the HAL ticks
// (every second one is an OS tick) and resumes the running thread, which
// serves the pending tick and interrupts and runs until the CPU waits again
// (os::busy, the idle thread).
void run();
// From the MCU's receive interrupt: a byte for `receive` (the bus driver's
// handler, which may os::signal_from_isr); served at the CPU's next wait.
void uart_receive(uint8_t byte, void (*receive)(uint8_t));

}  // namespace host
}  // namespace os
