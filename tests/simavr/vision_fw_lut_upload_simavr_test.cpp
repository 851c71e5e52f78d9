// The LUT upload into the real vision_fw image's flash (build/avr/vision_fw.elf)
// in simavr, over the virtual bus with the camera on its pins
// (docs/vision_fw.md, "The LUT upload"): simavr 1.6's ATmega8 core runs
// SPM (page buffer, page erase, page write) on its flash, so the image's own
// boot-section routine does the writing. A whole upload changes the regions
// of the camera's frame as the new table says and is still valid after a
// reset; an upload cut after any 4-entry WRITE, then a reset, leaves a module
// that answers, its flash outside the LUT block byte for byte the .hex's,
// and lut_status invalid; a page outside the block is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <tuple>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "host/simavr/avr_chip.hpp"
#include "host/simavr/camera_part.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/lut_upload.hpp"
#include "host/vision/simavr_frames.hpp"
#include "support/region_keys.hpp"
#include "support/simavr_vision_on_bus.hpp"
#include "support/isp_target.hpp"
#include "support/packets.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/lut_checksum.hpp"
#include "vision_fw/lut_upload.hpp"

namespace {

using mcu::host::kMs;
namespace reg = vision_fw::reg;
// The memory map (mk/avr.mk, docs/vision_fw.md).
constexpr uint16_t kBlockStart = 0x1700, kBlockEnd = 0x1F00, kFlashSize = 0x2000;

using region_keys::key;
using region_keys::sorted;
using region_keys::keys;

// A table unlike the built-in one on every page: no field (green is
// unknown), and each page's first entry cyan.
vision_fw::FlashLut new_table() {
  vision_fw::FlashLut lut = vision_fw::kDefaultFlashLut;
  for (uint16_t i = 0; i < vision_fw::kFlashLutSize; ++i) {
    if (lut.entry[i] == vision_fw::kGreen) lut.entry[i] = vision_fw::kUnknown;
    if (i % vision_fw::kLutPageSize == 0) lut.entry[i] = vision_fw::kCyan;
  }
  return lut;
}
vision_fw::Lut unfolded(const vision_fw::FlashLut& folded) {
  vision_fw::Lut lut{};
  for (uint16_t code = 0; code < vision_fw::kLutSize; ++code) lut.entry[code] = folded.entry[vision_fw::flash_lut_index(code)];
  return lut;
}

// The image as avrdude would write it: the .hex, 0xFF where it has nothing.
std::vector<uint8_t> hex_flash() {
  std::ifstream in(host::simavr::avr_image_dir() + "/vision_fw.hex");
  std::stringstream text;
  text << in.rdbuf();
  std::vector<uint8_t> image;
  EXPECT_TRUE(isp::read_intel_hex(text.str(), image)) << "vision_fw.hex";
  image.resize(kFlashSize, 0xFF);
  return image;
}

class SimavrVisionLutUpload : public SimavrVisionOnBus {
 protected:
  void reset() {
    chip->power_off();
    chip->power_on();
    run_for(10 * kMs);  // init's checksum of the block: some 3 ms
  }
  std::vector<uint8_t> block() const {
    std::vector<uint8_t> out;
    for (uint16_t a = kBlockStart; a < kBlockEnd; ++a) out.push_back(chip->flash(a));
    return out;
  }
  // The flash outside the LUT block against the .hex; the first address that differs, or -1.
  int firmware_differs_at(const std::vector<uint8_t>& image) const {
    for (uint32_t a = 0; a < kFlashSize; ++a) {
      if (a >= kBlockStart && a < kBlockEnd) continue;
      if (chip->flash(static_cast<uint16_t>(a)) != image[a]) return static_cast<int>(a);
    }
    return -1;
  }
  std::vector<vision_fw::RegionResult> one_frames_regions() {
    uint8_t start = read_byte(reg::frame_counter);
    for (int attempt = 0; attempt < 5; ++attempt) {
      uint8_t now = start;
      for (int waits = 0; now == start && waits < 100; ++waits) {
        run_for(5 * kMs);
        now = read_byte(reg::frame_counter);
      }
      host::vision::BusRegions got = host::vision::read_bus_regions(master, kId);
      EXPECT_EQ(got.result, dxl::Result::kOk);
      if (!got.torn) return sorted(got.regions);
      start = now;
    }
    ADD_FAILURE() << "no read in a blanking interval";
    return {};
  }
};

TEST_F(SimavrVisionLutUpload, TheImageBootsWithTheBuiltInTableValidAndItsChecksum) {
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutValid);
  uint16_t checksum = 0;
  ASSERT_EQ(master.read_word(kId, reg::lut_checksum, checksum), dxl::Result::kOk);
  EXPECT_EQ(checksum, vision_fw::lut_checksum(vision_fw::kDefaultFlashLut)) << "the boot section's CRC is the host's";
  std::vector<uint8_t> image = hex_flash();
  EXPECT_EQ(firmware_differs_at(image), -1);
  EXPECT_TRUE(std::equal(image.begin() + kBlockStart, image.begin() + kBlockEnd, vision_fw::kDefaultFlashLut.entry));
}

