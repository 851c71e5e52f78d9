// Rendered camera frames as the host build's camera (vision_fw/host/
// camera_feed.hpp), each feed wired to one module's MCU (set_feed) or to
// the process (ScopedFeed, for code outside of an MCU's event).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "host/world/camera.hpp"
#include "mcu/host/scheduler.hpp"
#include "vision_fw/host/camera_feed.hpp"

namespace host {
namespace vision {

class FrameFeed final : public vision_fw::camera::Feed {
 public:
  explicit FrameFeed(std::vector<uint8_t> stream) : stream_(std::move(stream)), latched_(stream_) {}
  // Applied to the stream at each frame's start, as simavr's camera part
  // does (the camera's registers acting on the image). Empty: none.
  void set_frame_filter(std::function<void(std::vector<uint8_t>&)> filter) { filter_ = std::move(filter); }
  void next_frame() override {
    ++frames_;
    latched_ = stream_;
    if (filter_) filter_(latched_);
  }
  const uint8_t* line(uint8_t index) override {
    size_t offset = static_cast<size_t>(index) * 320;
    return offset + 320 <= latched_.size() ? &latched_[offset] : nullptr;
  }
  uint64_t frames() const { return frames_; }

 private:
  std::vector<uint8_t> stream_, latched_;
  std::function<void(std::vector<uint8_t>&)> filter_;
  uint64_t frames_ = 0;
};

// The same at a camera's rate on a simulation's clock: a frame is due
// `period` after the last one began (the vision module's host build on the
// bus, as the simulated camera of simavr paces the chip).
class PacedFeed final : public vision_fw::camera::Feed {
 public:
  PacedFeed(std::vector<uint8_t> stream, const mcu::host::Scheduler& scheduler, mcu::host::Time period)
      : frames_(std::move(stream)), scheduler_(scheduler), period_(period) {}
  void next_frame() override {
    frames_.next_frame();
    next_at_ = scheduler_.now() + period_;
  }
  bool frame_ready() override { return scheduler_.now() >= next_at_; }
  const uint8_t* line(uint8_t index) override { return frames_.line(index); }
  uint64_t frames() const { return frames_.frames(); }
  void set_frame_filter(std::function<void(std::vector<uint8_t>&)> filter) {
    frames_.set_frame_filter(std::move(filter));
  }

 private:
  FrameFeed frames_;
  const mcu::host::Scheduler& scheduler_;
  mcu::host::Time period_;
  mcu::host::Time next_at_ = 0;
};

// A robot's head camera for the host build of its module (host/sim/
// robot_rig.hpp): a frame is due when a new render came, once. The host
// build's frames take no simulated time, so the module's frames are the
// renders, each read at the module's next event (its clock's tick, at most
// 0.5 ms later). Until the first render: no frames.
class RenderFeed final : public vision_fw::camera::Feed {
 public:
  void show(std::vector<uint8_t> stream) {
    stream_ = std::move(stream);
    due_ = true;
  }
  void next_frame() override {
    due_ = false;
    ++frames_;
  }
  bool frame_ready() override { return due_; }
  const uint8_t* line(uint8_t index) override {
    size_t offset = static_cast<size_t>(index) * 320;
    return offset + 320 <= stream_.size() ? &stream_[offset] : nullptr;
  }
  uint64_t frames() const { return frames_; }

 private:
  std::vector<uint8_t> stream_;
  bool due_ = false;
  uint64_t frames_ = 0;
};

// Installs the process's feed for a scope (code outside of an MCU's event).
class ScopedFeed {
 public:
  explicit ScopedFeed(vision_fw::camera::Feed& feed) { vision_fw::camera::set_feed(&feed); }
  ~ScopedFeed() { vision_fw::camera::set_feed(nullptr); }
  ScopedFeed(const ScopedFeed&) = delete;
  ScopedFeed& operator=(const ScopedFeed&) = delete;
};

}  // namespace vision
}  // namespace host
