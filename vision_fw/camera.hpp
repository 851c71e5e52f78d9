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

// The camera's byte clock in the edges image (vision_fw_edges: docs/vision_fw.md
// "The edges on the bus"): CLKRC 3, the camera's clock / 8, a byte every 16
// MCU cycles (camera_config.cpp; the OV-series rule as read: 4 x (CLKRC +
// 1)), and with it every line twice as long as at CLKRC 1, so that a
// line's edges have the time. read_raw_line reads at this rate.
constexpr uint8_t kRawCyclesPerByte = 24;
// The camera's CLKRC for a byte every `cycles` MCU cycles.
constexpr uint8_t clock_prescaler(uint8_t cycles) { return static_cast<uint8_t>(cycles / 4 - 1); }

// READ Line for the edges: the line's 320 raw nibbles, no LUT, packed two a byte into
// the 160 bytes at `packed` (edges.hpp: stream byte 2i in the low nibble
// of byte i, 2i + 1 in the high one). Returns false, reading nothing, when
// the line had started already (the caller was late: the edges take no
// other line in its place). Called with interrupts off, as read_line.
bool read_raw_line(uint8_t* packed);

// A free-running clock of kLineClockCycles MCU cycles a tick (the AVR's
// Timer1, started by the first read_raw_line), to tell whether the next
// line has begun: its ticks from one line's end to the next's are the
// camera's line period. Always 0 on the host, whose lines are never late.
constexpr uint8_t kLineClockCycles = 8;
uint16_t line_clock();

}  // namespace camera
}  // namespace vision_fw
