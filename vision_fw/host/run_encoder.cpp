// The run encoder on the host: the plain loop (vision_fw/avr has the same
// runs in assembly).
#include "run_encoder.hpp"

#include "colour_lut.hpp"

namespace vision_fw {

uint8_t encode_line(Run* runs, const uint8_t* classes, uint8_t& dropped) {
  uint8_t count = 0;
  uint8_t x = 0;
  while (x < kImageWidth) {
    const uint8_t object = classes[x];
    const uint8_t start = x;
    while (x < kImageWidth && classes[x] == object) ++x;
    if (object == kUnknown) continue;
    if (count == kMaxRunsPerLine) {
      if (dropped != 0xFF) ++dropped;
      continue;
    }
    runs[count++] = Run{start, static_cast<uint8_t>(x - start), object, kNoRegion};
  }
  return count;
}

}  // namespace vision_fw
