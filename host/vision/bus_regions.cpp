#include "host/vision/bus_regions.hpp"

#include "vision_fw/control_table.hpp"

namespace host {
namespace vision {

namespace reg = vision_fw::reg;

vision_fw::RegionResult region_of_window(const uint8_t* b) {
  vision_fw::RegionResult r{};
  r.object = b[0];
  r.pixels = static_cast<uint16_t>(b[1] | b[2] << 8);
  r.centroid_x = b[3], r.centroid_y = b[4];
  r.x_min = b[5], r.x_max = b[6], r.y_min = b[7], r.y_max = b[8];
  return r;
}

dxl::Result read_window(Master& master, uint8_t id, uint8_t index, uint8_t length, uint8_t* bytes) {
  dxl::Result r = master.write_byte(id, reg::result_index, index);
  return r != dxl::Result::kOk ? r : master.read(id, reg::results, length, bytes);
}

dxl::Result read_moved(Master& master, uint8_t id, const uint8_t head[2], bool* moved) {
  uint8_t after[2];
  dxl::Result r = master.read(id, reg::frame_counter, 2, after);
  if (r == dxl::Result::kOk) *moved = after[0] != head[0] || after[1] != head[1];
  return r;
}

BusRegions read_bus_regions(Master& master, uint8_t id) {
  BusRegions out;
  uint8_t head[2];  // frame_counter, result_count
  static_assert(reg::result_count == reg::frame_counter + 1, "one read");
  if ((out.result = master.read(id, reg::frame_counter, 2, head)) != dxl::Result::kOk) return out;
  out.frame = head[0];
  if (head[1] == vision_fw::kGrowing) {  // a frame is under way: its regions are not all there
    out.torn = true;
    return out;
  }
  uint8_t count = head[1] < vision_fw::kMaxResults ? head[1] : vision_fw::kMaxResults;
  constexpr uint8_t kPerWindow = vision_fw::kWindowSize / vision_fw::kRegionRecordBytes;
  for (uint8_t first = 0; first < count; first = static_cast<uint8_t>(first + kPerWindow)) {
    uint8_t n = static_cast<uint8_t>(count - first < kPerWindow ? count - first : kPerWindow);
    uint8_t bytes[vision_fw::kWindowSize];
    uint8_t length = static_cast<uint8_t>(n * vision_fw::kRegionRecordBytes);
    if ((out.result = read_window(master, id, first, length, bytes)) != dxl::Result::kOk) return out;
    for (uint8_t i = 0; i < n; ++i) out.regions.push_back(region_of_window(bytes + i * vision_fw::kRegionRecordBytes));
  }
  // A frame that began meanwhile zeroed result_count; one that ended moved the counter.
  out.result = read_moved(master, id, head, &out.torn);
  return out;
}

}  // namespace vision
}  // namespace host
