// The on-chip EEPROM: reads at once, writes one byte at a time in the
// background (8.5 ms a byte on the ATmega8), so nothing waits for it.
#pragma once
#include <stdint.h>
#include "system.hpp"  // the backend's port.hpp: eeprom_read

namespace mcu {
namespace eeprom {

uint16_t size();
__attribute__((always_inline)) inline uint8_t read(uint16_t address) { return port::eeprom_read(address); }  // valid while !busy()
bool busy();
void write(uint16_t address, uint8_t value);  // starts a write; requires !busy()

}  // namespace eeprom
}  // namespace mcu
