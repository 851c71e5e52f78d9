// The camera's start-up table as the tests expect to see it on the TWI
// (vision_fw/camera_config.cpp, docs/vision_fw.md "Camera registers"):
// written out here, not taken from the firmware, so a changed table fails.
#pragma once
#include <vector>

#include "host/vision/camera_registers.hpp"

namespace test {

inline const std::vector<host::vision::CameraRegisters::Write>& expected_camera_startup() {
  static const std::vector<host::vision::CameraRegisters::Write> table = {
      {0x12, 0x80}, {0x12, 0x24}, {0x13, 0x21}, {0x14, 0x24}, {0x11, 0x01},
      {0x17, 0x40}, {0x18, 0xE2}, {0x19, 0x11}, {0x1A, 0x86},
  };
  return table;
}

}  // namespace test
