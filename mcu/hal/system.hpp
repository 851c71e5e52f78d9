// Interrupts, critical sections, idle and flash-resident data.
//
// The backend's port.hpp supplies the inline parts (CriticalSection,
// MCU_FLASH, flash_read, instance<T>); this header states the contract.
#pragma once
#include <stdint.h>
#include "port.hpp"

namespace mcu {

// A scope in which no interrupt runs; restores the previous state on exit,
// so sections nest. Use it to read a multi-byte value an interrupt writes.
//   { mcu::CriticalSection cs; copy = shared; }
using CriticalSection = port::CriticalSection;

// Sleeps until an interrupt has called wake() since the previous call;
// returns at once if one already has. Race-free: the check and the sleep
// are atomic. Interrupts that leave no work (most received bytes) do not
// wake the main loop.
void idle();

// From an interrupt: the main loop has work (the tick and transmit-complete
// interrupts always call it; a firmware's receive entry calls it when a
// packet left events).
void wake();

// An unsigned integer of at least 24 bits: 3 bytes on the AVR (avr-gcc's
// __uint24), 4 on the host. For sums that outgrow 16 bits and never 24,
// where RAM counts (vision_fw's region sums: 20 regions, 40 B).
using port::uint24;

// MCU_FLASH puts a constant object in flash (PROGMEM on the AVR);
// flash_read(&object) reads it back (a plain copy on the host).
using port::flash_read;

// A string in flash: MCU_FLASH_STRING("text") is a FlashString whose chars
// flash_read(&s.chars[i]) reads (on the AVR a PROGMEM array: the literal never
// takes RAM; a plain literal on the host). A type of its own, so a RAM string and
// a flash string cannot be mixed up.
struct FlashString {
  const char* chars;
};

// The one object of type T of the running firmware. On the AVR it is a
// static object at a fixed address (no pointer, no overhead); on the host
// each simulated MCU has its own, so many instances of a firmware run in one
// process. T must be trivially constructible: it starts zeroed at each reset.
using port::instance;

}  // namespace mcu
