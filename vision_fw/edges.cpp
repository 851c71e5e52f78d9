// Thesis 10.2.3, equations 10.1-10.4: on-line edge clustering.
//
// Written for the ATmega8's flash (the edges image, docs/vision_fw.md "The
// edges on the bus"): 8-bit arithmetic wherever the values allow (avr-gcc
// widens to 16 bits otherwise), the segments through a pointer it keeps in
// a register (one ldd/std a field), no library division; the host build
// runs the same code.
#include "edges.hpp"

#include <stddef.h>
#include <string.h>

#include "in_register.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {
namespace {

constexpr uint8_t kRunTolerance = 2;  // bins: see add_runs

// in_register (in_register.hpp): a segment's fields through Y or Z.

// (a + b) / 2 of two bytes, the sum in 9 bits.
uint8_t half_sum(uint8_t a, uint8_t b) { return static_cast<uint8_t>((static_cast<uint16_t>(a) + b) >> 1); }

// Unit vectors of the 16 directions x 16 (x, y up).
constexpr int8_t kUnitX[kEdgeDirections] MCU_FLASH = {16, 15, 11, 6, 0, -6, -11, -15, -16, -15, -11, -6, 0, 6, 11, 15};
constexpr int8_t kUnitY[kEdgeDirections] MCU_FLASH = {0, 6, 11, 15, 16, 15, 11, 6, 0, -6, -11, -15, -16, -15, -11, -6};
int8_t unit_x(uint8_t direction) { return static_cast<int8_t>(mcu::flash_read(reinterpret_cast<const uint8_t*>(&kUnitX[direction]))); }
int8_t unit_y(uint8_t direction) { return static_cast<int8_t>(mcu::flash_read(reinterpret_cast<const uint8_t*>(&kUnitY[direction]))); }

uint8_t direction_distance(uint8_t a, uint8_t b) {
  uint8_t d = static_cast<uint8_t>((a - b) & (kEdgeDirections - 1));
  return d > kEdgeDirections / 2 ? static_cast<uint8_t>(kEdgeDirections - d) : d;
}

// Master y (the end points are the first and the last line) when the edge
// runs within 45 degrees of vertical: its gradient within 2 bins (45
// degrees) of the x axis, bins 14..2 or 6..10.
bool master_y(uint8_t direction) { return ((direction + 2) & 7) <= 4; }

// The direction of a sum of unit vectors, halved (as C's division: the
// magnitudes shifted) until both fit 8 bits.
uint8_t direction_of(int16_t sx, int16_t sy) {
  uint16_t ax = static_cast<uint16_t>(sx < 0 ? -sx : sx), ay = static_cast<uint16_t>(sy < 0 ? -sy : sy);
  while (ax > 127 || ay > 127) {
    ax = static_cast<uint16_t>(ax >> 1);
    ay = static_cast<uint16_t>(ay >> 1);
  }
  return edge_direction(static_cast<int8_t>(sx < 0 ? -static_cast<int8_t>(ax) : static_cast<int8_t>(ax)),
                        static_cast<int8_t>(sy < 0 ? -static_cast<int8_t>(ay) : static_cast<int8_t>(ay)));
}

// d / n rounded towards zero (C's division) for n >= 1, by subtraction:
// |d| <= 316, and the quotients (a segment's shift a line, x 2) are small.
int16_t divide(int16_t d, uint8_t n) {
  uint16_t u = static_cast<uint16_t>(d < 0 ? -d : d);
  int16_t q = 0;
  for (; u >= n; u = static_cast<uint16_t>(u - n)) ++q;
  return d < 0 ? static_cast<int16_t>(-q) : q;
}

void report(EdgeState& s, const EdgeSegment& seg) {
  static_assert(offsetof(EdgeSegment, direction) == 4 && offsetof(EdgeResult, direction) == 4,
                "a segment's ends and direction are its result's first 5 bytes");
  const uint16_t pixels = seg.pixels;
  if (pixels == 0 || pixels < s.settings.min_pixels) return;
  uint8_t slot = s.result_count;
  if (slot >= kMaxEdgeResults) {
    slot = 0;
    for (uint8_t i = 1; i < kMaxEdgeResults; ++i)
      if (s.results[i].pixels < s.results[slot].pixels) slot = i;
    if (pixels <= s.results[slot].pixels) return;
  } else {
    ++s.result_count;
  }
  EdgeResult* r = in_register(&s.results[slot]);
  memcpy(r, &seg, offsetof(EdgeResult, pixels));
  r->pixels = pixels;
}

// Whether the run start..last reaches the predicted next point of `seg`
// (its last centre plus its mean shift a line, x 2) within 2 px, once the
// segment spans `lines` >= 1 lines above this one. Out of line: most runs
// never get here, and its 16-bit values stay out of add_run's loop.
__attribute__((noinline)) bool near_prediction(const EdgeSegment& seg, uint8_t start, uint8_t last, uint8_t lines) {
  // int16 throughout: on the AVR int is 16 bits, and int16 - uint16 would be unsigned.
  int16_t last_centre = static_cast<int16_t>(seg.last_start + seg.last_end);
  int16_t predicted = static_cast<int16_t>(
      last_centre + divide(static_cast<int16_t>(last_centre - static_cast<int16_t>(seg.first_centre)), lines));
  return predicted >= 2 * start - 4 && predicted <= 2 * last + 4;
}

__attribute__((noinline)) void join(EdgeSegment& seg_ref, uint8_t start, uint8_t last, uint8_t direction, uint8_t y) {
  EdgeSegment* seg = in_register(&seg_ref);
  uint8_t flags = seg->flags;
  if (flags & kSegmentTouched) {
    if (start < seg->now_start) seg->now_start = start;
    if (last > seg->now_end) seg->now_end = last;
  } else {
    seg->now_start = start;
    seg->now_end = last;
    flags |= kSegmentTouched;
  }
  seg->pixels = static_cast<uint16_t>(seg->pixels + static_cast<uint8_t>(last - start + 1));
  if (seg->runs < kNormalisingRuns) {
    // The normalised direction: the mean of the first runs' directions.
    seg->sum_x = static_cast<int8_t>(seg->sum_x + unit_x(direction));
    seg->sum_y = static_cast<int8_t>(seg->sum_y + unit_y(direction));
    seg->direction = edge_direction(seg->sum_x, seg->sum_y);
    if (master_y(seg->direction) != ((flags & kSegmentMasterY) != 0)) {
      // The master changed with the direction: both ends from the centres.
      flags ^= kSegmentMasterY;
      seg->x0 = static_cast<uint8_t>(seg->first_centre >> 1), seg->y0 = seg->first_line;
      seg->x1 = half_sum(seg->now_start, seg->now_end), seg->y1 = y;
    }
  }
  seg->flags = flags;
  if (seg->runs != 0xFF) ++seg->runs;
  // The ends by the master component.
  if (flags & kSegmentMasterY) {
    seg->y1 = y;  // the last line, at this run's centre
    seg->x1 = half_sum(seg->now_start, seg->now_end);
  } else {
    if (start < seg->x0) seg->x0 = start, seg->y0 = y;
    if (last > seg->x1) seg->x1 = last, seg->y1 = y;
  }
}

// A run of this line joins the first segment it continues (10.2.3: its
// neighbour in the line above, or beside its run in this line; the
// direction within 2 bins until the segment's is normalised, 1 after; once
// it spans two lines, its predicted next point), else starts one in the
// first free slot (or is counted when there is none). The neighbourhood
// first: the test most segments fail.
void add_run(EdgeState& s, uint8_t start, uint8_t length, uint8_t direction, uint8_t y) {
  const uint8_t last = static_cast<uint8_t>(start + length - 1);
  EdgeSegment* seg = in_register(&s.segments[0]);
  EdgeSegment* free_slot = nullptr;
  for (uint8_t i = 0; i < kMaxSegments; ++i, ++seg) {
    const uint8_t flags = seg->flags;
    if (!(flags & kSegmentInUse)) {
      if (!free_slot) free_slot = seg;
      continue;
    }
    if (flags & kSegmentTouched) {  // a second run in this line: beside the first
      if (start > static_cast<uint8_t>(seg->now_end + 2) || static_cast<uint8_t>(last + 2) < seg->now_start) continue;
    } else if (start > static_cast<uint8_t>(seg->last_end + 1) || static_cast<uint8_t>(last + 1) < seg->last_start) {
      continue;
    }
    const uint8_t tolerance = seg->runs < kNormalisingRuns ? kRunTolerance : 1;
    if (direction_distance(direction, seg->direction) > tolerance) continue;
    if (!(flags & kSegmentTouched)) {
      const uint8_t lines = static_cast<uint8_t>(y - 1 - seg->first_line);  // from its first line to the one above
      if (lines != 0 && !near_prediction(*seg, start, last, lines)) continue;
    }
    join(*seg, start, last, direction, y);
    return;
  }
  if (!free_slot) {
    if (s.dropped_segments != 0xFF) ++s.dropped_segments;
    return;
  }
  seg = in_register(free_slot);
  memset(seg, 0, sizeof *seg);
  seg->first_centre = static_cast<uint16_t>(start + last);
  seg->direction = direction;
  seg->first_line = y;
  seg->x0 = start, seg->x1 = last, seg->y0 = y, seg->y1 = y;
  seg->flags = kSegmentInUse;
  if (master_y(direction)) {
    seg->flags = kSegmentInUse | kSegmentMasterY;
    seg->x0 = seg->x1 = half_sum(start, last);
  }
  join(*seg, start, last, direction, y);
}

// Runs of edge points of similar direction (10.2.3: a range check, not an
// equal value): a point joins the run when its direction is within two bins
// (45 degrees) of the mean of the run's so far: a staircase edge's points
// alternate between two bins 45 degrees apart, and their mean lies between
// them. Segments then match runs by that mean within one bin. Each run
// goes to the segments as soon as it ends (add_run), in the line's order,
// so no run buffer is needed: the segments see the runs in the order a
// buffer of the line's runs would give them.
void add_runs(EdgeState& s, const uint8_t* above, const uint8_t* line, uint8_t y) {
  edge_scan(above, line, s.settings.threshold, s.points);  // most pixels: no direction needed
  uint8_t count = 0;
  bool open = false;
  uint8_t start = 0, length = 0, mean = 0;  // the open run's
  int16_t sum_x = 0, sum_y = 0;
  uint8_t x = 0;
  for (uint8_t i = 0; i < kEdgePointBytes; ++i) {
    uint8_t bits = s.points[i];
    if (bits == 0 && !open) {  // eight pixels below the threshold
      x = static_cast<uint8_t>(x + 8);
      continue;
    }
    for (uint8_t k = 0; k < 8; ++k, ++x, bits = static_cast<uint8_t>(bits >> 1)) {
      if (!(bits & 1)) {  // below the threshold: the run ends
        if (open) add_run(s, start, length, mean, y);
        open = false;
        continue;
      }
      const uint8_t direction = edge_point_direction(above, line, x);
      if (open && direction_distance(direction, mean) <= kRunTolerance) {
        ++length;
        sum_x = static_cast<int16_t>(sum_x + unit_x(direction));
        sum_y = static_cast<int16_t>(sum_y + unit_y(direction));
        mean = direction_of(sum_x, sum_y);
        continue;
      }
      if (open) add_run(s, start, length, mean, y);
      open = false;
      if (count == kMaxEdgeRuns) {
        if (s.dropped_runs != 0xFF) ++s.dropped_runs;
        continue;
      }
      ++count;
      start = x;
      length = 1;
      mean = direction;
      sum_x = unit_x(direction);
      sum_y = unit_y(direction);
      open = true;
    }
  }
  // Pixel 159's bit is clear: no run is open here.
  s.run_count = count;
}

// After a line: untouched segments are finished, the others keep this
// line's runs as the line above. After the last line none is touched (the
// pass before cleared them): all are finished.
void finish_segments(EdgeState& s) {
  EdgeSegment* seg = in_register(&s.segments[0]);
  for (uint8_t i = 0; i < kMaxSegments; ++i, ++seg) {
    const uint8_t flags = seg->flags;
    if (!(flags & kSegmentInUse)) continue;
    if (flags & kSegmentTouched) {
      seg->flags = static_cast<uint8_t>(flags & ~kSegmentTouched);
      seg->last_start = seg->now_start;
      seg->last_end = seg->now_end;
    } else {
      report(s, *seg);
      seg->flags = 0;
    }
  }
}

}  // namespace

void edges_begin_frame(EdgeState& s, const EdgeSettings& settings) {
  memset(&s, 0, sizeof s);
  s.settings = settings;
}

void edges_add_packed_line(EdgeState& s) {
  if (s.line >= kImageHeight) return;
  const uint8_t y = s.line;
  if (y > 0) {
    add_runs(s, s.lines[s.above], edges_next_line(s), y);
    finish_segments(s);
  }
  s.above ^= 1;  // this line is the next one's line above
  ++s.line;
}

void edges_add_line(EdgeState& s, const uint8_t* line) {
  uint8_t* packed = edges_next_line(s);
  for (uint8_t i = 0; i < kPackedLineBytes; ++i)
    packed[i] = static_cast<uint8_t>((line[2 * i] & 0x0F) | (line[2 * i + 1] & 0x0F) << 4);
  edges_add_packed_line(s);
}

void edges_end_frame(EdgeState& s) {
  finish_segments(s);
  s.line = kImageHeight;
}

}  // namespace vision_fw
