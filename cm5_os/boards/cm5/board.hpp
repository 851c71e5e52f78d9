// The CM5's pins for cm5_os (thesis 3.2.1, fig. 3.1: the bus buffer, 5
// buttons and 7 LEDs; the thesis has no schematic). PE2 switches the
// half-duplex buffer (as in tests/avr/cm5_board/board.hpp). The LEDs and
// buttons follow ROBOTIS's example code for its later ATmega controllers
// (CM-510, CM-700: LEDs PC0-PC6 lit low, START on PD0, the four arrows on
// PE4-PE7, pressed low with the pull-ups on), taken to hold for the CM-5:
// to be checked on a board (docs/cm5_os.md, pin map). USART1 (PD2 RXD1,
// PD3 TXD1) is the PC port: mcu/hal/console.hpp.
#pragma once
#include "mcu/hal/gpio.hpp"

namespace board {
using BusDirection = mcu::gpio::Pin<mcu::gpio::PortE, 2>;
using LedPower = mcu::gpio::Pin<mcu::gpio::PortC, 0>;
using LedTxd = mcu::gpio::Pin<mcu::gpio::PortC, 1>;
using LedRxd = mcu::gpio::Pin<mcu::gpio::PortC, 2>;
using LedAux = mcu::gpio::Pin<mcu::gpio::PortC, 3>;
using LedManage = mcu::gpio::Pin<mcu::gpio::PortC, 4>;
using LedProgram = mcu::gpio::Pin<mcu::gpio::PortC, 5>;
using LedPlay = mcu::gpio::Pin<mcu::gpio::PortC, 6>;
using ButtonStart = mcu::gpio::Pin<mcu::gpio::PortD, 0>;
using ButtonUp = mcu::gpio::Pin<mcu::gpio::PortE, 4>;
using ButtonDown = mcu::gpio::Pin<mcu::gpio::PortE, 5>;
using ButtonLeft = mcu::gpio::Pin<mcu::gpio::PortE, 6>;
using ButtonRight = mcu::gpio::Pin<mcu::gpio::PortE, 7>;
}  // namespace board
