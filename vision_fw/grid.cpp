// Thesis 10.2.2: image gridding with table 10.2's priorities.
#include "grid.hpp"

#include <string.h>

#include "colour_lut.hpp"

namespace vision_fw {
namespace {

static_assert(kOrange == 1 && kMagenta == kGridObjects, "grid objects are codes 1..8");

// Table 10.2, highest priority first. Foreground: the ball must never be
// lost; background: the field, so cells off the field can be filtered.
constexpr uint8_t kForegroundOrder[kGridObjects] MCU_FLASH = {kOrange, kBlue,  kYellow, kCyan,
                                                              kMagenta, kBlack, kWhite, kGreen};
constexpr uint8_t kBackgroundOrder[kGridObjects] MCU_FLASH = {kGreen, kWhite,  kBlack, kMagenta,
                                                              kCyan,  kYellow, kBlue,  kOrange};

// The bit of each object in a cell's mask (object o: bit o - 1), in
// table 10.2's orders.
constexpr uint8_t kForegroundBits[kGridObjects] MCU_FLASH = {0x01, 0x04, 0x02, 0x40, 0x80, 0x20, 0x10, 0x08};
constexpr uint8_t kBackgroundBits[kGridObjects] MCU_FLASH = {0x08, 0x10, 0x20, 0x80, 0x40, 0x02, 0x04, 0x01};
static_assert(kGreen == 4 && kWhite == 5 && kBlack == 6 && kMagenta == 8 && kCyan == 7 && kYellow == 2 &&
                  kBlue == 3 && kOrange == 1,
              "the bit tables follow the object codes");

uint8_t priority_in(const uint8_t* order, uint8_t object) {
  for (uint8_t i = 0; i < kGridObjects; ++i) {
    if (mcu::flash_read(&order[i]) == object) return static_cast<uint8_t>(i + 1);
  }
  return 0;
}

// The index in `bits` (one of table 10.2's orders) of its first object
// in `mask` (mask != 0).
uint8_t first_in(const uint8_t* bits, uint8_t mask) {
  uint8_t i = 0;
  while (!(mcu::flash_read(&bits[i]) & mask)) ++i;
  return i;
}

// The cell's byte from the mask of its objects at or above the threshold.
// Out of line and loops, not unrolled: the module's flash.
__attribute__((noinline)) uint8_t cell_of_mask(uint8_t mask) {
  if (mask == 0) return 0;
  uint8_t i = first_in(kBackgroundBits, mask);
  uint8_t background = mcu::flash_read(&kBackgroundOrder[i]);
  uint8_t others = static_cast<uint8_t>(mask & ~mcu::flash_read(&kBackgroundBits[i]));
  uint8_t foreground = others ? mcu::flash_read(&kForegroundOrder[first_in(kForegroundBits, others)]) : background;
  return static_cast<uint8_t>((foreground << 4) | background);
}

// The mask of one cell column of the history (4 bytes of nibble counts):
// a high nibble is >= t exactly when its byte is >= t << 4.
inline uint8_t mask_of_history(const uint8_t* counts, uint8_t threshold, uint8_t threshold_high) {
  uint8_t mask = 0;
  uint8_t bit = 1;
  do {
    uint8_t pair = *counts++;
    if ((pair & 0x0F) >= threshold) mask |= bit;
    bit = static_cast<uint8_t>(bit << 1);
    if (pair >= threshold_high) mask |= bit;
    bit = static_cast<uint8_t>(bit << 1);
  } while (bit != 0);
  return mask;
}

inline uint8_t swap_nibbles(uint8_t v) { return static_cast<uint8_t>((v << 4) | (v >> 4)); }

// Adds `n` pixels of `object` to a cell's nibble counts, saturating at 15;
// unknown (0) and codes past 8 wrap to index >= 8 and are not counted.
__attribute__((always_inline)) inline void count_run(uint8_t* cell, uint8_t object, uint8_t n) {
  uint8_t index = static_cast<uint8_t>(object - 1);
  if (index >= kGridObjects) return;
  uint8_t* pair = cell + (index >> 1);
  uint8_t v = *pair;
  if (index & 1) v = swap_nibbles(v);  // the count to the low nibble
  uint8_t low = static_cast<uint8_t>((v & 0x0F) + n);
  if (low > 15) low = 15;
  v = static_cast<uint8_t>((v & 0xF0) | low);
  if (index & 1) v = swap_nibbles(v);
  *pair = v;
}

// The same out of line, for the rarer runs that end inside a cell.
__attribute__((noinline)) void count_run_call(uint8_t* cell, uint8_t object, uint8_t n) { count_run(cell, object, n); }

// The history of the band being counted.
template <uint8_t Rows>
inline uint8_t* band_history(GridStateN<Rows>& s) { return &s.storage[s.row * kGridColumns]; }

}  // namespace

uint8_t foreground_priority(uint8_t object) { return priority_in(kForegroundOrder, object); }
uint8_t background_priority(uint8_t object) { return priority_in(kBackgroundOrder, object); }

// The background is the present object of highest background priority; the
// foreground the present object of highest foreground priority other than
// the background, or the background itself when it is alone (so a cell full
// of ball still says ball, one full of field still says field).
uint8_t grid_cell(const uint8_t* counts, uint8_t threshold) {
  uint8_t mask = 0;
  for (uint8_t i = 0; i < kGridObjects; ++i) {
    if (counts[i] >= threshold) mask = static_cast<uint8_t>(mask | (1 << i));
  }
  return cell_of_mask(mask);
}

template <uint8_t Rows>
void grid_begin_frame(GridStateN<Rows>& s, uint8_t threshold) {
  memset(&s, 0, sizeof s);
  if (threshold == 0) threshold = 1;
  if (threshold > kMaxGridThreshold) threshold = kMaxGridThreshold;
  s.threshold = threshold;
}

// Counted as runs: within a cell, a pixel equal to the one before only
// lengthens the run; a run's length is added to its count once, at its end
// or the cell's. A whole cell of one class (the common case) costs four
// compares and one count. Out of line on purpose: inlined into the frame
// loop (LTO) its pixel pointer was kept on the stack.
template <uint8_t Rows>
__attribute__((noinline)) void grid_add_pixels(GridStateN<Rows>& s, const uint8_t* classes, uint8_t count) {
  if (s.row >= Rows || s.x >= kImageWidth) return;
  uint8_t x = s.x;
  uint8_t todo = count < kImageWidth - x ? count : static_cast<uint8_t>(kImageWidth - x);
  if (todo == 0) return;
  s.x = static_cast<uint8_t>(x + todo);
  // The cell and the pixel within it, once a piece: x / 5 = x * 205 >> 10
  // for x <= 160 (an 8x8-bit multiply on the AVR, no division).
  uint8_t column = static_cast<uint8_t>((x * 205u) >> 10);
  uint8_t n = static_cast<uint8_t>(kCellSize - (x - column * kCellSize));  // pixels to the cell's end
  uint8_t* cell = band_history(s) + column * (kGridObjects / 2);
  const uint8_t* p = classes;
  for (;;) {
    if (n > todo) n = todo;
    todo = static_cast<uint8_t>(todo - n);
    uint8_t object = p[0];
    uint8_t length;
    if (n == kCellSize && p[1] == object && p[2] == object && p[3] == object && p[4] == object) {
      p += kCellSize;
      length = kCellSize;
    } else {
      ++p;
      length = 1;
      while (--n != 0) {
        uint8_t next = *p++;
        if (next == object) {
          ++length;
        } else {
          count_run_call(cell, object, length);
          object = next;
          length = 1;
        }
      }
    }
    count_run(cell, object, length);
    if (todo == 0) break;
    cell += kGridObjects / 2;
    n = kCellSize;
  }
}

template <uint8_t Rows>
__attribute__((noinline)) void grid_end_line(GridStateN<Rows>& s) {
  s.x = 0;
  if (s.row >= Rows) return;
  ++s.lines;
  if (++s.line_in_band < kCellSize) return;
  // The row over the history it is made of: cell c is written to the
  // band's byte c after cell column c (bytes 4c .. 4c + 3 >= c) was read.
  uint8_t* history = band_history(s);
  const uint8_t threshold = s.threshold;
  const uint8_t threshold_high = static_cast<uint8_t>(threshold << 4);
  const uint8_t* counts = history;
  uint8_t* out = history;
  for (uint8_t column = 0; column < kGridColumns; ++column, counts += kGridObjects / 2) {
    *out++ = cell_of_mask(mask_of_history(counts, threshold, threshold_high));
  }
  s.line_in_band = 0;
  ++s.row;
  if (s.row < Rows) memset(band_history(s), 0, kGridHistoryBytes);
}

template <uint8_t Rows>
void grid_add_line(GridStateN<Rows>& s, const uint8_t* classes) {
  grid_add_pixels(s, classes, kImageWidth);
  grid_end_line(s);
}

// Each pixel its count, saturating at 15 (the counts grid_add_pixels'
// runs give): some 17 cycles a pixel on the AVR, in a few dozen bytes.
template <uint8_t Rows>
__attribute__((noinline)) void grid_count_line(GridStateN<Rows>& s, const uint8_t* classes) {
  if (s.row < Rows) {
    uint8_t* cell = band_history(s);
    const uint8_t* p = classes;
    for (uint8_t column = 0; column < kGridColumns; ++column, cell += kGridObjects / 2) {
      for (uint8_t k = 0; k < kCellSize; ++k) {
        uint8_t index = static_cast<uint8_t>(*p++ - 1);
        if (index >= kGridObjects) continue;  // unknown (0) and codes past 8
        uint8_t* pair = cell + (index >> 1);
        uint8_t v = *pair;
        if (index & 1) {
          if (v < 0xF0) v = static_cast<uint8_t>(v + 0x10);
        } else if ((v & 0x0F) != 0x0F) {
          ++v;
        }
        *pair = v;
      }
    }
  }
  grid_end_line(s);
}

// The two sizes (unused ones go with --gc-sections).
#define VISION_GRID_INSTANCE(R)                                            \
  template void grid_begin_frame<R>(GridStateN<R>&, uint8_t);              \
  template void grid_add_pixels<R>(GridStateN<R>&, const uint8_t*, uint8_t); \
  template void grid_end_line<R>(GridStateN<R>&);                          \
  template void grid_add_line<R>(GridStateN<R>&, const uint8_t*);          \
  template void grid_count_line<R>(GridStateN<R>&, const uint8_t*);
VISION_GRID_INSTANCE(kGridRows)
VISION_GRID_INSTANCE(kGridHalfRows)
#undef VISION_GRID_INSTANCE

}  // namespace vision_fw
