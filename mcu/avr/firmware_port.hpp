// MCU_FIRMWARE on the AVR: the reset entry and the UART receive path.
//
// At 1 Mbps a byte arrives every 160 cycles and the USART holds two, while
// parsing a byte and executing a packet's instruction take longer than
// that. So the receive interrupt is split:
//  - the top half (naked, about 25 cycles, in mcu/avr/uart.cpp: it also
//    starts an armed transmission, mcu::uart::transmit_on_byte) queues the
//    byte in a ring and, unless the bottom half is already running, jumps
//    into it;
//  - the bottom half, an interrupt handler of its own on a vector the chip
//    never raises (SPM ready; SPMIE stays 0), enables interrupts and hands
//    the queued bytes to App::on_uart_receive in order, waiting briefly for
//    the next one before it returns. The top half keeps queueing meanwhile,
//    and the transmit interrupts keep sending. With a tick pending it does
//    not wait: the main loop's control step runs between the bytes of a
//    long packet instead of after it (a 74-byte SYNC_WRITE lasts 740 us,
//    a tick and a half) - unless the packet is one this device answers
//    (uart::keep_burst): leaving and coming back would cost its armed
//    answer the checksum it waits for. A skip of another device's packet
//    (uart::skip: those bytes stay in the top half, the ones queued
//    already it drops) sets cut_burst until its last byte, so with a
//    tick pending (always, on the vision module, which takes none) the
//    bottom half leaves at once instead of waiting for them. With the
//    parser between packets (MCU_UART_SKIP: App::on_uart_idle) it leaves
//    at once too, and the top half finds the next header itself
//    (uart::hunt): another device's packet never enters the bottom half.
#pragma once
#include <avr/interrupt.h>
#include <stdint.h>
#include "../hal/system.hpp"
#include "chip.hpp"

// Armed answers (mcu::uart::transmit_on_byte, transmit_on_two: the top half
// starts them on their trigger byte). An image whose slave answers only once
// a packet is in (Table::kArmedAnswers false: the vision module) builds
// without them, -DMCU_UART_ARMED=0: neither function, no trigger compare in
// the top half, no lapse in the tick.
#ifndef MCU_UART_ARMED
#define MCU_UART_ARMED 1
#endif
// Skipping the rest of another device's packet in the top half
// (mcu::uart::skip, for a slave whose table sets kSkipForeign): an image
// that takes it builds with -DMCU_UART_SKIP=1 (the vision module).
#ifndef MCU_UART_SKIP
#define MCU_UART_SKIP 0
#endif

extern "C" {
// The ring the receive interrupt fills (mcu/avr/uart.cpp): 320 us of bytes
// at 1 Mbps. An image whose packets are short and that has no RAM to spare
// sets a smaller power of two with -DMCU_RX_RING_SIZE (the vision module: 8,
// as its parser runs a little behind back-to-back bytes: docs/vision_fw.md).
#ifndef MCU_RX_RING_SIZE
#define MCU_RX_RING_SIZE 32
#endif
constexpr uint8_t kMcuRxRingSize = MCU_RX_RING_SIZE;
static_assert((kMcuRxRingSize & (kMcuRxRingSize - 1)) == 0 && kMcuRxRingSize >= 4, "the ring's index is masked");
extern volatile uint8_t mcu_rx_ring[kMcuRxRingSize];
extern volatile uint8_t mcu_rx_head;
extern volatile uint8_t mcu_rx_tail;
extern volatile uint8_t mcu_rx_bottom_running;
// Non-zero while a transmit_on_byte() is armed: the ticks it has left (the
// tick interrupt counts it down, mcu/avr/clock.cpp).
// transmit_on_two() arms with kArmFirstOfTwo set until its first byte.
extern volatile uint8_t mcu_tx_arm_ticks;
constexpr uint8_t kArmFirstOfTwo = 0x80;
// Ticks the main loop has not taken yet (mcu/avr/clock.cpp).
extern volatile uint8_t mcu_tick_pending;
// Set while another device's packet is skipped (uart::skip, uart::keep_burst):
// the bottom half then gives way to a pending tick between bytes.
extern volatile uint8_t mcu_rx_cut_burst;
#if MCU_UART_SKIP
// Bytes the top half still drops (uart::skip), and the ticks before the
// skip lapses (the tick interrupt counts them down, mcu/avr/clock.cpp).
extern volatile uint8_t mcu_rx_skip;
extern volatile uint8_t mcu_rx_skip_ticks;
// The top half's state of the headers it follows (uart::hunt, skip_blocks).
extern volatile uint8_t mcu_rx_hunt;
#endif
}

// An image with MCU_UART_SKIP: when the bottom half finds the ring empty,
// App::on_uart_idle() (interrupts off) may hand the headers to the top half
// (uart::hunt: the parser between packets) and returns true, and the
// bottom half leaves at once; else it waits for the next byte as before.
#if MCU_UART_SKIP
#define MCU_RX_IDLE(App) App::on_uart_idle()
#else
#define MCU_RX_IDLE(App) false
#endif

// With interrupts on, waits about 22 us (40 turns of 9 cycles) for the next
// byte of a burst: at 1 Mbps it comes within 10 us, and leaving the bottom
// half and coming back would cost it some 150 cycles of epilogue and
// prologue, so late that the armed answer (uart::transmit_on_byte) misses
// its checksum. True when it came; returns with interrupts off.
inline bool mcu_rx_wait(uint8_t tail) {
  sei();
  for (uint8_t turns = 40; turns != 0 && tail == mcu_rx_head; --turns) asm volatile("");
  cli();
  return tail != mcu_rx_head;
}

#define MCU_STR2(x) #x
#define MCU_STR(x) MCU_STR2(x)

#define MCU_FIRMWARE(name, App)                                                       \
  ISR(MCU_UART_BOTTOM_VECTOR) {                                                       \
    mcu_rx_bottom_running = 1;                                                        \
    for (;;) {                                                                        \
      uint8_t tail = mcu_rx_tail;                                                     \
      if (tail == mcu_rx_head &&                                                      \
          (MCU_RX_IDLE(App) || (mcu_tick_pending && mcu_rx_cut_burst) || !mcu_rx_wait(tail))) \
        break;                                                                        \
      uint8_t byte = mcu_rx_ring[tail];                                               \
      mcu_rx_tail = static_cast<uint8_t>((tail + 1) & (kMcuRxRingSize - 1));          \
      sei();                                                                          \
      App::on_uart_receive(byte);                                                     \
      cli();                                                                          \
    }                                                                                 \
    mcu_rx_bottom_running = 0;                                                        \
  }                                                                                   \
  int main() {                                                                        \
    App::init();                                                                      \
    sei();                                                                            \
    for (;;) {                                                                        \
      App::poll();                                                                    \
      ::mcu::idle();                                                                  \
    }                                                                                 \
  }
