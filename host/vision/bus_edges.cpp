#include "host/vision/bus_edges.hpp"

#include "host/vision/bus_regions.hpp"
#include "vision_fw/control_table.hpp"

namespace host {
namespace vision {

vision_fw::EdgeResult segment_of_window(const uint8_t* b) {
  vision_fw::EdgeResult s{};
  s.x0 = b[0], s.y0 = b[1], s.x1 = b[2], s.y1 = b[3];
  s.direction = b[4];
  s.pixels = static_cast<uint16_t>(b[5] | b[6] << 8);
  return s;
}

BusSegments read_bus_segments(Master& master, uint8_t id) {
  namespace reg = vision_fw::reg;
  BusSegments out;
  uint8_t head[2];  // frame_counter, result_count
  static_assert(reg::result_count == reg::frame_counter + 1, "one read");
  if ((out.result = master.read(id, reg::frame_counter, 2, head)) != dxl::Result::kOk) return out;
  out.frame = head[0];
  out.count = head[1];
  if (head[1] == vision_fw::kGrowing) {  // a frame of segments is under way
    out.torn = true;
    return out;
  }
  uint8_t count = head[1] < vision_fw::kMaxEdgeResults ? head[1] : vision_fw::kMaxEdgeResults;
  constexpr uint8_t kPerWindow = vision_fw::kWindowSize / vision_fw::kSegmentRecordBytes;
  for (uint8_t first = 0; first < count; first = static_cast<uint8_t>(first + kPerWindow)) {
    uint8_t n = static_cast<uint8_t>(count - first < kPerWindow ? count - first : kPerWindow);
    uint8_t bytes[vision_fw::kWindowSize];
    uint8_t length = static_cast<uint8_t>(n * vision_fw::kSegmentRecordBytes);
    if ((out.result = read_window(master, id, first, length, bytes)) != dxl::Result::kOk) return out;
    for (uint8_t i = 0; i < n; ++i) out.segments.push_back(segment_of_window(bytes + i * vision_fw::kSegmentRecordBytes));
  }
  out.result = read_moved(master, id, head, &out.torn);
  return out;
}

}  // namespace vision
}  // namespace host
