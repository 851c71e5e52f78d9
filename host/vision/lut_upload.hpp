// The master's side of the vision module's LUT upload (vision_fw/lut_upload.hpp;
// docs/vision_fw.md, "The LUT upload"): the 2048-entry folded table, 32
// pages, each started by lut_page and sent as 16 WRITEs of lut_offset and 4
// entries; then lut_checksum (CRC-16/MCRF4XX, vision_fw/lut_checksum.hpp)
// and lut_status read back. For any dxl::Master (the virtual bus's
// host::Master, lut_tool's host::PortMaster).
#pragma once
#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <string>

#include "mcu/dxl/master.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/lut_checksum.hpp"
#include "vision_fw/lut_upload.hpp"

namespace host {
namespace vision {

// A 4096-entry table as the module holds it: Y's lowest bit dropped
// (vision_fw::flash_lut_index). Only for a foldable table (lut_is_foldable).
inline vision_fw::FlashLut fold_lut(const vision_fw::Lut& lut) {
  vision_fw::FlashLut folded{};
  for (uint16_t code = 0; code < vision_fw::kLutSize; ++code)
    folded.entry[vision_fw::flash_lut_index(code)] = lut.entry[code];
  return folded;
}

struct LutUploadOptions {
  // Stop after this many entries (a multiple of 4), as a bus cut there
  // would: the tests' cut upload. Past 2048: the whole upload and its check.
  std::size_t stop_after = SIZE_MAX;
  // Tries for the first WRITE: the module may be in a frame, answering only
  // between camera lines (a frame is 122.5 ms; the master's own timeout and
  // retries come on top).
  int first_tries = 20;
};

struct LutUploadResult {
  dxl::Result result = dxl::Result::kOk;  // of the transaction that failed, kOk if none did
  std::string error;                      // empty when the module took the table and checked it valid
  std::size_t entries_sent = 0;
  uint8_t status = 0;                     // lut_status read back at the end
  uint16_t checksum = 0;                  // the table's
};

// A WRITE that programs a page (its last) or checks the table is answered
// once that is done: page erase and write 2 x 4.5 ms on the chip (datasheet
// t_WD_FLASH), the checksum 2.8 ms. The master waits at least this long for
// those answers.
constexpr uint32_t kLutSlowAnswerUs = 20000;

template <class Master>
LutUploadResult upload_lut(Master& master, uint8_t id, const vision_fw::FlashLut& lut,
                           const LutUploadOptions& options = LutUploadOptions()) {
  namespace reg = vision_fw::reg;
  LutUploadResult out;
  out.checksum = vision_fw::lut_checksum(lut);
  auto failed = [&](dxl::Result r, const std::string& what) {
    out.result = r;
    out.error = what + ": " + (r == dxl::Result::kTimeout ? std::string("no answer")
                               : r == dxl::Result::kOk ? "refused (error bits 0x" + std::to_string(master.last_error()) + ")"
                                                       : std::string(dxl::result_name(r)));
    return out;
  };
  // An answer with an error bit (a range error: the module refused it) fails too.
  auto taken = [&](dxl::Result r) { return r == dxl::Result::kOk && master.last_error() == 0; };
  for (uint8_t page = 0; page < vision_fw::kLutPages; ++page) {
    dxl::Result r = master.write_byte(id, reg::lut_page, page);
    for (int tries = 1; page == 0 && r == dxl::Result::kTimeout && tries < options.first_tries; ++tries)
      r = master.write_byte(id, reg::lut_page, page);
    if (!taken(r)) return failed(r, "lut_page " + std::to_string(page));
    for (uint8_t offset = 0; offset < vision_fw::kLutPageSize; offset = static_cast<uint8_t>(offset + 4)) {
      if (out.entries_sent >= options.stop_after) return out;
      const uint8_t* entries = &lut.entry[page * vision_fw::kLutPageSize + offset];
      const uint8_t data[1 + vision_fw::kLutDataBytes] = {offset, entries[0], entries[1], entries[2], entries[3]};
      const uint32_t timeout = master.timeout_us;
      if (offset + 4 == vision_fw::kLutPageSize && master.timeout_us < kLutSlowAnswerUs) master.timeout_us = kLutSlowAnswerUs;
      r = master.write(id, reg::lut_offset, data, sizeof data);
      master.timeout_us = timeout;
      if (!taken(r))
        return failed(r, "page " + std::to_string(page) + " offset " + std::to_string(offset));
      out.entries_sent += vision_fw::kLutDataBytes;
    }
  }
  if (out.entries_sent >= options.stop_after) return out;
  const uint32_t timeout = master.timeout_us;
  if (master.timeout_us < kLutSlowAnswerUs) master.timeout_us = kLutSlowAnswerUs;
  dxl::Result r = master.write_word(id, reg::lut_checksum, out.checksum);
  master.timeout_us = timeout;
  if (!taken(r)) return failed(r, "lut_checksum");
  if ((r = master.read(id, reg::lut_status, 1, &out.status)) != dxl::Result::kOk) return failed(r, "lut_status");
  if (out.status != vision_fw::kLutValid)
    out.error = "checksum mismatch: the module's LUT does not match the table's checksum 0x" + [&] {
      char hex[8];
      std::snprintf(hex, sizeof hex, "%04X", out.checksum);
      return std::string(hex);
    }() + " (lut_status " + std::to_string(out.status) + ")";
  return out;
}

}  // namespace vision
}  // namespace host
