// A test image for simavr: vision_fw's frames without the bus slave, a
// region frame from the camera and a grid frame on the test pattern in
// turn, to measure the whole grid's cycles on the ATmega8 (the module's
// image grids half a frame a camera frame: docs/vision_fw.md). PB1 rises
// after a region frame and falls after a grid frame; PB2 is high while
// working. vision_fw::State keeps the layout host/vision/simavr_frames.cpp
// reads: the work, then algorithm, late_lines, frame_counter, result_count.
#include <stdint.h>

#include "boards/camera/board.hpp"
#include "frames.hpp"
#include "mcu/hal/system.hpp"

namespace vision_fw {

union Work {
  RegionsWork regions;
  GridWork grid;
};
struct State {
  Work work;
  uint8_t algorithm;
  uint8_t late_lines;
  uint8_t frame_counter;
  uint8_t result_count;
};

}  // namespace vision_fw

int main() {
  using namespace vision_fw;
  namespace pins = vision_fw::board;
  State& s = mcu::instance<State>();
  pins::FrameDone::clear();
  pins::FrameDone::output();
  pins::Busy::set();
  pins::Busy::output();
  for (;;) {
    run_regions_frame(s.work.regions, 4, s.late_lines, nullptr);
    s.result_count = s.work.regions.regions.result_count;
    pins::FrameDone::set();
    run_grid_frame(s.work.grid, 3);
    pins::FrameDone::clear();
    ++s.frame_counter;
  }
}
