// On-line edge clustering (thesis 10.2.3): Roberts cross (eqs. 10.1-10.2)
// on all three channels of the 4-bit stream, Manhattan magnitude (10.3),
// direction by a look-up table (10.4), runs of similar direction along the
// line, runs joined to the segments of the line above by direction and by
// the segment's predicted next point, end points updated by their master
// component (x for nearly horizontal edges, y for nearly vertical ones),
// the normalised direction from the first runs, the pixel count. No frame
// buffer: the line above, packed two nibbles a byte.
//
// RAM (AVR, no padding): the line above 160 B, runs 24 x 3 = 72 B, segments
// 16 x 18 = 288 B, results 16 x 7 = 112 B, counters 7 B: 639 B. Not in the
// firmware image yet (docs/vision_fw.md: flash); built and tested on the host.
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

// The gradient's direction bin: 0 = +x (brighter to the right), counted
// counter-clockwise in the image seen with y up (4 = brighter above).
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
  uint8_t above[kStreamBytesPerLine / 2];  // the line above, two nibbles a byte
  EdgeRun runs[kMaxEdgeRuns];              // this line's
  uint8_t run_count;
  uint8_t line;                            // y of the next line
  EdgeSegment segments[kMaxSegments];
  EdgeResult results[kMaxEdgeResults];     // the segments of most points, unordered
  uint8_t result_count;
  uint8_t dropped_runs, dropped_segments;  // saturating
  EdgeSettings settings;
};

void edges_begin_frame(EdgeState& s, const EdgeSettings& settings);
// One line of the stream (320 nibbles, 0..15), top to bottom.
void edges_add_line(EdgeState& s, const uint8_t* stream_line);
void edges_end_frame(EdgeState& s);

}  // namespace vision_fw
