// vision_fw's region growing (thesis 10.2.1) on a simulated camera frame,
// as the firmware will run it: line by line, each pixel's 12-bit code of
// the 4:2:2 nibble stream (its Y, its pair's Cr and Cb) through the LUT,
// the line of classes into regions_add_line. The start of tools/vision_run.
// The busy field scene of the tests and `make bench`: busy_field_frame().
#pragma once
#include <cstdint>
#include <vector>
#include "host/world/camera.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/edges.hpp"
#include "vision_fw/regions.hpp"

namespace host {
namespace vision {

// The class of every pixel as the firmware sees it, row-major.
std::vector<uint8_t> frame_classes(const world::CameraFrame& frame, const vision_fw::Lut& lut);
// The frame's regions (at most kMaxResults, the largest; unordered).
std::vector<vision_fw::RegionResult> frame_regions(const world::CameraFrame& frame, const vision_fw::Lut& lut,
                                                   uint16_t min_pixels = 1);
// The same from a stream (120 x 320 nibbles: a rendered frame's or an image
// file's, host/vision/image_file.hpp); throws std::invalid_argument on
// another size.
std::vector<vision_fw::RegionResult> stream_regions(const std::vector<uint8_t>& stream, const vision_fw::Lut& lut,
                                                    uint16_t min_pixels = 1);
// vision_fw's gridding (10.2.2) of a stream: 24 rows of 32 cells, each the
// foreground object << 4 | the background object.
std::vector<uint8_t> stream_grid(const std::vector<uint8_t>& stream, const vision_fw::Lut& lut, uint8_t threshold);
// vision_fw's on-line edge clustering (10.2.3) of a stream (no LUT: the
// three channels' gradients).
std::vector<vision_fw::EdgeResult> stream_edges(const std::vector<uint8_t>& stream, const vision_fw::EdgeSettings& settings);

// A busy 160x120 view for the tests and benchmarks: from the penalty area's
// corner towards the yellow goal, 0.57 m up (the 2009 robot), 15 deg down:
// the goal, the ball, the penalty area and goal-line lines, carpet, the
// hall beyond; the camera's default noise (sigma 2).
world::CameraFrame busy_field_frame(uint32_t seed = 1);

}  // namespace vision
}  // namespace host
