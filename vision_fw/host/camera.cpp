// READ Line on the host: the same look-ups as vision_fw/avr/camera.cpp
// (pixel 2i: Y0 with the pair's Cr and Cb; pixel 2i+1: Y1 with them) on the
// stream of a Feed, with no timing: a line is never late. Each host MCU
// reads its own feed (camera_feed.hpp).
#include "camera.hpp"

#include "camera_feed.hpp"
#include <cstring>

#include "colour_lut.hpp"
#include "lut_upload.hpp"
#include "mcu/host/mcu.hpp"

namespace vision_fw {
namespace camera {

struct FeedCursor {
  static uint8_t& next_line(Feed& feed) { return feed.next_line_; }
};

namespace {
Feed* g_outside_feed = nullptr;  // outside of any MCU's event (host tools)

// The camera of the MCU whose event runs (its wiring), else the process's.
Feed* current_feed() {
  mcu::host::Mcu* mcu = mcu::host::Mcu::current_or_null();
  return mcu != nullptr ? static_cast<Feed*>(mcu->external_part()) : g_outside_feed;
}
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

void set_feed(mcu::host::Mcu& mcu, Feed* feed) {
  if (feed) FeedCursor::next_line(*feed) = 0;
  mcu.set_external_part(feed);
}

void set_feed(Feed* feed) {
  if (feed) FeedCursor::next_line(*feed) = 0;
  g_outside_feed = feed;
}

bool frame_ready() {
  Feed* feed = current_feed();
  return feed == nullptr || feed->frame_ready();
}

void wait_frame() {
  Feed* feed = current_feed();
  if (!feed) return;
  feed->next_frame();
  FeedCursor::next_line(*feed) = 0;
}

namespace {
// The camera's next line of the frame: 320 nibbles, or nullptr (no camera).
const uint8_t* next_feed_line() {
  Feed* feed = current_feed();
  if (!feed) return nullptr;
  uint8_t& next = FeedCursor::next_line(*feed);
  const uint8_t* bytes = feed->line(next);
  if (next < kImageHeight) ++next;
  return bytes;
}
}  // namespace

bool read_line(uint8_t* classes, const uint8_t* lut, uint8_t*) {
  const uint8_t* bytes = next_feed_line();
  for (uint8_t pair = 0; pair < kImageWidth / 2; ++pair) {
    const uint8_t* b = bytes ? bytes + 4 * pair : nullptr;
    uint8_t cb = b ? b[0] : 0, y0 = b ? b[1] : 0, cr = b ? b[2] : 0, y1 = b ? b[3] : 0;
    classes[2 * pair] = lut_class(lut, colour_code(y0, cr, cb));
    classes[2 * pair + 1] = lut_class(lut, colour_code(y1, cr, cb));
  }
  return true;
}

bool read_raw_line(uint8_t* packed) {
  const uint8_t* bytes = next_feed_line();
  for (uint16_t i = 0; i < kBytesPerLine / 2; ++i)
    packed[i] = bytes ? static_cast<uint8_t>((bytes[2 * i] & 0x0F) | (bytes[2 * i + 1] & 0x0F) << 4) : 0;
  return true;
}

uint16_t line_clock() { return 0; }

}  // namespace camera
}  // namespace vision_fw
