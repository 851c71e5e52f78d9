#include "frame_regions.hpp"

#include <memory>
#include <stdexcept>

#include "host/vision/frame_feed.hpp"
#include "vision_fw/camera.hpp"
#include "vision_fw/grid.hpp"

namespace host {
namespace vision {

std::vector<uint8_t> frame_classes(const world::CameraFrame& frame, const vision_fw::Lut& lut) {
  std::vector<uint8_t> classes(static_cast<size_t>(frame.width) * frame.height);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      classes[static_cast<size_t>(v) * frame.width + u] = vision_fw::lut_class(lut.entry, frame.code_at(u, v));
  return classes;
}

std::vector<vision_fw::RegionResult> frame_regions(const world::CameraFrame& frame, const vision_fw::Lut& lut,
                                                   uint16_t min_pixels) {
  if (frame.width != vision_fw::kImageWidth || frame.height != vision_fw::kImageHeight)
    throw std::invalid_argument("frame_regions: vision_fw takes 160x120 frames");
  return stream_regions(frame.stream, lut, min_pixels);
}

namespace {
constexpr size_t kStreamSize = static_cast<size_t>(vision_fw::kImageHeight) * 2 * vision_fw::kImageWidth;
}

std::vector<vision_fw::RegionResult> stream_regions(const std::vector<uint8_t>& stream, const vision_fw::Lut& lut,
                                                    uint16_t min_pixels) {
  if (stream.size() != kStreamSize) throw std::invalid_argument("stream_regions: a stream is 120 x 320 nibbles");
  auto state = std::make_unique<vision_fw::RegionState>();
  vision_fw::regions_begin_frame(*state, vision_fw::RegionSettings{min_pixels});
  // The lines through the host build's READ Line (vision_fw/host/camera.cpp),
  // the firmware's own camera interface.
  FrameFeed feed(stream);
  ScopedFeed scoped(feed);
  vision_fw::camera::wait_frame();
  uint8_t line[vision_fw::kImageWidth];
  for (int v = 0; v < vision_fw::kImageHeight; ++v) {
    vision_fw::camera::read_line(line, lut.entry, nullptr);
    vision_fw::regions_add_line(*state, line);
  }
  vision_fw::regions_end_frame(*state);
  return std::vector<vision_fw::RegionResult>(state->results, state->results + state->result_count);
}

std::vector<uint8_t> stream_grid(const std::vector<uint8_t>& stream, const vision_fw::Lut& lut, uint8_t threshold) {
  if (stream.size() != kStreamSize) throw std::invalid_argument("stream_grid: a stream is 120 x 320 nibbles");
  if (threshold < 1 || threshold > vision_fw::kMaxGridThreshold)
    throw std::invalid_argument("stream_grid: the threshold is 1..15 pixels");
  auto state = std::make_unique<vision_fw::GridState>();
  vision_fw::grid_begin_frame(*state, threshold);
  FrameFeed feed(stream);
  ScopedFeed scoped(feed);
  vision_fw::camera::wait_frame();
  uint8_t line[vision_fw::kImageWidth];
  for (int v = 0; v < vision_fw::kImageHeight; ++v) {
    vision_fw::camera::read_line(line, lut.entry, nullptr);
    vision_fw::grid_add_line(*state, line);
  }
  const uint8_t* cells = &state->cells[0][0];
  return std::vector<uint8_t>(cells, cells + vision_fw::kGridRows * vision_fw::kGridColumns);
}

std::vector<vision_fw::EdgeResult> stream_edges(const std::vector<uint8_t>& stream, const vision_fw::EdgeSettings& settings) {
  if (stream.size() != kStreamSize) throw std::invalid_argument("stream_edges: a stream is 120 x 320 nibbles");
  auto state = std::make_unique<vision_fw::EdgeState>();
  vision_fw::edges_begin_frame(*state, settings);
  for (int v = 0; v < vision_fw::kImageHeight; ++v)
    vision_fw::edges_add_line(*state, &stream[static_cast<size_t>(v) * 2 * vision_fw::kImageWidth]);
  vision_fw::edges_end_frame(*state);
  return std::vector<vision_fw::EdgeResult>(state->results, state->results + state->result_count);
}

world::CameraFrame busy_field_frame(uint32_t seed) {
  world::CameraScene scene;
  scene.ball[0] = 1.9, scene.ball[1] = -0.25, scene.ball[2] = scene.geometry.ball_diameter / 2;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  world::CameraPose pose = world::camera_looking(1.0, -0.9, 0.57, 25 * kDeg, 15 * kDeg);
  world::CameraNoise noise;
  noise.seed = seed;
  noise.y_sigma = noise.chroma_sigma = 2.0;
  return world::render(world::pinhole_camera(), pose, scene, noise);
}

}  // namespace vision
}  // namespace host
