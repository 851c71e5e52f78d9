// vision_fw's control table type, from control_table.def: a small slave of
// the family's core (short packets in, results out through a window).
#pragma once
#include <stdint.h>
#include "mcu/dxl/table.hpp"
#include "variant.hpp"

namespace vision_fw {

constexpr uint8_t kFirmwareVersion = 1;
// Ours, not a ROBOTIS number: the family's sensor boards are 0x51nn, the IO
// board 0x5101 and this module 0x5102 (cm5_os/bus/master.hpp's kModelVision).
constexpr uint16_t kModelNumber = 0x5102;

// algorithm values (thesis 10.2.1-10.2.3). vision_fw runs region growing
// and the grid: its table's range for algorithm is 0..kGrid, a write of
// edges a range error; vision_fw_edges runs the edges alone: 2..2
// (docs/vision_fw.md).
enum Algorithm : uint8_t { kRegions = 0, kGrid = 1, kEdges = 2 };

// The rows whose values are the image's (control_table.def; variant.hpp):
// algorithm's default and range, and the threshold register's (19,
// grid_threshold: in the edges image an edge point's |G|, eq. 10.3 summed
// over Y, Cr and Cb, whose largest is 90).
struct GridImage {
  static constexpr uint8_t kAlgorithm = kRegions, kAlgorithmMin = kRegions, kAlgorithmMax = kGrid;
  static constexpr uint8_t kThreshold = 3, kThresholdMax = 15;
};
struct EdgesImage {
  static constexpr uint8_t kAlgorithm = kEdges, kAlgorithmMin = kEdges, kAlgorithmMax = kEdges;
  static constexpr uint8_t kThreshold = 6, kThresholdMax = 90;
};
#if VISION_FW_EDGES
using Image = EdgesImage;
#else
using Image = GridImage;
#endif

// The camera's registers (camera_config.hpp): an OV6620's file ends at
// 0x4F, camera_register's range. camera_status's values: a request waits
// for the next frame's end (1 read, 2 write: the bit 0x80 while its
// transfer is under way), or the last one's outcome.
constexpr uint8_t kCameraLastRegister = 0x4F;
enum CameraStatus : uint8_t {
  kCameraDone = 0,          // camera_value holds the camera register's value
  kCameraReadWaiting = 1,   // camera_register was written: it is read at the next frame's end
  kCameraWriteWaiting = 2,  // camera_value was written: it goes to the camera, then is read back
  kCameraNoAnswer = 3,      // the camera did not acknowledge (mcu::twi::kNoAcknowledge + 2)
  kCameraBusStuck = 4,      // a step timed out: SCL held low (mcu::twi::kTimeout + 2)
  kCameraUnderWay = 0x80,   // with 1 or 2: its transfer runs now
};

// reg::results == 36, ...
namespace reg {
enum : uint8_t {
#define DXL_REGISTER(address, name, size, access, area, initial, min, max) name = address,
#include "control_table.def"
#undef DXL_REGISTER
};
// The edges image's name for register 19 (the table's is grid_threshold).
constexpr uint8_t edge_threshold = grid_threshold;
}  // namespace reg

// The results window (vision.cpp), 32 bytes: for region growing the last
// frame's regions from record result_index on, 9 bytes a region, zeros
// past the last (three whole regions and the fourth's first 5 bytes); for
// the grid the 32 cells of grid row result_index when the last frame made
// it, else zeros (docs/vision_fw.md "Gridding on the bus"); for the edges
// the last frame of segments' from record result_index on, 7 bytes a
// segment (x0, y0, x1, y1, direction, pixels low and high: edges.hpp's
// EdgeResult), zeros past the last (four whole and the fifth's first 4).
constexpr uint8_t kRegionRecordBytes = 9;
constexpr uint8_t kSegmentRecordBytes = 7;
constexpr uint8_t kWindowSize = 32;

// result_count while a frame's regions grow: the window is not one frame's.
constexpr uint8_t kGrowing = 0xFF;

struct ControlTable {
  static constexpr uint8_t kSize = reg::results + kWindowSize;
  static constexpr uint8_t kStorageSize = reg::results;  // the window is served by read_into
  static constexpr uint8_t kEepromSize = 20;  // the common part and the algorithm's settings (17-19)
  static constexpr uint8_t kRegisteredAddress = dxl::kNoRegister;  // no REG_WRITE/ACTION
  static constexpr uint8_t kLockAddress = dxl::kNoRegister;        // no lock
  static constexpr uint8_t kLockedFirst = 0;
  static constexpr uint8_t kLockedLast = 0;
  static constexpr uint16_t kEepromBase = 0;
  // A small slave: a WRITE of up to 5 bytes in, a READ of the window out;
  // answered once the packet is in (no zero-delay arming: the module
  // answers between camera lines anyway).
  static constexpr uint8_t kMaxParams = 6;
  static constexpr uint8_t kMaxReadLength = kWindowSize;
  static constexpr bool kArmedAnswers = false;
  static constexpr bool kSkipForeign = true;  // others' packets skipped in the receive interrupt (docs/vision_fw.md)
  static const uint8_t kRegisterCount;
  static const uint16_t kLayoutVersion;
  static const dxl::Register* registers();  // in flash
  static const uint8_t* byte_map();         // in flash
  // The write path's check, byte by byte (mcu/dxl/table.hpp ByteRanges:
  // some 300 B less flash than the byte map's register by register).
  static constexpr uint8_t kByteRangesSize = reg::results;
  static const uint8_t* byte_ranges();      // in flash
  static const uint8_t* default_image();    // in flash: the factory defaults (table.hpp DefaultImage)
  static uint8_t check_write(const uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count);
  // A READ's bytes: the registers from regs, the window's from the last
  // frame's results (vision.cpp), in the receive interrupt.
  static void read_into(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out);
};

}  // namespace vision_fw
