// The vision module's board (thesis 10.1, figure 10.2): an ATmega8 @16 MHz
// with a CMOS camera clocked from the same crystal, and on the Dynamixel bus.
//
// Pin map (ours; the thesis gives no schematic, docs/vision_fw.md):
//   PD0 RXD, PD1 TXD      the bus, through a one-wire buffer as on the AX-12
//   PB0                   bus direction: high while the module transmits
//   PD4..PD7              camera data bits 4..7: only the 4 MSBs are wired,
//                         read in one cycle as the upper nibble of PIND
//   PD2 (INT0)            VSYNC, the frame start
//   PD3 (INT1)            HREF, a line's pixels valid
//   PC4 SDA, PC5 SCL      the camera's register port (TWI)
//   PB1                   test point: toggles at the end of every frame
//   PB2                   test point: low while waiting for the camera
//                         (VSYNC, HREF), high while working
//   PD4..PD7, PD2, PD3 are inputs (the reset default); vision_fw/avr/camera.cpp
//   reads them.
#pragma once
#include <stdint.h>
#include "mcu/hal/gpio.hpp"

// The HAL's UART backend looks for ::board::BusDirection.
namespace board {
using BusDirection = mcu::gpio::Pin<mcu::gpio::PortB, 0>;
}  // namespace board

namespace vision_fw {
namespace board {

using ::board::BusDirection;
using CameraVsync = mcu::gpio::Pin<mcu::gpio::PortD, 2>;
using CameraHref = mcu::gpio::Pin<mcu::gpio::PortD, 3>;
constexpr uint8_t kCameraDataMask = 0xF0;  // PIND's upper nibble
using FrameDone = mcu::gpio::Pin<mcu::gpio::PortB, 1>;
using Busy = mcu::gpio::Pin<mcu::gpio::PortB, 2>;

}  // namespace board
}  // namespace vision_fw
