// boot_spm_test: the boot section's SPM routine (mcu/avr/boot_spm.S, as
// vision_fw links it: the block 0x1700-0x1EFF, the routine at 0x1F00) asked
// to program every page of the ATmega8's flash, the vectors, this code and
// the boot section included, each through an address inside the page: the
// simavr test checks that only the block's 32 pages changed
// (tests/simavr/boot_spm_simavr_test.cpp).
#include <avr/pgmspace.h>
#include <stdint.h>

#include "mcu/hal/self_program.hpp"
#include "report.hpp"

extern "C" {
BootSpmTestReport boot_spm_test_report;
}

namespace {
// The block's object, as vision_fw's LUT: ones.
struct Block {
  uint8_t bytes[MCU_FLASH_BLOCK_SIZE];
};
constexpr Block make_block() {
  Block b{};
  for (uint16_t i = 0; i < MCU_FLASH_BLOCK_SIZE; ++i) b.bytes[i] = 1;
  return b;
}
constexpr Block kBlock MCU_FLASH_BLOCK = make_block();
}  // namespace

int main() {
  BootSpmTestReport& r = boot_spm_test_report;
  r.block_first = pgm_read_byte(&kBlock.bytes[0]);
  r.checksum_before = mcu::self_program::block_checksum();
  for (uint8_t page = 0; page < kBootSpmTestPages; ++page) {
    const uint8_t* start = reinterpret_cast<const uint8_t*>(static_cast<uintptr_t>(page) * mcu::self_program::kPageSize);
    for (uint8_t word = 0; word < mcu::self_program::kPageSize / 2; ++word)
      mcu::self_program::fill(start + 2 * word, boot_spm_test_word(page, word));
    if (mcu::self_program::program(start + 37)) r.programmed[page / 8] |= static_cast<uint8_t>(1 << (page % 8));
  }
  r.checksum_after = mcu::self_program::block_checksum();
  r.done = 1;
  for (;;) {
  }
}
