// The camera interface (thesis 10.1 and 10.2, "READ Line"): the 4 MSBs of
// each YCrCb 4:2:2 byte on PIND's upper nibble, HREF and VSYNC polled. The
// camera is clocked from the MCU's crystal (10.1), so once a line's HREF is
// seen the bytes come every kCameraCyclesPerByte cycles and no pixel clock
// is needed (10.2: "it remains synchronous at least for one line").
//
// The contract; the backend is picked by the build (vision_fw/avr: the
// port read in an exactly timed loop; vision_fw/host: the same stream from
// a host feed, vision_fw/host/camera_feed.hpp).
#pragma once
#include <stdint.h>
#include "image_format.hpp"

namespace vision_fw {
namespace camera {

// Bytes every 8 MCU cycles: the camera's pixel clock is the 16 MHz crystal
// divided by 8 (2 MHz); a 4:2:2 pixel pair (4 bytes) is 32 cycles, the
// time the READ Line loop needs for two LUT look-ups (camera.cpp; 36 and a
// divider of 9 before the table was 256-byte aligned).
constexpr uint8_t kCyclesPerByte = 8;
constexpr uint16_t kBytesPerLine = 2 * kImageWidth;  // Cb Y Cr Y per pixel pair

// The module's colour table in the backend's form, for read_line(): on the
// AVR the 2048-entry table in flash (kDefaultFlashLut, colour_lut.hpp), on
// the host the 4096-entry kDefaultLut it folds (the same classes).
const uint8_t* module_lut();
// The class of a colour code through module_lut().
uint8_t module_class(uint16_t code);

// Whether wait_frame() has a frame to wait for: on the AVR always (it
// waits for the camera's VSYNC); on the host the feed says, at its rate
// (the host build cannot wait: its main loop runs between events).
bool frame_ready();

// Waits for the start of the next frame (VSYNC high, then low).
void wait_frame();

// Waits for the next line (HREF rising) and reads it: the class of each of
// its 160 pixels through the LUT at `lut` (module_lut(), on the AVR a
// 2048-entry table at a 256-byte boundary; on the host any 4096-entry
// table), pixel 2i and 2i+1 from the pair's Cb, Y, Cr, Y. On the AVR also
// each 4-pixel block's hint for the run encoder, hints -1 .. 40 at
// hints[-1] .. hints[40] (run_encoder.hpp: line_hints()); the host's
// encoder scans every pixel and its READ Line leaves `hints` alone. Returns
// false when the line had started already (the caller was late): then it
// waited for the one after, and that one is in `classes`. Called with
// interrupts off (an interrupt would break the cycle count), from the wait
// for HREF to the line's last byte; they stay off.
bool read_line(uint8_t* classes, const uint8_t* lut, uint8_t* hints);

}  // namespace camera
}  // namespace vision_fw
