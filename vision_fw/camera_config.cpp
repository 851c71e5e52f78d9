#include "camera_config.hpp"

#include "camera.hpp"
#include "control_table.hpp"
#include "mcu/hal/system.hpp"
#include "mcu/hal/twi.hpp"

namespace vision_fw {
namespace {

// The camera's byte clock: READ Line's 8 cycles, the edges image's 16 (camera.hpp).
constexpr uint8_t kClockPrescaler = camera::clock_prescaler(VISION_FW_EDGES ? camera::kRawCyclesPerByte : camera::kCyclesPerByte);
static_assert(camera::clock_prescaler(camera::kCyclesPerByte) == 0x01, "READ Line's byte clock is CLKRC 1");

// The start-up table, (register, value) in the order sent (docs/vision_fw.md
// gives each one's source): a soft reset first, so a module reset starts
// the camera from its reset values too.
constexpr uint8_t kStartup[] MCU_FLASH = {
    0x12, 0x80,  // COMA: SRST, every register to its reset value
    0x12, 0x24,  // COMA: YCrCb (not RGB), AGC and AWB on
    0x13, 0x21,  // COMB: the 8-bit bus (Cb Y Cr Y on Y7..Y0, one byte a PCLK), auto exposure
    0x14, 0x24,  // COMC: QCIF, 176 x 144
    0x11, kClockPrescaler,  // CLKRC: the clock / 2, a byte every 8 cycles of the MCU's 16 MHz (the edges image: / 8, 16)
    0x17, 0x40,  // HREFST: QCIF's 0x38 + 8, the centred 160 columns
    0x18, 0xE2,  // HREFEND: 0x3A + 8 + 160
    0x19, 0x11,  // VSTRT: QCIF's 0x05 + 12, the centred 120 lines
    0x1A, 0x86,  // VEND: 0x06 + 12 + 120
};

// kCameraDone, kCameraNoAnswer or kCameraBusStuck.
uint8_t status_of(mcu::twi::Result result) { return result ? static_cast<uint8_t>(result + 2) : 0; }

}  // namespace

void camera_init(uint8_t* regs) {
  mcu::twi::init();
  mcu::twi::Result result = mcu::twi::kOk;
  for (uint8_t i = 0; i < sizeof kStartup && result == mcu::twi::kOk; i = static_cast<uint8_t>(i + 2)) {
    uint8_t bytes[2] = {mcu::flash_read(&kStartup[i]), mcu::flash_read(&kStartup[i + 1])};
    result = mcu::twi::write(kCameraAddress, bytes, 2);
  }
  regs[reg::camera_status] = result == mcu::twi::kOk ? static_cast<uint8_t>(kCameraReadWaiting) : status_of(result);
}

void camera_request(uint8_t* regs, uint8_t address, uint8_t count) {
  uint8_t last = static_cast<uint8_t>(address + count - 1);
  if (address > reg::camera_value || last < reg::camera_register) return;
  regs[reg::camera_status] = last >= reg::camera_value ? kCameraWriteWaiting : kCameraReadWaiting;
}

// A write is the SCCB 3-phase write (register, value); every request then
// reads the register: a 2-phase write of its address, a 2-phase read.
void camera_service(uint8_t* regs) {
  uint8_t request, bytes[2];
  {
    mcu::CriticalSection taken;  // the request and its two bytes as one
    request = regs[reg::camera_status];
    if (request != kCameraReadWaiting && request != kCameraWriteWaiting) return;
    bytes[0] = regs[reg::camera_register];
    bytes[1] = regs[reg::camera_value];
    regs[reg::camera_status] = static_cast<uint8_t>(request | kCameraUnderWay);
  }
  mcu::twi::Result result = mcu::twi::kOk;
  if (request == kCameraWriteWaiting) result = mcu::twi::write(kCameraAddress, bytes, 2);
  if (result == mcu::twi::kOk) result = mcu::twi::write(kCameraAddress, bytes, 1);
  if (result == mcu::twi::kOk) result = mcu::twi::read(kCameraAddress, &bytes[1], 1);
  mcu::CriticalSection done;
  if (regs[reg::camera_status] != (request | kCameraUnderWay)) return;  // a newer request: the next pass
  if (result == mcu::twi::kOk) regs[reg::camera_value] = bytes[1];
  regs[reg::camera_status] = status_of(result);
}

}  // namespace vision_fw
