// The servo bus under the OS (thesis 3.2.1: the CM5's USART0, half duplex
// at 1 Mbps through the buffer the direction pin turns): the byte link that
// dxl::Master's transport contract asks for, for threads.
//
// Received bytes come from the receive interrupt (receive_from_isr: the AVR's
// bottom half, os/avr/os_firmware.hpp; the host MCU's receive event) into a
// ring; a thread waiting for them blocks on an event the interrupt signals
// through os::signal_from_isr, so the wake-up is deferred to the kernel at
// the interrupt's exit. The interrupt follows the packet's frame (FF FF ID
// LEN, then LEN bytes) and signals once, at a status's last byte: a switch
// a byte (some 300 cycles with interrupts off, a byte every 160) would
// lose bytes at 1 Mbps, as the simavr run showed. The line is one resource: a transaction holds the
// bus mutex (bus/master.hpp takes it).
#pragma once
#include <stdint.h>
#include "os/event.hpp"
#include "os/mutex.hpp"

namespace bus {

constexpr uint8_t kRxRingBytes = 64;  // a status of a 60-byte READ, with room
constexpr uint8_t kBaudRegister = 1;  // 2 Mbps / (1 + 1) = 1 Mbps
constexpr uint16_t kByteUs = 10;      // 8N1 at 1 Mbps

struct LinkState {
  uint8_t tx[255];  // the packet on the wire (the UART sends from it)
  uint8_t rx[kRxRingBytes];
  volatile uint8_t rx_head;  // written by the interrupt
  uint8_t rx_tail;
  volatile uint8_t rx_waiting;  // a thread waits for a packet: signal it
  uint8_t frame_state;          // receive_from_isr's place in a packet: 0-4
  uint8_t frame_left;           // bytes of the packet still to come
  uint8_t rx_overruns;          // bytes lost to a full ring
  os::Event rx_event;
  os::Mutex mutex;  // the bus: one transaction at a time
  // The control cycle's next tick (bus::set_cycle): a status still awaited
  // then is overdue (transactions keep clear of the cycle by their healthy
  // duration, bus/master.cpp), so the wait gives up and the transaction
  // yields the line: no retry goes out until the next transaction.
  uint16_t cycle_tick;
  uint8_t cycle_set;
  uint8_t yielded;
};
LinkState& link();

// Starts the UART at 1 Mbps, receiver on.
void init_link();
// From the receive interrupt, interrupts off.
void receive_from_isr(uint8_t byte);

// dxl::Master's transport (mcu/dxl/master.hpp): send returns once the
// packet is on its way (the UART sends it from the link's own buffer; a
// following send waits for the line); receive blocks the thread up to
// timeout_us for the next byte.
struct Transport {
  void send(const uint8_t* bytes, uint8_t length);
  bool receive(uint8_t& byte, uint32_t timeout_us);
  void discard_input();
};

// Waits until the last packet's stop bit is out.
void wait_sent();

}  // namespace bus
