#include <avr/eeprom.h>
#include "../hal/eeprom.hpp"

namespace mcu {
namespace eeprom {

uint16_t size() { return E2END + 1; }
bool busy() { return !eeprom_is_ready(); }
// avr-libc waits only for a previous write, which busy() has ruled out.
void write(uint16_t address, uint8_t value) { eeprom_write_byte(reinterpret_cast<uint8_t*>(address), value); }

}  // namespace eeprom
}  // namespace mcu
