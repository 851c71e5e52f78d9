// A device on a simulated MCU's TWI bus (mcu/hal/twi.hpp), byte by byte as
// the wire has it: the host backend drives it from whole transfers
// (Mcu::attach_twi), simavr's TWI through host/simavr/twi_part.hpp, so one
// model (a camera's register file, host/vision/camera_registers.hpp)
// serves both.
#pragma once
#include <cstdint>

namespace mcu {
namespace host {

class TwiSlave {
 public:
  virtual ~TwiSlave() = default;
  // A START with the address byte (7-bit address << 1 | read): true when
  // this device acknowledges it.
  virtual bool start(uint8_t address_byte) = 0;
  // A byte written after an acknowledged write address: true when acknowledged.
  virtual bool write(uint8_t byte) = 0;
  // A byte read after an acknowledged read address; `ack` is the master's.
  virtual uint8_t read(bool ack) = 0;
  virtual void stop() = 0;
  // While true the device holds SCL low: no step of a transfer completes.
  virtual bool holds_clock_low() const { return false; }
};

// A whole transfer on `slave` (nullptr: nobody on the bus) as the host
// backend makes it; mcu::twi's Result values (0 done, 1 no acknowledge, 2
// timeout).
inline uint8_t twi_transfer(TwiSlave* slave, uint8_t address_byte, uint8_t* data, uint8_t count) {
  if (slave == nullptr) return 1;
  if (slave->holds_clock_low()) return 2;
  uint8_t result = 0;
  if (!slave->start(address_byte)) {
    result = 1;
  } else {
    for (uint8_t i = 0; i < count; ++i) {
      if (address_byte & 1) {
        data[i] = slave->read(i + 1 < count);
      } else if (!slave->write(data[i])) {
        result = 1;
        break;
      }
    }
  }
  slave->stop();
  return result;
}

}  // namespace host
}  // namespace mcu
