// The frames of the vision module's algorithms (thesis 10.2), line by line
// with no frame buffer: the module's frame from the camera (region growing
// or half a grid: run_frame), a region frame, and a whole grid frame on the
// built-in test pattern (the whole grid's 869 B and a camera line do not
// fit in 1 KB beside the slave; docs/vision_fw.md). vision.cpp (the module
// on the bus) and tests/avr/vision_grid_bench (the grid's cycles) run them.
#pragma once
#include <stdint.h>
#include "edges.hpp"
#include "grid.hpp"
#include "image_format.hpp"
#include "regions.hpp"
#include "run_encoder.hpp"
#include "variant.hpp"

namespace vision_fw {

// The algorithms run one at a time, so their buffers can share RAM.
struct RegionsWork {
  uint8_t line[kImageWidth];  // one line of colour classes
  RegionState regions;
};
constexpr uint8_t kGridChunk = 20;  // the grid takes a line in pieces of four cells
struct GridWork {
  uint8_t chunk[kGridChunk];
  GridState grid;
};
// The module's grid from the camera: half a frame's rows a camera frame
// (the whole grid, a line and the interrupt's stack do not fit in 1 KB:
// docs/vision_fw.md "Gridding on the bus"). READ Line's block hints go to
// `hints` (hints -1 .. 40), read by nobody.
constexpr uint8_t kGridHalfLines = kImageHeight / 2;  // 60: rows 0-11 or 12-23
struct GridCameraWork {
  uint8_t line[kImageWidth];
  uint8_t hints[kHintCount + 2];
  GridHalfState grid;
};

// Called after camera line `y` is read, interrupts still off (the bus
// slave checks what the USART lost meanwhile), and with kFrameStart once
// the frame has started, before the last one's results are cleared; may
// be null.
constexpr uint8_t kFrameStart = 0xFF;
using LineRead = void (*)(uint8_t y);

// The edges from the camera, a band of lines a camera frame (docs/vision_fw.md
// "The edges on the bus"): a line's edges take longer than a camera line, so
// each camera frame takes the lines it can in order, from `next` on, until
// one would come before the last is done; the next camera frame reads the
// lines before `next` and takes no part of them (the line above is still
// in the state), then goes on from `next`. For a still scene the segments
// are those of one frame.
struct EdgeBand {
  uint8_t next;         // the line the next band starts with; 0: a new frame of segments
  uint16_t line_ticks;  // the camera's line period in camera::line_clock ticks (lines 0 and 1)
};
// Ticks a line's end must leave before the next line's HREF for that line
// to be read on time (the loop's way back to READ Line, with margin).
constexpr uint16_t kEdgeLineMarginTicks = 8;
// Waits for the frame (VSYNC), then one band. A frame of segments begins
// with band.next 0 (line_read(kFrameStart) then). Returns true when the
// band reached line 119 and the frame of segments ended (edges_end_frame:
// the results are whole); false when the band ended early (band.next is
// the next band's first line). A line that came too soon, or was late, is
// counted in `late_lines` (saturating): each costs a camera frame.
bool run_edges_band(EdgeState& s, EdgeBand& band, const EdgeSettings& settings, uint8_t& late_lines,
                    LineRead line_read);

// Waits for the frame (VSYNC), then grows the regions of its 120 lines. A
// line that came before the last one was done is lost and counted in
// `late_lines` (saturating); the next one takes its place.
void run_regions_frame(RegionsWork& w, uint8_t min_pixels, uint8_t& late_lines, LineRead line_read);

#if VISION_FW_EDGES
// The edges image's frame memory: the edge clustering's state, whose
// lines READ Line fills (edges_next_line).
union FrameWork {
  EdgeState edges;
};
#else
// The module's frame memory: one algorithm's at a time (the line first
// in both, at the same address).
union FrameWork {
  RegionsWork regions;  // first: host/vision/simavr_frames.cpp reads its results
  GridCameraWork grid;
};

// Waits for the frame (VSYNC), then runs region growing on it (`grid`
// false: run_regions_frame, `setting` min_pixels) or grids half of it
// (`setting` the threshold): lines 0-59 (rows 0-11; the frame ends after
// its line 59) when `bottom` is false, else lines 60-119 (rows 12-23;
// lines 0-59 are read and not counted, so the rows are the camera's).
// One loop for both, so READ Line is inlined once (flash).
void run_frame(FrameWork& w, bool grid, uint8_t setting, bool bottom, uint8_t& late_lines, LineRead line_read);
#endif

// A grid frame of the test pattern with `threshold` pixels a cell.
void run_grid_frame(GridWork& w, uint8_t threshold);

// The test pattern's colour class at (x, y): a green field, a white line
// and an orange ball, classified through the module's LUT.
uint8_t test_pattern_class(uint8_t x, uint8_t y);

}  // namespace vision_fw
