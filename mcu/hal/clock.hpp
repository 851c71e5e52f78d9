// The tick timer: the timebase of every firmware in the family.
//
// One tick is 500 us (2 kHz), the servo's control period (thesis 4.1.1 asks
// for a faster loop than the stock firmware's; OpenServo runs at 100 Hz).
// An image with no control loop may set a slower rate with -DMCU_TICK_HZ
// (2000 or 250 on the AVR, mcu/avr/clock.cpp): the vision module, whose
// only use of the tick is the parser's 100 ms timeout, takes 250 Hz, so
// the interrupt costs a region frame some 1,100 cycles, not 7,000
// (docs/vision_fw.md).
#pragma once
#include <stdint.h>

#ifndef MCU_TICK_HZ
#define MCU_TICK_HZ 2000
#endif

namespace mcu {
namespace clock {

constexpr uint16_t kTickHz = MCU_TICK_HZ;
constexpr uint16_t ticks_of_ms(uint16_t ms) { return static_cast<uint16_t>(static_cast<uint32_t>(ms) * kTickHz / 1000); }

void init();

// Free-running tick count; wraps at 65536 (32.8 s). Safe in interrupts.
uint16_t ticks();

// Ticks elapsed since the previous call (saturates at 255): the main loop
// runs its control step when this is non-zero.
uint8_t take_ticks();

}  // namespace clock
}  // namespace mcu
