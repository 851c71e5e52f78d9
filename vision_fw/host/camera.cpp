// READ Line on the host: the same look-ups as vision_fw/avr/camera.cpp
// (pixel 2i: Y0 with the pair's Cr and Cb; pixel 2i+1: Y1 with them) on the
// stream of a Feed, with no timing: a line is never late.
#include "camera.hpp"

#include "camera_feed.hpp"
#include <cstring>

#include "colour_lut.hpp"
#include "lut_upload.hpp"

namespace vision_fw {
namespace camera {
namespace {
Feed* g_feed = nullptr;
uint8_t g_next_line = 0;
}  // namespace

// The MCU's LUT block (lut_upload.hpp) unfolded to 4096 entries for
// read_line, again whenever the block changed (an upload).
const uint8_t* module_lut() {
  static FlashLut seen;
  static Lut unfolded;
  static bool made = false;
  const uint8_t* block = lut_block();
  if (!made || std::memcmp(seen.entry, block, kFlashLutSize) != 0) {
    std::memcpy(seen.entry, block, kFlashLutSize);
    for (uint16_t code = 0; code < kLutSize; ++code) unfolded.entry[code] = block[flash_lut_index(code)];
    made = true;
  }
  return unfolded.entry;
}
uint8_t module_class(uint16_t code) { return flash_lut_class(lut_block(), code); }

void set_feed(Feed* feed) {
  g_feed = feed;
  g_next_line = 0;
}

bool frame_ready() { return g_feed == nullptr || g_feed->frame_ready(); }

void wait_frame() {
  if (g_feed) g_feed->next_frame();
  g_next_line = 0;
}

bool read_line(uint8_t* classes, const uint8_t* lut, uint8_t*) {
  const uint8_t* bytes = g_feed ? g_feed->line(g_next_line) : nullptr;
  if (g_next_line < kImageHeight) ++g_next_line;
  for (uint8_t pair = 0; pair < kImageWidth / 2; ++pair) {
    const uint8_t* b = bytes ? bytes + 4 * pair : nullptr;
    uint8_t cb = b ? b[0] : 0, y0 = b ? b[1] : 0, cr = b ? b[2] : 0, y1 = b ? b[3] : 0;
    classes[2 * pair] = lut_class(lut, colour_code(y0, cr, cb));
    classes[2 * pair + 1] = lut_class(lut, colour_code(y1, cr, cb));
  }
  return true;
}

}  // namespace camera
}  // namespace vision_fw
