// On-line edge clustering (thesis 10.2.3): Roberts cross (eqs. 10.1-10.2)
// on all three channels of the 4-bit stream, Manhattan magnitude (10.3),
// direction by a look-up table (10.4), runs of similar direction along the
// line, runs joined to the segments of the line above by direction and by
// the segment's predicted next point, end points updated by their master
// component (x for nearly horizontal edges, y for nearly vertical ones),
// the normalised direction from the first runs, the pixel count. No frame
// buffer: this line and the one above, packed two nibbles a byte; each run
// joins its segment as soon as it ends (no run buffer).
//
// RAM (AVR, no padding): the two lines 2 x 160 B, segments 16 x 18 = 288 B,
// results 16 x 7 = 112 B, the line's edge points 20 B, counters and
// settings 8 B: 748 B. In the module's
// edges image (vision_fw_edges, docs/vision_fw.md "The edges on the bus")
// READ Line packs the camera's line straight into edges_next_line(); the
// host and the ATmega128 test image feed the stream (edges_add_line).
#pragma once
#include <stdint.h>
#include "image_format.hpp"

namespace vision_fw {

constexpr uint8_t kEdgeDirections = 16;     // 22.5 degree bins of the gradient's angle
constexpr uint8_t kMaxEdgeRuns = 24;        // per line; more are dropped (counted)
constexpr uint8_t kMaxSegments = 16;        // growing at once
constexpr uint8_t kMaxEdgeResults = 16;     // reported a frame: the ones of most pixels
constexpr uint8_t kNormalisingRuns = 4;     // the direction is averaged over this many first runs
constexpr uint16_t kStreamBytesPerLine = 2 * kImageWidth;  // Cb Y Cr Y per pixel pair
// A line packed: stream byte i in byte i / 2, the high nibble for odd i. So
// pixel x's Y is byte x's high nibble, pair p's Cb byte 2p's low nibble and
// its Cr byte 2p + 1's.
constexpr uint8_t kPackedLineBytes = kStreamBytesPerLine / 2;
constexpr uint8_t kEdgePointBytes = kImageWidth / 8;  // a line's edge points, a bit each

// The gradient's direction bin: 0 = +x (brighter to the right), counted
// counter-clockwise in the image seen with y up (4 = brighter above). Eq.
// 10.4's look-up: the bin borders' tangents x 64 (kEdgeBorderTan: 11.25,
// 33.75, 56.25, 78.75 degrees) against |dy| / |dx| within the quadrant, in
// 16-bit products (322 x 127 = 40,894) for |dx|, |dy| <= 127. With the
// pixel scan in the backends (edge_scan.cpp: assembly on the AVR, C on
// the host).
constexpr uint16_t kEdgeBorderTan[4] = {13, 43, 96, 322};
uint8_t edge_direction(int8_t dx, int8_t dy);

struct EdgeRun {
  uint8_t start, length;
  uint8_t direction;
};

// A segment growing (10.2.3): its two end points (the master component is
// the extreme, the other component where it was found), the normalised
// direction, and what the prediction of its next point needs.
struct EdgeSegment {
  uint8_t x0, y0, x1, y1;     // x0 <= x1 (master x) or y0 <= y1 (master y)
  uint8_t direction;          // normalised after kNormalisingRuns runs, the first run's before
  int8_t sum_x, sum_y;        // the first runs' unit vectors (x 16) summed
  uint8_t runs;               // runs joined, saturating at 255
  uint8_t first_line;
  uint16_t first_centre;      // centre of its first line's runs, x 2 (up to 316)
  uint8_t last_start, last_end;  // its runs in the line above
  uint8_t now_start, now_end;    // its runs in this line
  uint16_t pixels;
  uint8_t flags;              // kSegmentInUse, kSegmentTouched, kSegmentMasterY
};
constexpr uint8_t kSegmentInUse = 1, kSegmentTouched = 2, kSegmentMasterY = 4;

struct EdgeResult {
  uint8_t x0, y0, x1, y1;
  uint8_t direction;
  uint16_t pixels;
};

struct EdgeSettings {
  uint8_t threshold;    // |G| of an edge point: |Gx| + |Gy| summed over Y, Cr, Cb (nibble units)
  uint8_t min_pixels;   // segments of fewer points are not reported
};

struct EdgeState {
  uint8_t lines[2][kPackedLineBytes];      // the line above and this one, packed
  uint8_t points[kEdgePointBytes];         // this line's edge points (edge_scan)
  uint8_t above;                           // which of `lines` is the line above
  uint8_t line;                            // y of the next line
  uint8_t run_count;                       // the last line's runs (at most kMaxEdgeRuns)
  EdgeSegment segments[kMaxSegments];
  EdgeResult results[kMaxEdgeResults];     // the segments of most points, unordered
  uint8_t result_count;
  uint8_t dropped_runs, dropped_segments;  // saturating
  EdgeSettings settings;
};

void edges_begin_frame(EdgeState& s, const EdgeSettings& settings);
// One line of the stream (320 nibbles, 0..15; a byte's upper bits are
// ignored), top to bottom.
void edges_add_line(EdgeState& s, const uint8_t* stream_line);
// The same for a line already packed into edges_next_line(s) (the module's
// READ Line packs the camera's bytes there).
inline uint8_t* edges_next_line(EdgeState& s) { return s.lines[s.above ^ 1]; }
void edges_add_packed_line(EdgeState& s);
void edges_end_frame(EdgeState& s);

// The pixel scan (eq. 10.3 on every block of a line): bit x & 7 of
// points[x >> 3] is set when the 2x2 block of pixels x, x + 1 of the line
// above and this one (both packed) has a magnitude |Gx| + |Gy| summed over
// Y, Cr and Cb of at least `threshold` (1..), for x = 0 .. kImageWidth - 2;
// the last pixel's bit is clear. One contract, two backends picked by the
// build: vision_fw/avr/edge_scan.cpp (assembly, one call a line) and
// vision_fw/host/edge_scan.cpp (C). The AVR's reads 2 bytes past `above`
// and `line` (EdgeState has them: lines[1] is followed by `points`).
void edge_scan(const uint8_t* above, const uint8_t* line, uint8_t threshold, uint8_t* points);
// An edge point's direction (eqs. 10.1, 10.2, 10.4): the Roberts cross of
// the block at x (x, x + 1 of both lines) on Y, Cr and Cb; of the channel
// with the largest |Gx| + |Gy| (the first of equals: Y, Cr, Cb) the image
// gradient d/dx = (Gy - Gx) / 2, d/dy (up) = (Gx + Gy) / 2 (eq. 10.4's
// rotation by pi/4), its bin by edge_direction. x <= kImageWidth - 2. In
// the backends with edge_scan.
uint8_t edge_point_direction(const uint8_t* above, const uint8_t* line, uint8_t x);

}  // namespace vision_fw
