// vision_fw's colour code and LUT (thesis 10.2, table 10.2), the test LUT
// builder and the BT.601 conversion of the test image helper.
#include <gtest/gtest.h>

#include <set>

#include "support/image.hpp"
#include "support/lut_builder.hpp"
#include "vision_fw/colour_lut.hpp"

namespace {

using namespace vision_fw;

TEST(VisionLut, CodePacksTheThreeNibbles) {
  EXPECT_EQ(colour_code(0xA, 0xB, 0xC), 0xABC);
  EXPECT_EQ(colour_code(0x1F, 0x2E, 0x3D), 0xFED);  // only the low nibble of each
  // From camera bytes only the 4 MSBs count (the port's wired bits).
  EXPECT_EQ(colour_code_of_bytes(0xAB, 0xCD, 0xEF), 0xACE);
  EXPECT_EQ(colour_code_of_bytes(0x0F, 0x0F, 0x0F), 0x000);
}

TEST(VisionLut, DefaultTableIsItsRuleAndHoldsEveryClass) {
  std::set<int> classes;
  for (unsigned code = 0; code < kLutSize; ++code) {
    uint8_t c = lut_class(kDefaultLut.entry, static_cast<uint16_t>(code));
    ASSERT_EQ(c, default_class(code >> 8, (code >> 4) & 0xF, code & 0xF)) << code;
    ASSERT_LT(c, kColourCount);
    classes.insert(c);
  }
  EXPECT_EQ(classes.size(), static_cast<size_t>(kColourCount));  // unknown and the 8 objects
}

// The module's flash holds the table folded (Y's lowest bit dropped): the
// default one folds without a change, so the chip classifies as the host.
TEST(VisionLut, TheModulesFoldedTableClassifiesAsTheFullOne) {
  ASSERT_TRUE(lut_is_foldable(kDefaultLut));
  for (unsigned code = 0; code < kLutSize; ++code)
    ASSERT_EQ(flash_lut_class(kDefaultFlashLut.entry, static_cast<uint16_t>(code)), kDefaultLut.entry[code]) << code;
  EXPECT_EQ(flash_lut_index(0xFFF), kFlashLutSize - 1);
  EXPECT_EQ(flash_lut_index(0x2AB), flash_lut_index(0x3AB));  // Y 2 and 3: one entry
  EXPECT_NE(flash_lut_index(0x3AB), flash_lut_index(0x4AB));
  Lut split = kDefaultLut;
  split.entry[colour_code(5, 7, 7)] = kCyan;  // Y 5 differs from Y 4
  EXPECT_FALSE(lut_is_foldable(split));
}

TEST(VisionLut, DefaultTableClassifiesPureColoursThroughBt601) {
  struct Case {
    uint8_t r, g, b, expected;
  };
  const Case cases[] = {
      {255, 255, 255, kWhite}, {0, 0, 0, kBlack},       {255, 128, 0, kOrange}, {255, 255, 0, kYellow},
      {0, 0, 255, kBlue},      {48, 122, 24, kGreen},   {0, 255, 255, kCyan},   {255, 0, 255, kMagenta},
      {88, 106, 94, kUnknown},  // the grey-blue wall of the real image
  };
  for (const Case& c : cases) {
    uint16_t code = test_image::colour_code_of_rgb(c.r, c.g, c.b);
    EXPECT_EQ(lut_class(kDefaultLut.entry, code), c.expected)
        << int(c.r) << "," << int(c.g) << "," << int(c.b) << " code " << std::hex << code;
  }
}

TEST(VisionLut, Bt601StudioRange) {
  auto white = test_image::ycrcb_of_rgb(255, 255, 255);
  EXPECT_EQ(white.y, 235);
  EXPECT_EQ(white.cr, 128);
  EXPECT_EQ(white.cb, 128);
  auto black = test_image::ycrcb_of_rgb(0, 0, 0);
  EXPECT_EQ(black.y, 16);
  auto red = test_image::ycrcb_of_rgb(255, 0, 0);  // the standard's 81, 240, 90
  EXPECT_EQ(red.y, 81);
  EXPECT_EQ(red.cr, 240);
  EXPECT_EQ(red.cb, 90);
  auto blue = test_image::ycrcb_of_rgb(0, 0, 255);  // 41, 110, 240
  EXPECT_EQ(blue.y, 41);
  EXPECT_EQ(blue.cr, 110);
  EXPECT_EQ(blue.cb, 240);
}

TEST(VisionLut, BuilderFillsBoxesFirstMatchWins) {
  Lut lut = test_lut::build_lut({
      {kWhite, 176, 255, 112, 143, 112, 143},
      {kGreen, 32, 255, 0, 127, 0, 111},  // would hold some whites too: white comes first
  });
  EXPECT_EQ(lut.entry[colour_code(0xE, 0x7, 0x7)], kWhite);  // centre 232, 120, 120
  EXPECT_EQ(lut.entry[colour_code(0xE, 0x7, 0x6)], kGreen);  // Cb centre 104: not white
  EXPECT_EQ(lut.entry[colour_code(0x5, 0x6, 0x6)], kGreen);
  EXPECT_EQ(lut.entry[colour_code(0x1, 0x6, 0x6)], kUnknown);  // Y centre 24 < 32
  EXPECT_EQ(lut.entry[colour_code(0x5, 0x8, 0x6)], kUnknown);  // Cr centre 136 > 127
  int white = 0;
  for (uint8_t e : lut.entry) white += e == kWhite;
  EXPECT_EQ(white, 5 * 2 * 2);  // Y nibbles 11..15, Cr 7..8, Cb 7..8
}

}  // namespace