TEST_F(SimavrVisionLutUpload, AWholeUploadChangesTheRegionsAndIsValidAfterAReset) {
  const vision_fw::FlashLut table = new_table();
  auto before = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  auto expected = sorted(host::vision::frame_regions(frame, unfolded(table), 4));
  ASSERT_NE(keys(expected), keys(before)) << "the new table must change the frame's regions";
  EXPECT_EQ(keys(one_frames_regions()), keys(before));

  const mcu::host::Time started = scheduler.now();
  host::vision::LutUploadResult up = host::vision::upload_lut(master, kId, table);
  const double upload_ms = static_cast<double>(scheduler.now() - started) / kMs;
  ASSERT_TRUE(up.error.empty()) << up.error;
  EXPECT_EQ(up.status, vision_fw::kLutValid);
  EXPECT_EQ(up.entries_sent, vision_fw::kFlashLutSize);
  std::vector<uint8_t> image = hex_flash();
  EXPECT_EQ(block(), std::vector<uint8_t>(table.entry, table.entry + vision_fw::kFlashLutSize));
  EXPECT_EQ(firmware_differs_at(image), -1);

  auto regions = one_frames_regions();
  ASSERT_EQ(regions.size(), expected.size());
  for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;

  run_for(30 * kMs);  // the checksum into EEPROM: two bytes, 8.5 ms each
  reset();
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutValid);
  regions = one_frames_regions();
  ASSERT_EQ(regions.size(), expected.size());
  for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;
  EXPECT_EQ(firmware_differs_at(image), -1);
  std::printf("LUT upload over the bus at 1 Mbps in simavr: %.1f ms for 2048 entries (32 pages, %zu WRITEs; "
              "simavr's SPM takes no time, the chip's page erase + write some 9 ms a page); stack margin %d B\n",
              upload_ms, static_cast<size_t>(vision_fw::kFlashLutSize / vision_fw::kLutDataBytes), chip->stack_margin());
  RecordProperty("upload_ms", std::to_string(upload_ms));
}

