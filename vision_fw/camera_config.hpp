// The camera's registers over TWI (SCCB), at start-up and on command
// (thesis 10.1, figure 10.2's I2C path: "an I2C path connects the camera to the microcontroller,
// which is used to send configuration data such as camera parameters and
// image format"). The camera is an OmniVision OV6620 at SCCB address
// 0xC0/0xC1; the start-up table and its sources: docs/vision_fw.md,
// "Camera registers".
//
// On command, through three registers (control_table.def): a WRITE of
// camera_register asks for that camera register to be read, a WRITE of
// camera_value (alone or with camera_register) for the value to be
// written and read back; camera_status says it waits, then how it went,
// and camera_value holds what was read. The transfer (0.3 to 0.6 ms at
// 100 kHz) runs in the main loop between frames - in the vertical
// blanking, never inside READ Line nor in the receive interrupt - so a
// request waits for the end of the frame under way (at most one frame,
// 122 ms at the default timing). No RAM: the request is the registers.
#pragma once
#include <stdint.h>

namespace vision_fw {

constexpr uint8_t kCameraAddress = 0x60;  // 7-bit: 0xC0 writes, 0xC1 reads

// At reset: the start-up table to the camera; camera_status becomes
// kCameraReadWaiting (camera_register's value is read at the first frame's
// end) or the error of the first write that failed (the rest not sent).
void camera_init(uint8_t* regs);
// check_write's share, for a WRITE that passed every check: a request
// when it covers camera_register or camera_value.
void camera_request(uint8_t* regs, uint8_t address, uint8_t count);
// The main loop's share, between frames: a waiting request's transfer.
void camera_service(uint8_t* regs);

}  // namespace vision_fw
