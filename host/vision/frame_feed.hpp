// A rendered camera frame as the host build's camera (vision_fw/host/
// camera_feed.hpp): every frame the same stream, until another is set.
#pragma once
#include <cstdint>
#include <vector>

#include "host/world/camera.hpp"
#include "vision_fw/host/camera_feed.hpp"

namespace host {
namespace vision {

class FrameFeed final : public vision_fw::camera::Feed {
 public:
  explicit FrameFeed(std::vector<uint8_t> stream) : stream_(std::move(stream)) {}
  void next_frame() override { ++frames_; }
  const uint8_t* line(uint8_t index) override {
    size_t offset = static_cast<size_t>(index) * 320;
    return offset + 320 <= stream_.size() ? &stream_[offset] : nullptr;
  }
  uint64_t frames() const { return frames_; }

 private:
  std::vector<uint8_t> stream_;
  uint64_t frames_ = 0;
};

// Installs a feed for a scope (the host build's camera has one for the process).
class ScopedFeed {
 public:
  explicit ScopedFeed(vision_fw::camera::Feed& feed) { vision_fw::camera::set_feed(&feed); }
  ~ScopedFeed() { vision_fw::camera::set_feed(nullptr); }
  ScopedFeed(const ScopedFeed&) = delete;
  ScopedFeed& operator=(const ScopedFeed&) = delete;
};

}  // namespace vision
}  // namespace host
