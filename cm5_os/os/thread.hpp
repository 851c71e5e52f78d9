// The thread table's entry (thesis 4.1.2, fig. 4.3: the scheduler's static
// table of threads, each with its own stack area). 18 bytes a thread on the AVR.
#pragma once
#include <stdint.h>
#include "os_port.hpp"

namespace os {

struct Mutex;

enum class State : uint8_t {
  kDormant,     // no task: never assigned, finished or killed
  kReady,       // running or runnable
  kSleeping,    // sleep(ticks): until wake_at, or wake(id)
  kWaitEvent,   // Event::wait: until signalled (or wake_at when timed)
  kWaitMutex,   // Mutex::lock: until the owner hands it over
  kStopped,     // stack overflow: never runs again until assign()
};

enum class Error : uint8_t {
  kNone,
  kStackOverflow,  // the canary was overwritten or the stack pointer was below it
};

struct Thread {
  State state;            // first: the scheduler's scan reads these two
  uint8_t priority;       // effective: raised by priority inheritance
  uint8_t* sp;            // saved stack pointer while switched out (AVR)
  uint8_t* stack_bottom;  // lowest byte of the area: the canary
  port::StackBytes stack_bytes;  // of the area (the host's are port::kStackScale times larger)
  uint16_t wake_at;       // tick to wake at (kSleeping, timed kWaitEvent)
  void* waiting_on;       // the Event or Mutex while blocked
  Mutex* held;            // mutexes owned, linked through Mutex::next_held
  uint8_t base_priority;  // as created; higher runs first, 0 is the idle's
  Error error;
  uint8_t flags;          // kTimed, kTimedOut
  uint8_t id;             // the index in the table
};

constexpr uint8_t kTimed = 1 << 0;
constexpr uint8_t kTimedOut = 1 << 1;

}  // namespace os
