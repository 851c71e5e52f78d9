// Host only: where the host build's camera interface (vision_fw/camera.hpp)
// gets its bytes. A feed hands out the frames' nibble streams in the
// sensor's order (per line 320 nibbles Cb0 Y0 Cr0 Y1 ..., the 4 MSBs of
// each byte, as host/world/camera.hpp renders them); the same stream the
// simavr camera part (host/simavr/camera_part.hpp) puts on the AVR's pins.
//
// A feed is wired to one simulated MCU (each vision module on a bus, each
// robot's, has its own camera), and the firmware's code reads the feed of
// the MCU whose event runs; code outside of any MCU's event (the host
// tools' frame_regions, host/vision/frame_regions.hpp) reads the process's
// own feed.
#pragma once
#include <stdint.h>

namespace mcu {
namespace host {
class Mcu;
}  // namespace host
}  // namespace mcu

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

 private:
  friend struct FeedCursor;  // camera.cpp: read_line's place in the frame
  uint8_t next_line_ = 0;    // the sensor's, so a feed serves one camera
};

// `feed` is `mcu`'s camera from now on, across its resets (the wiring);
// nullptr: lines of zeros (no camera). The feed must outlive the MCU or be
// unwired first.
void set_feed(mcu::host::Mcu& mcu, Feed* feed);
// The process's feed, for code outside of any MCU's event; nullptr: zeros.
void set_feed(Feed* feed);

}  // namespace camera
}  // namespace vision_fw
