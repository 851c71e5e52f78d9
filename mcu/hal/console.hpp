// The console UART contract: the second, full-duplex serial port (the
// ATmega128's USART1: the CM5's PC port, or the serial-to-WLAN bridge).
//
// Unlike mcu/hal/uart.hpp (the half-duplex Dynamixel bus) this is a plain
// point-to-point line, 8N1: bytes received go into a small ring the
// receive interrupt fills and a thread or main loop empties with read();
// write() queues bytes for the transmit interrupt. Neither blocks. The rate
// is fixed at compile time (kConsoleBaud) and its error checked there.
// Backends: mcu/avr/console/console.cpp (ATmega128 only, linked by the
// images that use it), mcu/host/hal.cpp (the simulated MCU's second UART,
// mcu::host::Chip's console_* calls).
#pragma once
#include <stdint.h>

namespace mcu {
namespace console {

// 57600 baud as the stock CM-5 firmware's terminal (ROBOTIS's RoboPlus
// terminal and `screen /dev/ttyUSB0 57600` talk to it).
constexpr uint32_t kConsoleBaud = 57600;
constexpr uint32_t kCpuHz = 16000000;
// UBRR with U2X: f / (8 baud) - 1, rounded.
constexpr uint16_t kUbrr = static_cast<uint16_t>((kCpuHz + 4 * kConsoleBaud) / (8 * kConsoleBaud) - 1);
constexpr uint32_t kActualBaud = kCpuHz / (8ul * (kUbrr + 1));
// Error in tenths of a percent; 8N1 receivers tolerate about 2 %.
constexpr int32_t kBaudErrorPermille =
    static_cast<int32_t>(kActualBaud > kConsoleBaud ? kActualBaud - kConsoleBaud : kConsoleBaud - kActualBaud) *
    1000 / static_cast<int32_t>(kConsoleBaud);
static_assert(kBaudErrorPermille <= 10, "the console's baud rate error must stay within 1 %");

constexpr uint8_t kRxRingBytes = 32;  // 5.5 ms at 57600 baud: the reader drains it every few ms
constexpr uint8_t kTxRingBytes = 64;
static_assert((kRxRingBytes & (kRxRingBytes - 1)) == 0 && (kTxRingBytes & (kTxRingBytes - 1)) == 0,
              "ring sizes are powers of two (8-bit indices, masked)");

// Receiver and transmitter on, at kConsoleBaud.
void init();
// The next received byte, if there is one.
bool read(uint8_t& byte);
// Queues up to `length` bytes; returns how many fit.
uint8_t write(const uint8_t* data, uint8_t length);
// Bytes lost because the ring was full or the USART overran, and bytes
// with a framing error, since init (saturating).
uint8_t lost();

}  // namespace console
}  // namespace mcu
