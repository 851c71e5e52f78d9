// cm5_os's limits: everything is static (thesis 4.1.2: "a static limited
// number of threads"), sized here, so make size counts every stack.
#pragma once
#include <stdint.h>

namespace os {

constexpr uint8_t kMaxThreads = 8;  // the idle thread included
// Priorities 1..kMaxPriority (0 is the idle's): one ready mask a level, so
// the pick is two table look-ups (os/scheduler.cpp). Eight threads need no
// more levels than eight.
constexpr uint8_t kMaxPriority = 7;
constexpr uint16_t kTickHz = 1000;  // Timer3 compare A, os/tick.cpp
// Every thread's stack is carved from one pool, in creation order, so an
// overflow runs into the previously created thread's area.
constexpr uint16_t kStackPoolBytes = 2048;
constexpr uint16_t kIdleStackBytes = 128;  // with the bus: a tick with a receive interrupt on top (docs/cm5_os.md, RAM)
// The canary: two bytes at the bottom (lowest address) of each stack.
constexpr uint8_t kCanaryBytes = 2;
constexpr uint8_t kCanaryLow = 0xC3;
constexpr uint8_t kCanaryHigh = 0x5A;
// The room a preemption needs below a thread's own frames: the tick
// interrupt's 18 bytes, os_tick and the scheduler's frames, the switch's 20
// (os/context.cpp). At every switch the stack pointer must leave it free
// above the canary, else the thread counts as overflowed (os/stack_check.cpp).
constexpr uint8_t kPreemptionReserveBytes = 48;
constexpr uint16_t kMinStackBytes = 80;
static_assert(kIdleStackBytes >= kMinStackBytes, "the idle thread is created like any other");

}  // namespace os
