// make flash-<fw> as a team runs it, with avrdude for real: the programmer
// is an STK500v1 on a pseudo-terminal with the board's chip behind it
// (tests/support/isp_target.hpp), so the command line mk/flash.mk builds,
// the part, the fuses and the image all go through avrdude's own checks
// and verify. The fuse bytes expected here are spelled out bit by bit from
// the ATmega8 and ATmega128 datasheets ("Fuse Bits"); mk/avr.mk is the one
// place the build has them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.hpp"
#include "support/isp_target.hpp"

namespace {

using std::chrono::milliseconds;

// A fuse byte with the named bits programmed (0), the others 1.
constexpr uint8_t programmed(std::initializer_list<int> bits) {
  uint8_t v = 0xFF;
  for (int b : bits) v = static_cast<uint8_t>(v & ~(1u << b));
  return v;
}

// ATmega8 (and ATmega128) fuse low byte: BODLEVEL 7, BODEN 6, SUT1..0 5..4, CKSEL3..0 3..0.
// A 16 MHz crystal is CKSEL 1111 with CKOPT programmed, SUT 11 its slow
// rising power start-up; BODEN and BODLEVEL programmed: brown-out at 4.0 V.
constexpr int kBodLevel = 7, kBodEn = 6;
constexpr uint8_t kLowFuse = programmed({kBodLevel, kBodEn});
// ATmega8 fuse high byte: RSTDISBL 7, WDTON 6, SPIEN 5, CKOPT 4, EESAVE 3, BOOTSZ1..0 2..1, BOOTRST 0.
// ATmega128: OCDEN 7, JTAGEN 6, SPIEN 5, CKOPT 4, EESAVE 3, BOOTSZ1..0 2..1, BOOTRST 0.
// Programmed: SPIEN (ISP stays possible), CKOPT (full swing above 8 MHz),
// EESAVE (a reflash keeps the ID); reset kept, watchdog, JTAG, on-chip debug and the boot vector off.
constexpr int kSpiEn = 5, kCkOpt = 4, kEeSave = 3;
constexpr uint8_t kHighFuse = programmed({kSpiEn, kCkOpt, kEeSave});
// ATmega128 extended: M103C 1, WDTON 0; neither programmed (no ATmega103 mode).
constexpr uint8_t kExtendedFuse = programmed({});
static_assert(kLowFuse == 0x3F && kHighFuse == 0xC7 && kExtendedFuse == 0xFF, "the datasheet bits");
// BOOTSZ1..0 left at 11 is the ATmega8's smallest boot section, 128 words
// at 0x1F00, and BOOTRST unprogrammed resets to 0: vision_fw's SPM routine
// lives there (docs/flashing.md), the others leave it unused.
// Lock byte: LB1 0, LB2 1, BLB01 2, BLB02 3, BLB11 4, BLB12 5 (7..6 unused).
// vision_fw programs BLB11 alone: boot lock mode 2, SPM may not write the
// boot section (its own routine); the application section stays writable by
// SPM (the LUT block) and ISP reads and writes everything (LB1, LB2 unprogrammed).
constexpr int kBlb11 = 4;
constexpr uint8_t kNoLocks = programmed({});
constexpr uint8_t kVisionLock = programmed({kBlb11});
static_assert(kNoLocks == 0xFF && kVisionLock == 0xEF, "the datasheet bits");

struct FlashRun {
  int exit_code = -1;
  std::string output;
};

// make flash-<fw> with the programmer on `port` (from the repository root,
// as make test runs; the calling make's flags are not passed on).
FlashRun make_flash(const std::string& firmware, const std::string& port) {
  FlashRun run;
  child::ChildProcess make;
  std::string error;
  const std::string command = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory flash-" + firmware +
                              " PROGRAMMER=stk500v1 PORT=" + port + " 2>&1";
  if (!make.start("/bin/sh", {"-c", command}, error)) {
    ADD_FAILURE() << error;
    return run;
  }
  int status = 0;
  if (!make.wait_for_exit(milliseconds(60000), status)) {
    ADD_FAILURE() << command << ": still running after 60 s";
    make.signal(SIGKILL);
    make.wait_for_exit(milliseconds(2000), status);
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.output = make.stdout_text();
  return run;
}

std::vector<uint8_t> hex_image(const std::string& firmware) {
  std::ifstream in(child::avr_dir() + "/" + firmware + ".hex");
  std::stringstream text;
  text << in.rdbuf();
  std::vector<uint8_t> image;
  EXPECT_TRUE(isp::read_intel_hex(text.str(), image)) << firmware << ".hex";
  return image;
}

struct Board {
  const char* firmware;
  const isp::Chip* chip;
};

class IspFlash : public ::testing::TestWithParam<Board> {};

TEST_P(IspFlash, TheFusesAndTheImageGoInAndAvrdudeVerifiesThem) {
  const Board& board = GetParam();
  isp::Target target(*board.chip);
  std::string error;
  ASSERT_TRUE(target.start(error)) << error;
  const FlashRun run = make_flash(board.firmware, target.port());
  target.stop();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("bytes of flash verified"), std::string::npos) << run.output;

  EXPECT_EQ(target.lfuse(), kLowFuse);
  EXPECT_EQ(target.hfuse(), kHighFuse);
  if (board.chip == &isp::kAtmega128) EXPECT_EQ(target.efuse(), kExtendedFuse);
  else EXPECT_EQ(target.efuse(), board.chip->efuse);  // the ATmega8 has none
  const bool vision = std::string(board.firmware) == "vision_fw";
  EXPECT_EQ(target.lock_bits(), vision ? kVisionLock : kNoLocks) << "no ISP lock bits: ISP can always flash it again";
  EXPECT_EQ(target.chip_erases(), 1);

  // The chip holds the image, erased after it.
  const std::vector<uint8_t> image = hex_image(board.firmware);
  const std::vector<uint8_t> flash = target.flash();
  ASSERT_GT(image.size(), 1000u);
  ASSERT_LE(image.size(), flash.size());
  EXPECT_TRUE(std::equal(image.begin(), image.end(), flash.begin())) << "the flash differs from the image";
  EXPECT_TRUE(std::all_of(flash.begin() + static_cast<long>(image.size()), flash.end(), [](uint8_t b) { return b == 0xFF; }));
}

INSTANTIATE_TEST_SUITE_P(EveryBoard, IspFlash,
                         ::testing::Values(Board{"servo_fw", &isp::kAtmega8}, Board{"servo_fw_rx28", &isp::kAtmega8},
                                           Board{"servo_fw_rx64", &isp::kAtmega8}, Board{"io_fw", &isp::kAtmega8},
                                           Board{"vision_fw", &isp::kAtmega8}, Board{"cm5_os", &isp::kAtmega128}),
                         [](const ::testing::TestParamInfo<Board>& info) { return std::string(info.param.firmware); });

TEST(IspFlashRefused, AChipOfAnotherPartIsLeftAsItWas) {
  isp::Target target(isp::kAtmega8);  // an ATmega8 where the CM5's ATmega128 should be
  std::string error;
  ASSERT_TRUE(target.start(error)) << error;
  const FlashRun run = make_flash("cm5_os", target.port());
  target.stop();
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("expected signature for ATmega128"), std::string::npos) << run.output;
  EXPECT_EQ(target.lfuse(), isp::kAtmega8.lfuse);
  EXPECT_EQ(target.hfuse(), isp::kAtmega8.hfuse);
  EXPECT_EQ(target.chip_erases(), 0);
  const std::vector<uint8_t> flash = target.flash();
  EXPECT_TRUE(std::all_of(flash.begin(), flash.end(), [](uint8_t b) { return b == 0x5A; })) << "the old firmware stays";
}

TEST(IspFlashRefused, AnUnknownFirmwareSaysWhichThereAre) {
  const FlashRun run = make_flash("servo_fw_ax18", "/dev/null");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("flash: no firmware 'servo_fw_ax18' (one of: servo_fw servo_fw_rx28"), std::string::npos)
      << run.output;
}

}  // namespace
