// On-line image gridding (thesis 10.2.2, figure 10.6, table 10.2): the
// 160x120 image as 32x24 cells of 5x5 pixels, one byte a cell holding the
// highest-priority foreground object (high nibble) and background object
// (low nibble) whose pixel count in the cell reached a threshold. Lines are
// counted into a 5-line history; after every fifth line one grid row is
// written. 768 bytes of result a frame.
//
// RAM: cells 768 B and 96 B past them, 5 B of counters: 869 B. The band's
// history (32 cells x 8 objects x a 4-bit saturating count = 128 B) lives
// in the grid rows not written yet: band r's history is the 128 bytes from
// row r on, so only the last three bands reach past the 768 (by 96 B at
// most), and the row is written over the history it is made of.
// Lines may come in pieces (grid_add_pixels), so the camera loop can feed
// the grid without a 160-byte line buffer beside it.
#pragma once
#include <stdint.h>
#include "image_format.hpp"

namespace vision_fw {

constexpr uint8_t kCellSize = 5;
constexpr uint8_t kGridColumns = kImageWidth / kCellSize;  // 32
constexpr uint8_t kGridRows = kImageHeight / kCellSize;    // 24
constexpr uint8_t kGridObjects = 8;                        // object codes 1..8 (table 10.2)
constexpr uint8_t kMaxGridThreshold = 15;                  // the history's counts saturate there
static_assert(kGridColumns == 32 && kGridRows == 24, "thesis 10.2.2: 32x24 cells");
constexpr uint8_t kGridHistoryBytes = kGridColumns * kGridObjects / 2;  // 128: one band
// The history of the last band starts at row 23: 96 B of it past the cells.
constexpr uint8_t kGridOverhang = kGridHistoryBytes - kGridColumns;

// Rows: the grid rows the state holds, 24 (a whole frame: the host, the
// bench image) or kGridHalfRows (the module's image: half a frame's lines a
// camera frame, its RAM; docs/vision_fw.md "Gridding on the bus").
template <uint8_t Rows>
struct GridStateN {
  union {
    // (foreground << 4) | background; 0 = nothing. Rows from `row` on are
    // not written yet: they hold the band's history.
    uint8_t cells[Rows][kGridColumns];
    // The same bytes and the overhang: the history of band r is
    // storage[32 r .. 32 r + 127], 4 bytes a cell column, nibble counts,
    // object 1 in the low nibble of the column's first byte.
    uint8_t storage[Rows * kGridColumns + kGridOverhang];
  };
  uint8_t threshold;    // pixels of an object a cell needs, 1..15
  uint8_t x;            // next pixel of the current line
  uint8_t line_in_band; // 0..4
  uint8_t row;          // grid row being accumulated
  uint8_t lines;        // lines taken this frame
};
using GridState = GridStateN<kGridRows>;
constexpr uint8_t kGridHalfRows = kGridRows / 2;
using GridHalfState = GridStateN<kGridHalfRows>;

inline uint8_t cell_foreground(uint8_t cell) { return static_cast<uint8_t>(cell >> 4); }
inline uint8_t cell_background(uint8_t cell) { return static_cast<uint8_t>(cell & 0x0F); }

// threshold 0 counts as 1, above kMaxGridThreshold as kMaxGridThreshold.
template <uint8_t Rows>
void grid_begin_frame(GridStateN<Rows>& s, uint8_t threshold);
// The next `count` pixels of the current line (pixels past the line's end
// are ignored); grid_end_line() after its last.
template <uint8_t Rows>
void grid_add_pixels(GridStateN<Rows>& s, const uint8_t* classes, uint8_t count);
template <uint8_t Rows>
void grid_end_line(GridStateN<Rows>& s);
// A whole line of kImageWidth classes.
template <uint8_t Rows>
void grid_add_line(GridStateN<Rows>& s, const uint8_t* classes);

// A whole line, counted pixel by pixel (the module's image: less flash
// than grid_add_line's runs, the same counts), then grid_end_line.
template <uint8_t Rows>
void grid_count_line(GridStateN<Rows>& s, const uint8_t* classes);

// The module's line (control_table.def's image): grid_count_line; on the
// AVR the same in assembly (vision_fw/avr/grid_line.cpp, flash), on the
// host grid_count_line itself (vision_fw/host/grid_line.cpp).
void grid_module_line(GridHalfState& s, const uint8_t* classes);

// Table 10.2's priorities, 1 highest .. 8 lowest, by object code.
uint8_t foreground_priority(uint8_t object);
uint8_t background_priority(uint8_t object);
// The byte of one cell from its objects' pixel counts (index object - 1).
uint8_t grid_cell(const uint8_t* counts, uint8_t threshold);

}  // namespace vision_fw
