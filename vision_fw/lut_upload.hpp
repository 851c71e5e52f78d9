// The colour LUT's upload over the bus into the module's flash (issue 4;
// docs/vision_fw.md, "The LUT upload"): the master writes the 32 pages of
// the 2048-entry table through the control table, 4 bytes a WRITE, into
// the chip's own SPM page buffer; the boot section's routine
// (mcu/hal/self_program.hpp) programs a page when its 64th byte is in, and
// a last WRITE of lut_checksum checks the whole block (lut_checksum.hpp).
// Registers (control_table.def):
//   lut_page       writing it starts that page: an empty page buffer, status loading
//   lut_offset     a WRITE of lut_offset and lut_data, lut_data_2: 4 bytes at
//                  that offset of the page, in order (0, 4, ... 60); the same
//                  offset again is a retry, taken as done; any other refused
//   lut_checksum   writing it checks the block: valid (and stored) or bad checksum
//   lut_status     LutStatus
#pragma once
#include <stdint.h>
#include "colour_lut.hpp"
#include "mcu/hal/self_program.hpp"

namespace vision_fw {

enum LutStatus : uint8_t {
  kLutInvalid = 0,      // the block matches no checksum it should (a cut upload): no frames
  kLutValid = 1,        // the built-in table, or the last upload that checked out
  kLutLoading = 2,      // a page was started since the last check: no frames
  kLutBadChecksum = 3,  // the last check failed: no frames
};

constexpr uint8_t kLutPageSize = mcu::self_program::kPageSize;
constexpr uint8_t kLutPages = kFlashLutSize / kLutPageSize;
constexpr uint8_t kLutDataBytes = 4;  // a data WRITE: lut_offset, then 4 bytes
// The checksum of the last upload that checked out, low byte first, at the
// end of the EEPROM (the table's EEPROM area is at its start, 0-20:
// dxl::EepromImage).
constexpr uint16_t kLutChecksumEeprom = 510;

// The upload's memory (part of vision_fw::State; zeroed at reset).
struct LutUpload {
  uint8_t filled;  // bytes of the page buffer written for lut_page (kLutPageSize: none may follow)
  uint8_t store;   // checksum bytes still to store in EEPROM
};

// The module's LUT block, where it is read (the host: this MCU's copy).
inline const uint8_t* lut_block() { return mcu::self_program::block(kDefaultFlashLut.entry, kFlashLutSize); }

// At reset: the block's checksum into lut_checksum, and lut_status valid
// when it is the stored one or the built-in table's.
void lut_init(uint8_t* regs);
// A WRITE at `address` as check_write sees it (before the bytes are
// stored): fills, programs, checks; kRangeError refuses it.
uint8_t lut_write(LutUpload& upload, uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count);
// The main loop's share: the checked checksum into EEPROM, a byte at a time.
void lut_service(LutUpload& upload, const uint8_t* regs);

}  // namespace vision_fw
