// Host only: where the host build's camera interface (vision_fw/camera.hpp)
// gets its bytes. A feed hands out the frames' nibble streams in the
// sensor's order (per line 320 nibbles Cb0 Y0 Cr0 Y1 ..., the 4 MSBs of
// each byte, as host/world/camera.hpp renders them); the same stream the
// simavr camera part (host/simavr/camera_part.hpp) puts on the AVR's pins.
// One feed for the process: a simulation has one vision module.
#pragma once
#include <stdint.h>

namespace vision_fw {
namespace camera {

class Feed {
 public:
  virtual ~Feed() = default;
  // The next frame begins (wait_frame).
  virtual void next_frame() = 0;
  // Whether a frame is due (frame_ready): the firmware's main loop on the
  // host asks at every pass; by default every pass gets one.
  virtual bool frame_ready() { return true; }
  // Line `index` (0..119) of the current frame: 320 nibbles, or nullptr for
  // a line of zeros.
  virtual const uint8_t* line(uint8_t index) = 0;
};

// nullptr: lines of zeros (no camera).
void set_feed(Feed* feed);

}  // namespace camera
}  // namespace vision_fw
