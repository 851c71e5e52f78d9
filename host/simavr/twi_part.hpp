// A TWI device on the real image's bus in simavr: simavr 1.6's TWI master
// (avr_twi.h) speaks in IRQ messages (START with the address, WRITE, READ,
// STOP, and the ACK the device answers at once, as simavr's i2c_eeprom
// part does); this part turns them into mcu::host::TwiSlave calls, so the
// host build's model of the device (host/vision/camera_registers.hpp)
// serves the chip too.
//
// A device that holds SCL low (TwiSlave::holds_clock_low) is modelled at
// TWCR: while it does, the part takes the firmware's writes of TWCR in
// place of simavr's TWI, so no step starts and TWINT never rises, as on a
// chip whose bus is held (docs/simavr.md).
//
// simavr 1.6's TWI, as found (docs/simavr.md): a write of 1 to TWINT does
// not clear it, and SLA+W's acknowledge reads as a data byte's status
// (0x28/0x30 for 0x18/0x20); the part corrects both at TWCR and TWSR, so
// the image's polled driver runs as on the chip. It times a byte as 9 us
// whatever TWBR says (the chip at 100 kHz: 90 us): the tests assert
// orders and values, not the transfer's duration.
#pragma once
#include <cstdint>
#include <vector>

#include "host/simavr/avr_chip.hpp"
#include "mcu/host/twi_slave.hpp"

struct avr_irq_t;

namespace host {
namespace simavr {

class TwiPart {
 public:
  // Throws std::invalid_argument when the chip has no TWI.
  TwiPart(AvrChip& chip, mcu::host::TwiSlave& slave);
  ~TwiPart();
  TwiPart(const TwiPart&) = delete;
  TwiPart& operator=(const TwiPart&) = delete;

  uint64_t messages() const { return messages_; }  // IRQ messages from the master
  // The chip's cycle (since its reset) at each message, in order.
  const std::vector<uint64_t>& message_cycles() const { return message_cycles_; }
  void clear_message_cycles() { message_cycles_.clear(); }

 private:
  static void on_output(avr_irq_t* irq, uint32_t value, void* param);
  static void write_twcr(avr_t* avr, uint16_t addr, uint8_t v, void* param);
  static uint8_t read_twsr(avr_t* avr, uint16_t addr, void* param);
  void answer(uint8_t msg, uint8_t addr, uint8_t data);
  AvrChip& chip_;
  mcu::host::TwiSlave& slave_;
  avr_irq_t* input_ = nullptr;
  avr_irq_t* output_ = nullptr;
  bool selected_ = false;
  bool write_address_sent_ = false;  // SLA+W went out in the step under way
  uint64_t messages_ = 0;
  std::vector<uint64_t> message_cycles_;
  void* saved_write_ = nullptr;  // simavr's TWCR handler
  void* saved_param_ = nullptr;
};

}  // namespace simavr
}  // namespace host
