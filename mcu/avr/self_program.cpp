#include "../hal/self_program.hpp"

#include <avr/io.h>
#include <stdint.h>

// mcu/avr/boot_spm.S, in the boot section.
extern "C" void mcu_boot_fill(uint16_t address, uint16_t word);
extern "C" uint8_t mcu_boot_program(uint16_t address);
extern "C" uint16_t mcu_boot_block_checksum();

// The ATmega8's 64-byte pages only (the ATmega128's are 256 B: no image of
// it rewrites its flash).
#if SPM_PAGESIZE == 64
namespace mcu {
namespace self_program {

static_assert(kPageSize == SPM_PAGESIZE, "the part's page");

const uint8_t* block(const uint8_t* object, uint16_t) { return object; }
void fill(const uint8_t* address, uint16_t word) { mcu_boot_fill(reinterpret_cast<uintptr_t>(address), word); }
bool program(const uint8_t* address) { return mcu_boot_program(reinterpret_cast<uintptr_t>(address)) == 0; }
uint16_t block_checksum() { return mcu_boot_block_checksum(); }

}  // namespace self_program
}  // namespace mcu
#endif
