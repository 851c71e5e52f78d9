#include "host/vision/bus_grid.hpp"

#include "host/vision/bus_regions.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/grid.hpp"

namespace host {
namespace vision {

namespace reg = vision_fw::reg;

BusGridHalf read_bus_grid_half(Master& master, uint8_t id) {
  BusGridHalf out;
  uint8_t head[2];  // frame_counter, result_count
  static_assert(reg::result_count == reg::frame_counter + 1, "one read");
  static_assert(vision_fw::kWindowSize == vision_fw::kGridColumns, "a row a READ");
  if ((out.result = master.read(id, reg::frame_counter, 2, head)) != dxl::Result::kOk) return out;
  out.frame = head[0];
  if (head[1] != vision_fw::kGridHalfRows && head[1] != vision_fw::kGridRows) {
    out.torn = true;  // a frame under way, or the module runs region growing
    return out;
  }
  out.first_row = static_cast<uint8_t>(head[1] - vision_fw::kGridHalfRows);
  out.cells.resize(vision_fw::kGridHalfRows * vision_fw::kGridColumns);
  for (uint8_t r = 0; r < vision_fw::kGridHalfRows; ++r) {
    if ((out.result = read_window(master, id, static_cast<uint8_t>(out.first_row + r), vision_fw::kGridColumns,
                                  &out.cells[r * vision_fw::kGridColumns])) != dxl::Result::kOk)
      return out;
  }
  out.result = read_moved(master, id, head, &out.torn);
  return out;
}

}  // namespace vision
}  // namespace host
