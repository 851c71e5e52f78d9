// Wake by another thread (thesis 4.1.2: "each thread goes, or can be sent,
// to sleep mode by other threads"): a counting event. signal() readies the
// highest-priority waiter, or keeps the signal for the next wait().
#pragma once
#include <stdint.h>

namespace os {

struct Event {
  uint8_t pending;  // signals no thread has taken yet; starts at 0
};

// True when signalled; false after timeout ticks (os::kForever: no timeout).
bool wait(Event& event, uint16_t timeout);
void signal(Event& event);
// From an interrupt handler (interrupts off), on an interrupt that ends in
// os::kernel::isr_exit() (the bus's receive interrupt, os/avr/isr.hpp): the
// signal is queued and applied at the interrupt's exit, or by the tick when
// the interrupt came during its bookkeeping; the woken thread runs then if
// it is the highest. False when the queue (kernel::kMaxDeferred) was full.
bool signal_from_isr(Event& event);

}  // namespace os
