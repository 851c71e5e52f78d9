// cm5_os's host port: the same kernel (os/*.cpp) in the host simulation, one
// per simulated CM5 (mcu::host::Mcu), deterministic.
//
// How it differs from the AVR (os/avr/os_port.hpp), in words:
// - Each thread is a ucontext coroutine on its own stack, kStackScale times
//   the bytes asked for (x86-64 frames, and ASan's, are larger); the pool is
//   counted in target bytes, so create() fails where it would on the chip.
// - Code takes no simulated time. A thread gives the CPU back to the
//   simulation only in os::busy(us) (its CPU time) and in the idle thread;
//   the tick and the interrupts (received bytes) are taken there, on the
//   running thread's coroutine, as the AVR takes them on its stack. Kernel
//   calls switch between coroutines at once, in zero time.
// - So preemption falls at the same instants on every run: two runs with
//   the same inputs are the same, switch for switch.
// - The 1 kHz tick is every second tick of the HAL's 2 kHz clock.
// - The canary and the reserve are checked on the coroutine's stack, as on
//   the AVR, with a reserve for the host's frames.
#pragma once
#include <stdint.h>

namespace os {
namespace port {

using StackBytes = uint32_t;
constexpr uint16_t kStackScale = 256;
// Room for the interrupt service and the switch on the coroutine's stack
// (x86-64 with ASan): the same rule as the AVR's 48 bytes.
constexpr uint16_t kReserveBytes = 8192;

void yield();  // kernel::yield_slow(): the host has no fast path
void count_switch();
void count_overflow();
uint8_t stack_overflows();
uint32_t switches();

inline void interrupt_window() {}  // interrupts are taken only at the CPU's waits
inline void interrupts_off() {}

void switch_context(uint8_t** from_sp, uint8_t id_from, uint8_t* to_sp, uint8_t id_to);
[[noreturn]] void load_context(uint8_t* to_sp, uint8_t id_to);
uint8_t* prepare_context(uint8_t id, uint8_t* bottom, StackBytes bytes, void (*entry)(void*), void* arg);
uint16_t us_into_tick();
inline const uint8_t* stack_pointer() { return static_cast<const uint8_t*>(__builtin_frame_address(0)); }
// Arms the tick; the first thread runs at the MCU's next poll.
void start(uint8_t* first_sp, uint8_t first_id);

}  // namespace port
}  // namespace os
