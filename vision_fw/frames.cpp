#include "frames.hpp"

#include <stddef.h>
#include <string.h>

#include "camera.hpp"
#include "mcu/hal/system.hpp"
#include "run_encoder.hpp"

namespace vision_fw {

void run_regions_frame(RegionsWork& w, uint8_t min_pixels, uint8_t& late_lines, LineRead line_read) {
  camera::wait_frame();
  if (line_read) line_read(kFrameStart);
  regions_begin_frame(w.regions, RegionSettings{min_pixels});
  for (uint8_t y = 0; y < kImageHeight; ++y) {
    bool on_time;
    {
      mcu::CriticalSection line_read_off;  // READ Line counts cycles (camera.hpp)
      on_time = camera::read_line(w.line, camera::module_lut(), line_hints(regions_next_runs(w.regions)));
      if (line_read) line_read(y);
    }
    if (!on_time && late_lines != 0xFF) ++late_lines;
    regions_add_frame_line(w.regions, w.line);  // y < kImageHeight
  }
  regions_end_frame(w.regions);
}

#if !VISION_FW_EDGES
void run_frame(FrameWork& w, bool grid, uint8_t setting, bool bottom, uint8_t& late_lines, LineRead line_read) {
  static_assert(offsetof(RegionsWork, line) == 0 && offsetof(GridCameraWork, line) == 0, "one line buffer");
  camera::wait_frame();
  if (line_read) line_read(kFrameStart);
  uint8_t first = 0;
  if (grid) {
    // grid_begin_frame without its clamp: grid_threshold's range is 1..15.
    memset(&w.grid.grid, 0, sizeof w.grid.grid);
    w.grid.grid.threshold = setting;
    if (bottom) first = kGridHalfLines;
  } else {
    regions_begin_frame(w.regions.regions, RegionSettings{setting});
  }
  // The line's block hints: the regions' next run buffer (run_encoder.hpp),
  // the grid's scratch; set after a line for the next (one test a line).
  uint8_t* hints = grid ? &w.grid.hints[1] : line_hints(regions_next_runs(w.regions.regions));
  for (uint8_t y = 0; y < kImageHeight; ++y) {  // the constant: one compare less a region line
    bool on_time;
    {
      mcu::CriticalSection line_read_off;  // READ Line counts cycles (camera.hpp)
      on_time = camera::read_line(w.regions.line, camera::module_lut(), hints);
      if (line_read) line_read(y);
    }
    if (!on_time && late_lines != 0xFF) ++late_lines;
    if (__builtin_expect(!grid, 1)) {
      regions_add_frame_line(w.regions.regions, w.regions.line);  // y < kImageHeight
      hints = line_hints(regions_next_runs(w.regions.regions));
      continue;
    }
    if (y >= first) grid_module_line(w.grid.grid, w.grid.line);
    if (y == kGridHalfLines - 1 && first == 0) break;  // the top half ends with line 59
  }
  if (!grid) regions_end_frame(w.regions.regions);
}
#endif

bool run_edges_band(EdgeState& s, EdgeBand& band, const EdgeSettings& settings, uint8_t& late_lines,
                    LineRead line_read) {
  camera::wait_frame();
  if (band.next == 0) {
    if (line_read) line_read(kFrameStart);
    edges_begin_frame(s, settings);
  }
  uint16_t last_end = 0;
  for (uint8_t y = 0; y < kImageHeight; ++y) {
    bool on_time;
    uint16_t end;
    {
      mcu::CriticalSection line_read_off;  // READ Line counts cycles (camera.hpp)
      // Lines before the band go where this line goes: the line above stays.
      on_time = camera::read_raw_line(edges_next_line(s));
      end = camera::line_clock();
      if (line_read) line_read(y);
    }
    if (on_time && y == 1) band.line_ticks = static_cast<uint16_t>(end - last_end);
    last_end = end;
    if (on_time && y >= band.next) {
      edges_add_packed_line(s);  // line y: s.line == y
      band.next = static_cast<uint8_t>(y + 1);
      // Line 0 takes no time (no line above); from line 1 on the period is known.
      if (y == 0 || static_cast<uint16_t>(camera::line_clock() - end) < static_cast<uint16_t>(band.line_ticks - kEdgeLineMarginTicks))
        continue;
      if (y == kImageHeight - 1) break;
      on_time = false;  // line y + 1 would be late: the next band starts with it
    }
    if (!on_time) {
      if (late_lines != 0xFF) ++late_lines;
      return false;
    }
  }
  edges_end_frame(s);
  band.next = 0;
  return true;
}

namespace {

// Nibble codes (Y, Cr, Cb) of the pattern's colours.
constexpr uint16_t kFieldCode = 0x766;  // Y 7, Cr 6, Cb 6: green
constexpr uint16_t kLineCode = 0xE88;   // Y 14, Cr 8, Cb 8: white
constexpr uint16_t kBallCode = 0x9C4;   // Y 9, Cr 12, Cb 4: orange
constexpr uint8_t kBallX = 100, kBallY = 80, kBallRadius = 10;
constexpr uint8_t kLineTop = 40, kLineBottom = 42;

// One line of the pattern: the base class and the ball's span on it.
struct PatternLine {
  uint8_t base, ball;
  uint8_t ball_first, ball_last;  // first > last: no ball on this line
};

// The ball's half-width on the lines dy = 0..10 from its centre:
// floor(sqrt(r^2 - dy^2)), r = 10.
constexpr uint8_t kBallHalfWidth[kBallRadius + 1] MCU_FLASH = {10, 9, 9, 9, 9, 8, 8, 7, 6, 4, 0};

PatternLine pattern_line(uint8_t y) {
  PatternLine line;
  line.base = camera::module_class(y >= kLineTop && y <= kLineBottom ? kLineCode : kFieldCode);
  line.ball = camera::module_class(kBallCode);
  line.ball_first = 1;
  line.ball_last = 0;
  uint8_t dy = static_cast<uint8_t>(y >= kBallY ? y - kBallY : kBallY - y);
  if (dy <= kBallRadius) {
    uint8_t half = mcu::flash_read(&kBallHalfWidth[dy]);
    line.ball_first = static_cast<uint8_t>(kBallX - half);
    line.ball_last = static_cast<uint8_t>(kBallX + half);
  }
  return line;
}

// Pixels x0 .. x0 + count - 1 of a pattern line into `out`.
void fill_pattern(const PatternLine& line, uint8_t x0, uint8_t count, uint8_t* out) {
  for (uint8_t i = 0; i < count; ++i) {
    uint8_t x = static_cast<uint8_t>(x0 + i);
    out[i] = x >= line.ball_first && x <= line.ball_last ? line.ball : line.base;
  }
}

// The grid's frame runs on the test pattern: its 869 B and a 160-byte
// line do not fit in 1 KB together (docs/vision_fw.md). The pattern stands in for the camera, so a buffer is only refilled when its
// pixels change (the ball's lines, the white line's edges), and the
// frame's cycles are the algorithm's but for that.
}  // namespace

void run_grid_frame(GridWork& w, uint8_t threshold) {
  grid_begin_frame(w.grid, threshold);
  uint8_t chunk_class = 0xFF;  // the chunk's class when all its pixels are one, else 0xFF
  for (uint8_t y = 0; y < kImageHeight; ++y) {
    PatternLine line = pattern_line(y);
    for (uint8_t x = 0; x < kImageWidth; x = static_cast<uint8_t>(x + kGridChunk)) {
      bool plain = line.ball_first > line.ball_last || x > line.ball_last || static_cast<uint8_t>(x + kGridChunk - 1) < line.ball_first;
      if (!plain || chunk_class != line.base) {
        fill_pattern(line, x, kGridChunk, w.chunk);
        chunk_class = plain ? line.base : 0xFF;
      }
      grid_add_pixels(w.grid, w.chunk, kGridChunk);
    }
    grid_end_line(w.grid);
  }
}


uint8_t test_pattern_class(uint8_t x, uint8_t y) {
  uint8_t out;
  fill_pattern(pattern_line(y), x, 1, &out);
  return out;
}

}  // namespace vision_fw
