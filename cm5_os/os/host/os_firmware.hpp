// A cm5_os image on the host: a firmware descriptor (mcu/host/firmware_port.hpp)
// whose init is main()'s set-up and os::start(), whose poll runs the CPU,
// and whose receive interrupt hands bytes to `receive` (os/avr/os_firmware.hpp
// is the AVR's main() and bottom half).
//
//   CM5_FIRMWARE(cm5_os, setup, bus::receive)
#pragma once
#include <stdint.h>
#include "mcu/hal/firmware.hpp"
#include "os/host/cpu.hpp"
#include "os/scheduler.hpp"

#define CM5_FIRMWARE(name, setup, receive)                                                    \
  namespace {                                                                                 \
  struct name##_cm5_app {                                                                     \
    static void init() {                                                                      \
      setup();                                                                                \
      ::os::start();                                                                          \
    }                                                                                         \
    static void poll() { ::os::host::run(); }                                                 \
    static void on_uart_receive(uint8_t byte) { ::os::host::uart_receive(byte, &receive); }   \
  };                                                                                          \
  }                                                                                           \
  MCU_FIRMWARE(name, name##_cm5_app)
