// The boot section's SPM routine refuses every page outside the LUT block,
// whatever address it is given: tests/avr/boot_spm_test (vision_fw's
// routine and flash layout, mk/avr.mk) asks it to program all 128 pages of
// the ATmega8's flash in simavr, whose ATmega8 core runs SPM; only the 32
// pages of 0x1700-0x1EFF may change, the vectors, the code running and the
// boot section never (docs/vision_fw.md, "Memory map").
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "mcu/hal/self_program.hpp"
#include "support/isp_target.hpp"
#include "tests/avr/boot_spm_test/report.hpp"

namespace {

constexpr unsigned kBlockFirstPage = 0x1700 / 64, kBlockEndPage = 0x1F00 / 64;

TEST(SimavrBootSpm, OnlyTheLutBlocksPagesCanBeProgrammed) {
  const std::string elf = host::simavr::avr_image_dir() + "/boot_spm_test.elf";
  auto symbols = host::simavr::data_symbols(elf);
  ASSERT_TRUE(symbols.count("boot_spm_test_report")) << elf;
  const uint16_t base = symbols.at("boot_spm_test_report");
  mcu::host::Scheduler scheduler;
  host::simavr::AvrChip chip(scheduler, elf, "boot_spm_test");
  chip.power_on();
  const uint16_t done = static_cast<uint16_t>(base + offsetof(BootSpmTestReport, done));
  for (int ms = 0; ms < 2000 && !chip.data(done); ms += 10) scheduler.run_until(scheduler.now() + 10 * mcu::host::kMs);
  uint8_t bytes[sizeof(BootSpmTestReport)];
  for (std::size_t i = 0; i < sizeof bytes; ++i) bytes[i] = chip.data(static_cast<uint16_t>(base + i));
  BootSpmTestReport report;
  std::memcpy(&report, bytes, sizeof report);
  ASSERT_TRUE(report.done) << "the image did not finish";
  EXPECT_EQ(report.block_first, 1);

  std::ifstream in(host::simavr::avr_image_dir() + "/boot_spm_test.hex");
  std::stringstream text;
  text << in.rdbuf();
  std::vector<uint8_t> image;
  ASSERT_TRUE(isp::read_intel_hex(text.str(), image));
  image.resize(8192, 0xFF);

  uint16_t before = mcu::self_program::kChecksumInit, after = mcu::self_program::kChecksumInit;
  for (unsigned page = 0; page < kBootSpmTestPages; ++page) {
    const bool in_block = page >= kBlockFirstPage && page < kBlockEndPage;
    const bool said = (report.programmed[page / 8] >> (page % 8)) & 1;
    EXPECT_EQ(said, in_block) << "page " << page << " (0x" << std::hex << page * 64 << ")";
    for (unsigned word = 0; word < 32; ++word) {
      const uint16_t a = static_cast<uint16_t>(page * 64 + 2 * word);
      const uint16_t want = in_block ? boot_spm_test_word(static_cast<uint8_t>(page), static_cast<uint8_t>(word))
                                     : static_cast<uint16_t>(image[a] | image[a + 1] << 8);
      const uint16_t got = static_cast<uint16_t>(chip.flash(a) | chip.flash(static_cast<uint16_t>(a + 1)) << 8);
      ASSERT_EQ(got, want) << "flash 0x" << std::hex << a;
      if (in_block) {
        before = mcu::self_program::checksum_update(mcu::self_program::checksum_update(before, 1), 1);
        after = mcu::self_program::checksum_update(mcu::self_program::checksum_update(after, static_cast<uint8_t>(want)),
                                                   static_cast<uint8_t>(want >> 8));
      }
    }
  }
  EXPECT_EQ(report.checksum_before, before) << "the boot section's CRC of the block as linked";
  EXPECT_EQ(report.checksum_after, after) << "and as programmed";
}

}  // namespace
