// Thesis 10.2.3, equations 10.1-10.4: on-line edge clustering.
#include "edges.hpp"

#include <string.h>

#include "mcu/hal/system.hpp"

namespace vision_fw {
namespace {

constexpr uint8_t kRunTolerance = 2;  // bins: see encode_runs

uint8_t abs8(int8_t v) { return static_cast<uint8_t>(v < 0 ? -v : v); }

// The bin borders' tangents x 64 (11.25, 33.75, 56.25, 78.75 degrees):
// the look-up of eq. 10.4's angle within a quadrant. x 64 keeps the
// products in 16 bits for |dx|, |dy| <= 127 (322 x 127 = 40,894), as the
// AVR's unsigned int is.
constexpr uint16_t kBorderTan[4] MCU_FLASH = {13, 43, 96, 322};

// Unit vectors of the 16 directions x 16 (x, y up).
constexpr int8_t kUnitX[kEdgeDirections] MCU_FLASH = {16, 15, 11, 6, 0, -6, -11, -15, -16, -15, -11, -6, 0, 6, 11, 15};
constexpr int8_t kUnitY[kEdgeDirections] MCU_FLASH = {0, 6, 11, 15, 16, 15, 11, 6, 0, -6, -11, -15, -16, -15, -11, -6};

uint8_t direction_distance(uint8_t a, uint8_t b) {
  uint8_t d = static_cast<uint8_t>((a - b) & (kEdgeDirections - 1));
  return d > kEdgeDirections / 2 ? static_cast<uint8_t>(kEdgeDirections - d) : d;
}

// Master y (the end points are the first and the last line) when the edge
// runs within 45 degrees of vertical: its gradient within 45 of the x axis.
bool master_y(uint8_t direction) {
  return direction_distance(direction, 0) <= 2 || direction_distance(direction, 8) <= 2;
}

// The line above, packed: stream byte i in byte i / 2, the high nibble for
// odd i. A pixel's Y is at an odd offset, Cr and Cb at even ones (Cb Y0 Cr
// Y1), so each is a fixed nibble: no variable shift on the AVR.
uint8_t high_nibble(const uint8_t* packed, uint8_t i) { return static_cast<uint8_t>(packed[i] >> 4); }
uint8_t low_nibble(const uint8_t* packed, uint8_t i) { return static_cast<uint8_t>(packed[i] & 0x0F); }

struct Gradient {
  uint8_t magnitude;  // eq. 10.3, Manhattan, the three channels summed
  int8_t gx, gy;      // eqs. 10.1, 10.2 of the channel with the largest magnitude
};

// One channel's Roberts cross on a = top left, b = top right, c = bottom
// left, d = bottom right: Gx = a - d, Gy = b - c (eqs. 10.1, 10.2).
inline void cross(Gradient& g, uint8_t& best, uint8_t a, uint8_t b, uint8_t c, uint8_t d) {
  int8_t gx = static_cast<int8_t>(a - d), gy = static_cast<int8_t>(b - c);
  uint8_t m = static_cast<uint8_t>(abs8(gx) + abs8(gy));
  g.magnitude = static_cast<uint8_t>(g.magnitude + m);
  if (m > best) best = m, g.gx = gx, g.gy = gy;
}

// The 2x2 block of pixels x, x + 1 in the line above and this one, on Y,
// Cr and Cb (a pixel pair shares its Cr and Cb: within a pair only Y
// changes).
Gradient gradient(const uint8_t* above, const uint8_t* line, uint8_t x) {
  Gradient g = {0, 0, 0};
  uint8_t best = 0;
  const uint8_t x1 = static_cast<uint8_t>(x + 1);
  const uint8_t p0 = static_cast<uint8_t>(x >> 1), p1 = static_cast<uint8_t>(x1 >> 1);  // pairs
  const uint8_t* l0 = line + 4 * p0;
  const uint8_t* l1 = line + 4 * p1;
  const uint8_t y0 = static_cast<uint8_t>(1 + 2 * (x & 1)), y1 = static_cast<uint8_t>(1 + 2 * (x1 & 1));
  // Packed above: pair p's Cb, Y0 in byte 2p (low, high), Cr, Y1 in 2p + 1.
  cross(g, best, high_nibble(above, static_cast<uint8_t>(2 * p0 + (y0 >> 1))), high_nibble(above, static_cast<uint8_t>(2 * p1 + (y1 >> 1))),
        static_cast<uint8_t>(l0[y0] & 0x0F), static_cast<uint8_t>(l1[y1] & 0x0F));
  cross(g, best, low_nibble(above, static_cast<uint8_t>(2 * p0 + 1)), low_nibble(above, static_cast<uint8_t>(2 * p1 + 1)),
        static_cast<uint8_t>(l0[2] & 0x0F), static_cast<uint8_t>(l1[2] & 0x0F));
  cross(g, best, low_nibble(above, static_cast<uint8_t>(2 * p0)), low_nibble(above, static_cast<uint8_t>(2 * p1)),
        static_cast<uint8_t>(l0[0] & 0x0F), static_cast<uint8_t>(l1[0] & 0x0F));
  return g;
}

// The image gradient's direction from the Roberts pair: d/dx = (Gy - Gx) / 2,
// d/dy (up) = (Gx + Gy) / 2, eq. 10.4's rotation by pi/4.
uint8_t direction_of_cross(const Gradient& g) {
  return edge_direction(static_cast<int8_t>(g.gy - g.gx), static_cast<int8_t>(g.gx + g.gy));
}

// The direction of a sum of unit vectors.
uint8_t direction_of(int16_t sx, int16_t sy) {
  while (sx > 127 || sx < -127 || sy > 127 || sy < -127) {
    sx = static_cast<int16_t>(sx / 2);
    sy = static_cast<int16_t>(sy / 2);
  }
  return edge_direction(static_cast<int8_t>(sx), static_cast<int8_t>(sy));
}

// Runs of edge points of similar direction (10.2.3: a range check, not an
// equal value): a point joins the run when its direction is within two bins
// (45 degrees) of the mean of the run's so far: a staircase edge's points
// alternate between two bins 45 degrees apart, and their mean lies between
// them. Segments then match runs by that mean within one bin.
uint8_t encode_runs(EdgeState& s, const uint8_t* line) {
  uint8_t count = 0;
  bool open = false;
  EdgeRun* run = nullptr;
  int16_t sum_x = 0, sum_y = 0;
  for (uint8_t x = 0; x + 1 < kImageWidth; ++x) {
    Gradient g = gradient(s.above, line, x);
    if (g.magnitude < s.settings.threshold) {  // most pixels: no direction needed
      open = false;
      continue;
    }
    const uint8_t direction = direction_of_cross(g);
    if (open && direction_distance(direction, run->direction) <= kRunTolerance) {
      ++run->length;
      sum_x = static_cast<int16_t>(sum_x + mcu::flash_read(&kUnitX[direction]));
      sum_y = static_cast<int16_t>(sum_y + mcu::flash_read(&kUnitY[direction]));
      run->direction = direction_of(sum_x, sum_y);
      continue;
    }
    open = false;
    if (count == kMaxEdgeRuns) {
      if (s.dropped_runs != 0xFF) ++s.dropped_runs;
      continue;
    }
    run = &s.runs[count++];
    run->start = x;
    run->length = 1;
    run->direction = direction;
    sum_x = mcu::flash_read(&kUnitX[direction]);
    sum_y = mcu::flash_read(&kUnitY[direction]);
    open = true;
  }
  return count;
}

void report(EdgeState& s, const EdgeSegment& seg) {
  if (seg.pixels == 0 || seg.pixels < s.settings.min_pixels) return;
  uint8_t slot = s.result_count;
  if (slot >= kMaxEdgeResults) {
    slot = 0;
    for (uint8_t i = 1; i < kMaxEdgeResults; ++i)
      if (s.results[i].pixels < s.results[slot].pixels) slot = i;
    if (seg.pixels <= s.results[slot].pixels) return;
  } else {
    ++s.result_count;
  }
  EdgeResult& r = s.results[slot];
  r.x0 = seg.x0, r.y0 = seg.y0, r.x1 = seg.x1, r.y1 = seg.y1;
  r.direction = seg.direction;
  r.pixels = seg.pixels;
}

// Whether `run` continues `seg` (10.2.3): a direction match, a neighbour of
// its runs in the line above, and, once it spans two lines, its predicted
// next point near the run's borders.
bool continues(const EdgeSegment& seg, const EdgeRun& run, uint8_t y) {
  // Until its direction is normalised, a segment takes what a run would.
  uint8_t tolerance = seg.runs < kNormalisingRuns ? kRunTolerance : 1;
  if (direction_distance(run.direction, seg.direction) > tolerance) return false;
  uint8_t last = static_cast<uint8_t>(run.start + run.length - 1);
  if (seg.flags & kSegmentTouched) {  // a second run in this line: beside the first
    return run.start <= seg.now_end + 2 && last + 2 >= seg.now_start;
  }
  if (run.start > seg.last_end + 1 || last + 1 < seg.last_start) return false;
  uint8_t lines = static_cast<uint8_t>(y - 1 - seg.first_line);  // lines from its first to the one above
  if (lines == 0) return true;
  int16_t last_centre = static_cast<int16_t>(seg.last_start + seg.last_end);
  // int16 throughout: on the AVR int is 16 bits, and int16 - uint16 would be unsigned.
  int16_t slope = static_cast<int16_t>((last_centre - static_cast<int16_t>(seg.first_centre)) / static_cast<int16_t>(lines));
  int16_t predicted = static_cast<int16_t>(last_centre + slope);  // x 2
  return predicted >= 2 * run.start - 4 && predicted <= 2 * last + 4;
}

void update_ends(EdgeSegment& seg, const EdgeRun& run, uint8_t y) {
  uint8_t last = static_cast<uint8_t>(run.start + run.length - 1);
  if (seg.flags & kSegmentMasterY) {
    seg.y1 = y;  // the last line, at this run's centre
    seg.x1 = static_cast<uint8_t>((seg.now_start + seg.now_end) >> 1);
  } else {
    if (run.start < seg.x0) seg.x0 = run.start, seg.y0 = y;
    if (last > seg.x1) seg.x1 = last, seg.y1 = y;
  }
}

void join(EdgeSegment& seg, const EdgeRun& run, uint8_t y) {
  uint8_t last = static_cast<uint8_t>(run.start + run.length - 1);
  if (seg.flags & kSegmentTouched) {
    if (run.start < seg.now_start) seg.now_start = run.start;
    if (last > seg.now_end) seg.now_end = last;
  } else {
    seg.now_start = run.start;
    seg.now_end = last;
    seg.flags |= kSegmentTouched;
  }
  seg.pixels = static_cast<uint16_t>(seg.pixels + run.length);
  if (seg.runs < kNormalisingRuns) {
    // The normalised direction: the mean of the first runs' directions.
    seg.sum_x = static_cast<int8_t>(seg.sum_x + mcu::flash_read(&kUnitX[run.direction]));
    seg.sum_y = static_cast<int8_t>(seg.sum_y + mcu::flash_read(&kUnitY[run.direction]));
    seg.direction = edge_direction(seg.sum_x, seg.sum_y);
    bool y_master = master_y(seg.direction);
    if (y_master != ((seg.flags & kSegmentMasterY) != 0)) {
      // The master changed with the direction: both ends from the centres.
      seg.flags ^= kSegmentMasterY;
      seg.x0 = static_cast<uint8_t>(seg.first_centre >> 1), seg.y0 = seg.first_line;
      seg.x1 = static_cast<uint8_t>((seg.now_start + seg.now_end) >> 1), seg.y1 = y;
    }
  }
  if (seg.runs != 0xFF) ++seg.runs;
  update_ends(seg, run, y);
}

void start_segment(EdgeState& s, const EdgeRun& run, uint8_t y) {
  for (uint8_t i = 0; i < kMaxSegments; ++i) {
    EdgeSegment& seg = s.segments[i];
    if (seg.flags & kSegmentInUse) continue;
    uint8_t last = static_cast<uint8_t>(run.start + run.length - 1);
    memset(&seg, 0, sizeof seg);
    seg.flags = static_cast<uint8_t>(kSegmentInUse | (master_y(run.direction) ? kSegmentMasterY : 0));
    seg.direction = run.direction;
    seg.first_line = y;
    seg.first_centre = static_cast<uint16_t>(run.start + last);
    seg.x0 = run.start, seg.x1 = last, seg.y0 = y, seg.y1 = y;
    if (seg.flags & kSegmentMasterY) seg.x0 = seg.x1 = static_cast<uint8_t>(seg.first_centre >> 1);
    join(seg, run, y);
    return;
  }
  if (s.dropped_segments != 0xFF) ++s.dropped_segments;
}

}  // namespace

uint8_t edge_direction(int8_t dx, int8_t dy) {
  uint8_t ax = abs8(dx), ay = abs8(dy);
  uint8_t q = 0;  // the bin within the quadrant, 0..4
  for (uint8_t i = 0; i < 4; ++i)
    if (static_cast<uint16_t>(ay * 64u) > static_cast<uint16_t>(mcu::flash_read(&kBorderTan[i]) * ax)) ++q;
  if (dx >= 0 && dy >= 0) return q;
  if (dx < 0 && dy >= 0) return static_cast<uint8_t>(8 - q);
  if (dx < 0) return static_cast<uint8_t>(8 + q);
  return static_cast<uint8_t>((kEdgeDirections - q) & (kEdgeDirections - 1));
}

void edges_begin_frame(EdgeState& s, const EdgeSettings& settings) {
  memset(&s, 0, sizeof s);
  s.settings = settings;
}

void edges_add_line(EdgeState& s, const uint8_t* line) {
  if (s.line >= kImageHeight) return;
  const uint8_t y = s.line;
  if (y > 0) {
    s.run_count = encode_runs(s, line);
    for (uint8_t r = 0; r < s.run_count; ++r) {
      const EdgeRun& run = s.runs[r];
      uint8_t i = 0;
      for (; i < kMaxSegments; ++i) {
        EdgeSegment& seg = s.segments[i];
        if ((seg.flags & kSegmentInUse) && continues(seg, run, y)) break;
      }
      if (i < kMaxSegments) join(s.segments[i], run, y);
      else start_segment(s, run, y);
    }
    // After the line: untouched segments are finished, the others keep
    // this line's runs as the line above.
    for (uint8_t i = 0; i < kMaxSegments; ++i) {
      EdgeSegment& seg = s.segments[i];
      if (!(seg.flags & kSegmentInUse)) continue;
      if (seg.flags & kSegmentTouched) {
        seg.flags &= static_cast<uint8_t>(~kSegmentTouched);
        seg.last_start = seg.now_start;
        seg.last_end = seg.now_end;
      } else {
        report(s, seg);
        seg.flags = 0;
      }
    }
  }
  for (uint16_t i = 0; i < kStreamBytesPerLine / 2; ++i)
    s.above[i] = static_cast<uint8_t>((line[2 * i] & 0x0F) | (line[2 * i + 1] & 0x0F) << 4);
  ++s.line;
}

void edges_end_frame(EdgeState& s) {
  for (uint8_t i = 0; i < kMaxSegments; ++i) {
    if (s.segments[i].flags & kSegmentInUse) report(s, s.segments[i]);
    s.segments[i].flags = 0;
  }
  s.line = kImageHeight;
}

}  // namespace vision_fw
