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

dxl::Result read_records(Master& master, uint8_t id, uint8_t record_bytes, uint8_t max, uint8_t head[2], bool* torn,
                         const std::function<void(const uint8_t*)>& take) {
  static_assert(reg::result_count == reg::frame_counter + 1, "one read");
  dxl::Result r = master.read(id, reg::frame_counter, 2, head);
  if (r != dxl::Result::kOk) return r;
  if (head[1] == vision_fw::kGrowing) {  // a frame is under way: its records are not all there
    *torn = true;
    return r;
  }
  const uint8_t count = head[1] < max ? head[1] : max;
  const uint8_t per_window = static_cast<uint8_t>(vision_fw::kWindowSize / record_bytes);
  for (uint8_t first = 0; first < count; first = static_cast<uint8_t>(first + per_window)) {
    uint8_t n = static_cast<uint8_t>(count - first < per_window ? count - first : per_window);
    uint8_t bytes[vision_fw::kWindowSize];
    if ((r = read_window(master, id, first, static_cast<uint8_t>(n * record_bytes), bytes)) != dxl::Result::kOk) return r;
    for (uint8_t i = 0; i < n; ++i) take(bytes + i * record_bytes);
  }
  // A frame that began meanwhile zeroed result_count; one that ended moved the counter.
  return read_moved(master, id, head, torn);
}

BusRegions read_bus_regions(Master& master, uint8_t id) {
  BusRegions out;
  uint8_t head[2] = {0, 0};  // frame_counter, result_count
  out.result = read_records(master, id, vision_fw::kRegionRecordBytes, vision_fw::kMaxResults, head, &out.torn,
                            [&out](const uint8_t* b) { out.regions.push_back(region_of_window(b)); });
  out.frame = head[0];
  return out;
}

}  // namespace vision
}  // namespace host
