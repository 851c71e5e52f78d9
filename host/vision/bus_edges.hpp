// The master's side of the edges image's segments (vision_fw_edges,
// algorithm 2; docs/vision_fw.md "The edges on the bus"): frame_counter and
// result_count, then the segments four at a time through the window
// (result_index, results: 7 bytes a segment), then the two again, so the
// list is one frame of segments'. result_count is kGrowing from a frame of
// segments' first band to its end (over several camera frames); the list
// is whole from its end until the next one starts (the next VSYNC).
#pragma once
#include <cstdint>
#include <vector>

#include "host/bus/bus_master.hpp"
#include "vision_fw/edges.hpp"

namespace host {
namespace vision {

struct BusSegments {
  dxl::Result result = dxl::Result::kTimeout;  // kOk: `segments` are frame `frame`'s
  bool torn = false;                           // a frame under way, or one ended meanwhile: read again
  uint8_t frame = 0;
  uint8_t count = 0;                           // result_count as read (at most kMaxEdgeResults are read)
  std::vector<vision_fw::EdgeResult> segments;
};

// One attempt; the module answers between camera lines (a master's timeout
// and retries cover a line or a frame, as for the regions).
BusSegments read_bus_segments(Master& master, uint8_t id);

// A segment from its 7 window bytes (x0, y0, x1, y1, direction, pixels low
// and high).
vision_fw::EdgeResult segment_of_window(const uint8_t* bytes);

}  // namespace vision
}  // namespace host
