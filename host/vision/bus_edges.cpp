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
  BusSegments out;
  uint8_t head[2] = {0, 0};  // frame_counter, result_count
  out.result = read_records(master, id, vision_fw::kSegmentRecordBytes, vision_fw::kMaxEdgeResults, head, &out.torn,
                            [&out](const uint8_t* b) { out.segments.push_back(segment_of_window(b)); });
  out.frame = head[0];
  out.count = head[1];
  return out;
}

}  // namespace vision
}  // namespace host
