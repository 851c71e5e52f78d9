// A cm5_os image on the AVR: main() (the set-up, then os::start, which
// never returns) and the bus's receive bottom half (os/host/os_firmware.hpp
// is the host's descriptor).
//
//   CM5_FIRMWARE(cm5_os, setup, bus::receive_from_isr)
//
// The receive interrupt's top half is the HAL's (mcu/avr/uart.cpp: 26
// cycles, the byte into mcu_rx_ring, then a jump here unless this runs
// already). This bottom half hands the queued bytes to `receive` (which may
// os::signal_from_isr) and waits, interrupts on, about 22 us for a burst's
// next byte (mcu_rx_wait) before it leaves: leaving and coming back costs
// some 150 cycles a byte, and at 1 Mbps a byte comes every 160 (the simavr
// run overran so). At its exit the kernel applies the signals
// (os::kernel::isr_exit) and switches to a woken thread that outranks the
// interrupted one; a tick taken during the wait leaves its switch to that
// exit too (kernel::in_isr), so no thread is switched out with the bottom
// half under it. It runs on the interrupted thread's stack, like the tick.
#pragma once
#include <avr/interrupt.h>
#include <stdint.h>
#include "mcu/avr/chip.hpp"
#include "mcu/avr/firmware_port.hpp"
#include "os/kernel.hpp"
#include "os/scheduler.hpp"

#define CM5_FIRMWARE(name, setup, receive)                                     \
  ISR(MCU_UART_BOTTOM_VECTOR) {                                                \
    mcu_rx_bottom_running = 1;                                                 \
    ::os::kernel::k().in_isr = 1;                                              \
    for (;;) {                                                                 \
      uint8_t tail = mcu_rx_tail;                                              \
      if (tail == mcu_rx_head && !mcu_rx_wait(tail)) break;                    \
      uint8_t byte = mcu_rx_ring[tail];                                        \
      mcu_rx_tail = static_cast<uint8_t>((tail + 1) & (kMcuRxRingSize - 1));   \
      receive(byte);                                                           \
    }                                                                          \
    mcu_rx_bottom_running = 0;                                                 \
    ::os::kernel::isr_exit();                                                  \
  }                                                                            \
  int main() {                                                                  \
    setup();                                                                    \
    ::os::start();                                                              \
  }
