// On-line colour region growing (thesis 10.2.1, figure 10.4): each line of
// colour classes is run-length encoded, its runs are connected to the
// overlapping runs of the same object in the line before, and the regions
// they form are grown, merged and, once no run of a new line touches them,
// moved to the frame's result list. No frame buffer: two lines of runs.
//
// RAM (AVR, no padding): runs 2 x 20 x 4 = 160 B, regions 20 x 15 = 300 B,
// results 16 x 9 = 144 B, the free list's head and counters 8 B: 612 B.
#pragma once
#include <stdint.h>
#include "image_format.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {

// More in one line are dropped (counted). 20, not 24: the module's 1 KB
// holds the bus slave and its interrupt's stack too (docs/vision_fw.md).
constexpr uint8_t kMaxRunsPerLine = 20;
constexpr uint8_t kMaxRegions = 20;      // regions growing at once
constexpr uint8_t kMaxResults = 16;      // regions reported a frame (thesis 10)
constexpr uint8_t kNoRegion = 0xFF;

// A run of equal, known (non-zero) classes in one line (thesis 10.2.1).
struct Run {
  uint8_t start;   // x of its first pixel
  uint8_t length;  // pixels, >= 1
  uint8_t object;  // colour class
  uint8_t region;  // index into the region buffer, kNoRegion if none was free
};

// An entry of the region buffer (thesis 10.2.1): its statistics are those of
// the runs added to it; after a logical merge the child's still count until
// the physical merge at the end of the line adds them to the father.
struct Region {
  uint8_t father;  // itself when a root; while free, the next free region (kNoRegion: the last)
  uint8_t object;
  uint16_t pixels;
  mcu::uint24 sum_x;  // at most 19,200 pixels x 159 < 2^24
  mcu::uint24 sum_y;
  uint8_t x_min, x_max, y_min, y_max;
  uint8_t flags;   // 0 while free, else kRegionInUse | the line stamp of its last run (region_stamp)
};
constexpr uint8_t kRegionInUse = 1;  // not in the free FILO
// A region's flags once a run of line y went into it: in use, y + 1 in the
// upper seven bits. "A run of this line belongs to it" is then one compare,
// and nothing has to clear the mark after the line; the stamps grow with y.
// (y + 1) << 1 | 1 = 2y + 3, in 8 bits (avr-gcc kept the shift in 16).
constexpr uint8_t region_stamp(uint8_t y) { return static_cast<uint8_t>(static_cast<uint8_t>(y + y) + 2 + kRegionInUse); }
static_assert(kImageHeight < 127, "a line's stamp fits in seven bits");

// A finished region as reported: centroid rounded to the pixel.
struct RegionResult {
  uint8_t object;
  uint16_t pixels;
  uint8_t centroid_x, centroid_y;
  uint8_t x_min, x_max, y_min, y_max;
};

struct RegionSettings {
  uint16_t min_pixels;  // smaller finished regions are dropped as noise (0 or 1: keep all)
};

// The frame's state; zeroed or regions_begin_frame()d before the first line.
struct RegionState {
  Run runs[2][kMaxRunsPerLine];  // the RLE buffer: two toggled lines
  uint8_t run_count[2];
  uint8_t previous;              // which half holds the line before
  uint8_t line;                  // y of the next line
  Region regions[kMaxRegions];
  uint8_t free_head;             // the free regions' FILO, linked through their father
  uint8_t free_count;
  RegionResult results[kMaxResults];  // the largest finished regions, unordered
  uint8_t result_count;
  uint8_t dropped_runs;     // runs past kMaxRunsPerLine, saturating
  uint8_t dropped_regions;  // runs that found no free region, saturating
  uint16_t min_pixels;
};

void regions_begin_frame(RegionState& s, const RegionSettings& settings);
// The half of the RLE buffer the next line's runs go into: free until
// regions_add_line() encodes that line, so READ Line may leave the line's
// block hints there (run_encoder.hpp).
inline Run* regions_next_runs(RegionState& s) { return s.runs[s.previous ^ 1]; }
// One line of kImageWidth classes, top to bottom; lines past kImageHeight
// are ignored. On the AVR the line's block hints must be in
// regions_next_runs(s) (READ Line leaves them there: run_encoder.hpp).
void regions_add_line(RegionState& s, const uint8_t* classes);
// The same for a caller that feeds at most kImageHeight lines a frame
// (run_regions_frame): no check of the line count (600 cycles a frame).
void regions_add_frame_line(RegionState& s, const uint8_t* classes);
// Finishes every region still growing; the results are then complete.
void regions_end_frame(RegionState& s);

}  // namespace vision_fw
