#include "event.hpp"

#include "kernel.hpp"
#include "mcu/hal/system.hpp"

namespace os {
namespace kernel {

// True when it readied a waiter.
bool signal_locked(Event& event) {
  Thread* waiter = first_waiter(State::kWaitEvent, &event);
  if (waiter == nullptr) {
    if (event.pending != 255) event.pending = static_cast<uint8_t>(event.pending + 1);
    return false;
  }
  unblock(waiter);
  return true;
}

}  // namespace kernel

bool wait(Event& event, uint16_t timeout) {
  mcu::CriticalSection cs;
  if (event.pending != 0) {
    event.pending = static_cast<uint8_t>(event.pending - 1);
    return true;
  }
  return kernel::block(State::kWaitEvent, &event, timeout);
}

void signal(Event& event) {
  mcu::CriticalSection cs;
  if (kernel::signal_locked(event)) kernel::reschedule(false);  // a higher waiter runs at once
}

bool signal_from_isr(Event& event) {
  kernel::Kernel& k = kernel::k();
  for (uint8_t i = 0; i < k.deferred_count; ++i)
    if (k.deferred[i] == &event) {  // already queued: count it now, the waiter is readied once
      if (event.pending != 255) event.pending = static_cast<uint8_t>(event.pending + 1);
      return true;
    }
  if (k.deferred_count == kernel::kMaxDeferred) {
    k.deferred_lost = static_cast<uint8_t>(k.deferred_lost + 1);
    return false;
  }
  k.deferred[k.deferred_count] = &event;
  k.deferred_count = static_cast<uint8_t>(k.deferred_count + 1);
  return true;
}

}  // namespace os
