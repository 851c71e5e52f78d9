// The UART contract: one half-duplex Dynamixel line.
//
// The line is shared by every module on the bus, so the transmitter drives it
// only while sending: the backend raises the board's direction pin and turns
// the receiver off for the length of a transmission, so the module never
// hears its own echo, and hands the line back after the last stop bit.
// Frame format is 8N1; the baud rate comes from the Dynamixel baud register.
#pragma once
#include <stdint.h>
#include "clock.hpp"

namespace mcu {
namespace uart {

// Baud rate of Dynamixel baud register value n: 2 Mbps / (n + 1).
constexpr uint32_t baud_of_register(uint8_t n) { return 2000000UL / (n + 1UL); }

// Starts listening at the rate of baud register `baud_register`.
void init(uint8_t baud_register);

// Changes the rate; takes effect at once, so call it when !busy().
void set_baud(uint8_t baud_register);

// Sends `length` bytes from `data`, the first start bit `delay_2us` x 2 us
// from now (the Dynamixel return delay). Only the first `ready` bytes are
// final yet: the rest go out as transmit_ready() announces them, so an
// answer can start before it is built (the line idles if it catches up).
// Sent bytes must stay unchanged until busy() is false. Ignored while busy().
// An AVR image built without armed answers (MCU_UART_ARMED 0) sends every
// transmission whole: `ready` must be `length`, and transmit_ready() is not
// there.
void transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us, uint8_t ready);
inline void transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us) {
  transmit(data, length, delay_2us, length);
}
// The first `ready` bytes of the running transmission are final.
void transmit_ready(uint8_t ready);
// The same for a running or armed one that is `length` bytes long from now
// on: an answer armed before its length was known (transmit_on_two) gets it
// here. Only bytes not yet final may come or go; `ready` <= `length`.
void transmit_ready(uint8_t ready, uint8_t length);

// Arms a transmission for the next received byte (the first after those
// on_uart_receive has been given): if it equals `trigger`, the backend starts
// sending at once, in the receive interrupt before on_uart_receive sees that
// byte, as transmit(data, length, 0, ready) would; busy() is then true. Any
// other byte, transmit(), or kArmLifetimeTicks without a byte disarms it.
// So an answer whose last instruction byte is known in advance (its checksum)
// leaves within microseconds of it. The first `ready` (>= 1) bytes must be
// final now. When the next byte has already arrived (the backend queued it
// while on_uart_receive ran), it is compared at once. Returns false, arming
// nothing, while busy(), when length is 0, or when that byte did not match.
bool transmit_on_byte(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t trigger);
// As transmit_on_byte(), armed one byte earlier: with the Protocol 1.0
// checksum property (a packet's bytes after FF FF, its checksum included,
// add up to 0xFF), the next byte sets the trigger to what completes `sum`
// and it, 0xFF - sum - byte, is the byte after. So an answer armed with a
// packet's last parameter still to come leaves within microseconds of the
// checksum even when the slave takes longer than a byte time to arm; its
// length can follow through transmit_ready(ready, length). Bytes already
// queued count at once. Returns false, arming nothing, while busy(), when
// length is 0, or when the queued checksum did not match.
bool transmit_on_two(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t sum);
// Clock ticks (mcu/hal/clock.hpp) an armed transmission waits for its byte:
// 50 ms (100 at 2 kHz), less than the Dynamixel parser's 100 ms inter-byte timeout,
// so a trigger byte that comes after the parser gave the packet up never
// starts an answer.
constexpr uint8_t kArmLifetimeTicks = static_cast<uint8_t>(clock::ticks_of_ms(50));

// True from transmit() until the line has been handed back.
bool busy();

// The bytes now coming may be a packet this device answers (the slave says
// so, byte by byte up to the instruction): the receive path then handles
// them in one burst even while a tick waits, so the answer is armed before
// its checksum comes (transmit_on_byte). Packets for others give way to a
// pending tick between bytes. A hint: backends without the choice ignore it.
void keep_burst(bool on);

// Drops the next `count` received bytes (those on_uart_receive has not
// been given yet, queued or to come: a packet for another device) without
// handing them to on_uart_receive; bytes with a framing error count. It
// lapses after kSkipLifetimeTicks (4-8 ms at 250 Hz, 4-4.5 ms at 2 kHz)
// even when fewer came, and
// take_overrun() ends it (the count is wrong then), so a corrupt length
// never hides what follows for long. A call replaces the last one.
void skip(uint8_t count);
constexpr uint8_t kSkipLifetimeTicks = static_cast<uint8_t>(clock::ticks_of_ms(4) + 1);
// A SYNC_WRITE's blocks for other devices: as skip(count) (a block's
// `count` data bytes, after its ID), then, while `left` bytes of the
// packet's parameters remain after them, each next block's ID decides:
// another device's block is dropped whole (its ID and `count` data bytes),
// an ID equal to `own_id` (this device's block), a block longer than what
// is left, and the checksum (nothing left) are handed on. It lapses as
// skip() does. A backend may drop the first block only (the host's).
void skip_blocks(uint8_t count, uint8_t left, uint8_t own_id);
// Once a skip is over (the next byte handed on): the sum (mod 256) of the
// bytes it dropped, so that a parser that skipped part of a packet it keeps
// still checks its checksum; and of skip_blocks(), the parameters left, the
// byte handed on among them (0: it is the checksum).
uint8_t skipped_sum();
uint8_t skipped_left();

// The receive path is between packets (nothing queued, the parser waiting
// for a header): until a packet for `own_id` or broadcast begins, the
// receive interrupt finds the headers itself (FF FF ID, FF FF FF as the
// parser takes it) and skips others' packets whole (their LEN, as skip()
// would: it lapses as skip() does), handing on_uart_receive nothing of
// them; a packet of this device's or broadcast reaches on_uart_receive
// from its ID on (the caller's parser waits for an ID: FF FF has come),
// and so does every byte until the next hunt(). A backend whose bytes
// cost no time ignores it (the host's: its parser sees every header).
// take_overrun() ends it (the parser starts anew on the next byte).
void hunt(uint8_t own_id);

// True when the receiver lost bytes since the last call: it held two, a
// third came and none was read in time (the USART's data overrun), because
// the firmware kept interrupts off (the vision module while it reads a
// camera line). The bytes it still holds are dropped, being the ones before
// the gap: the caller drops the packet they belonged to (dxl::Slave::resync).
// Call with interrupts off, before the receive interrupt reads the next byte.
// The host's receiver never overruns.
bool take_overrun();

}  // namespace uart
}  // namespace mcu

// Received bytes reach the firmware in interrupt context through the
// on_uart_receive entry point it binds with MCU_FIRMWARE (mcu/hal/firmware.hpp).
// Bytes with a framing error are dropped by the backend.
