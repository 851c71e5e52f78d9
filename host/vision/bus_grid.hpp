// The master's side of the vision module's grid (vision_fw/control_table.def,
// algorithm 1; docs/vision_fw.md "Gridding on the bus"): the module grids
// half a frame a camera frame, rows 0-11 then rows 12-23, and holds that
// half until the next frame starts. After a grid frame result_count says
// which: 12 (rows 0-11) or 24 (rows 12-23); 255 while a frame grows. One
// attempt reads frame_counter and result_count, then each row of the half
// (WRITE result_index = the row, READ the 32 cells at `results`), then the
// two again, so the rows are one frame's.
#pragma once
#include <cstdint>
#include <vector>

#include "host/bus/bus_master.hpp"

namespace host {
namespace vision {

struct BusGridHalf {
  dxl::Result result = dxl::Result::kTimeout;  // kOk: `cells` are frame `frame`'s rows first_row..first_row + 11
  bool torn = false;  // no grid half (a frame under way, not the grid) or one ended meanwhile: read again
  uint8_t frame = 0;
  uint8_t first_row = 0;       // 0 or 12
  std::vector<uint8_t> cells;  // 12 x 32, row by row: foreground << 4 | background
};

// One attempt; the module answers between camera lines (a master's timeout
// and retries cover a line or a frame, as for the regions).
BusGridHalf read_bus_grid_half(Master& master, uint8_t id);

}  // namespace vision
}  // namespace host