TEST_F(SimavrVisionLutUpload, AnUploadCutAfterAnyWriteLeavesAFirmwareThatBootsAndAnswers) {
  const vision_fw::FlashLut table = new_table();
  const std::vector<uint8_t> image = hex_flash();
  // Cuts at and around every page boundary of the first pages, inside
  // pages, and the whole table without its checksum.
  std::vector<size_t> cuts = {0, 4, 8, 32, 60, 64, 68, 124, 128, 132, 1020, 1024, 1028, 1984, 2040, 2044, 2048};
  for (size_t cut : cuts) {
    SCOPED_TRACE("cut after " + std::to_string(cut) + " entries");
    host::vision::LutUploadOptions options;
    options.stop_after = cut;
    host::vision::LutUploadResult up = host::vision::upload_lut(master, kId, table, options);
    ASSERT_TRUE(up.error.empty()) << up.error;
    ASSERT_EQ(up.entries_sent, cut);
    if (cut > 0) {
      EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutLoading);
    }
    if (cut < vision_fw::kFlashLutSize) {
      // And the next WRITE cut on the wire after 1..10 of its 11 bytes.
      const uint8_t* e = &table.entry[cut];
      std::vector<uint8_t> next =
          test::instruction(kId, dxl::kWrite, {reg::lut_offset, static_cast<uint8_t>(cut % vision_fw::kLutPageSize), e[0], e[1], e[2], e[3]});
      master_port.send(next.data(), static_cast<uint8_t>(1 + cut % (next.size() - 1)));
      run_for(2 * kMs);
    }
    reset();
    EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
    EXPECT_EQ(firmware_differs_at(image), -1) << "the firmware outside the LUT block is the .hex's";
    // The pages written before the cut hold the new table, the rest what was there.
    std::vector<uint8_t> now = block();
    size_t written = cut / vision_fw::kLutPageSize * vision_fw::kLutPageSize;
    std::vector<uint8_t> want(table.entry, table.entry + written);
    want.insert(want.end(), vision_fw::kDefaultFlashLut.entry + written, vision_fw::kDefaultFlashLut.entry + vision_fw::kFlashLutSize);
    EXPECT_TRUE(now == want) << "pages past the cut changed";
    bool unchanged = written == 0;
    EXPECT_EQ(read_byte(reg::lut_status), unchanged ? vision_fw::kLutValid : vision_fw::kLutInvalid);
    if (!unchanged) {
      uint8_t counter = read_byte(reg::frame_counter);
      run_for(300 * kMs);
      EXPECT_EQ(read_byte(reg::frame_counter), counter) << "no frames with an invalid LUT";
    }
    // Back to the built-in table for the next cut: a whole upload.
    host::vision::LutUploadResult back = host::vision::upload_lut(master, kId, vision_fw::kDefaultFlashLut);
    ASSERT_TRUE(back.error.empty()) << back.error;
    run_for(30 * kMs);
  }
}

TEST_F(SimavrVisionLutUpload, APageOutsideTheBlockOrOutOfOrderIsRefused) {
  const std::vector<uint8_t> image = hex_flash();
  ASSERT_EQ(master.write_byte(kId, reg::lut_page, vision_fw::kLutPages), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), dxl::kRangeError);
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutValid) << "nothing started";
  // Data before a page is started, out of order, not a multiple of 4, or short.
  auto refused = [&](const uint8_t* data, uint8_t count) {
    return master.write(kId, reg::lut_offset, data, count) == dxl::Result::kOk && master.last_error() == dxl::kRangeError;
  };
  auto taken = [&](const uint8_t* data) {
    return master.write(kId, reg::lut_offset, data, 5) == dxl::Result::kOk && master.last_error() == 0;
  };
  const uint8_t data[5] = {0, 1, 2, 3, 4};
  EXPECT_TRUE(refused(data, 5)) << "no page started";
  ASSERT_EQ(master.write_byte(kId, reg::lut_page, 3), dxl::Result::kOk);
  EXPECT_EQ(master.last_error(), 0);
  const uint8_t skip[5] = {8, 1, 2, 3, 4}, odd[5] = {2, 1, 2, 3, 4};
  EXPECT_TRUE(refused(skip, 5));
  EXPECT_TRUE(refused(odd, 5));
  EXPECT_TRUE(refused(data, 3));
  EXPECT_TRUE(taken(data));
  EXPECT_TRUE(taken(data)) << "the same offset again: a retry";
  EXPECT_EQ(firmware_differs_at(image), -1);
  EXPECT_TRUE(std::equal(image.begin() + kBlockStart, image.begin() + kBlockEnd, block().begin())) << "no page programmed";
  // A wrong checksum is reported, and the module runs no frames.
  master.timeout_us = host::vision::kLutSlowAnswerUs;  // the check: 2.8 ms before the answer
  ASSERT_EQ(master.write_word(kId, reg::lut_checksum, 0x1234), dxl::Result::kOk);
  master.timeout_us = 2000;
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutBadChecksum);
  run_for(400 * kMs);  // the frame under way when the page started ends: its VSYNC wait and 120 lines
  uint8_t counter = read_byte(reg::frame_counter);
  run_for(300 * kMs);
  EXPECT_EQ(read_byte(reg::frame_counter), counter) << "no frames with a bad table";
}

}  // namespace
