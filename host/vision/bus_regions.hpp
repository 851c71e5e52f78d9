// The master's side of the vision module's results (vision_fw/control_table.def):
// frame_counter and result_count, then the regions three at a time through
// the window (result_index, results), and both again, so the list is one
// frame's (result_count is kGrowing from a frame's first line to its end). For the tests, tools and the CM5's part on the PC.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "host/bus/bus_master.hpp"
#include "vision_fw/regions.hpp"

namespace host {
namespace vision {

struct BusRegions {
  dxl::Result result = dxl::Result::kTimeout;  // kOk: `regions` are frame `frame`'s
  bool torn = false;                           // a frame under way, or one ended meanwhile: read again
  uint8_t frame = 0;
  std::vector<vision_fw::RegionResult> regions;
};

// One attempt; the module answers between camera lines (docs/vision_fw.md:
// set the master's timeout and retries to cover a line or a frame).
BusRegions read_bus_regions(Master& master, uint8_t id);

// A region from its 9 window bytes (object, pixels low and high, centroid
// x and y, x_min, x_max, y_min, y_max).
vision_fw::RegionResult region_of_window(const uint8_t* bytes);

// The results window, for every algorithm's list: WRITE result_index =
// `index`, then READ `length` bytes at `results`.
dxl::Result read_window(Master& master, uint8_t id, uint8_t index, uint8_t length, uint8_t* bytes);

// frame_counter and result_count read again after a list: `*moved` when
// they are not `head`'s (a frame began or ended meanwhile: the list is torn).
dxl::Result read_moved(Master& master, uint8_t id, const uint8_t head[2], bool* moved);

// One frame's list of records through the window, for the regions and the
// edges image's segments: frame_counter and result_count into `head`
// (result_count kGrowing: `*torn`, nothing more read), then up to `max` of
// result_count's records of `record_bytes` each, as many whole ones a READ
// as the window holds, each handed to `take` in order, then read_moved.
// The first read that failed, or the last one's result.
dxl::Result read_records(Master& master, uint8_t id, uint8_t record_bytes, uint8_t max, uint8_t head[2], bool* torn,
                         const std::function<void(const uint8_t*)>& take);

}  // namespace vision
}  // namespace host
