// A polled TWI (I2C) master, one whole transfer a call: START, the
// address, the bytes, STOP. For a camera's SCCB register port (vision_fw,
// docs/vision_fw.md "Camera registers"); about 100 kHz on the chip.
//
// Nothing waits forever: each step has a timeout (about 1 ms on the chip),
// so a missing device (no acknowledge) or one that holds SCL low (the bus
// stuck) gives an error and the caller goes on. A transfer takes about
// 0.1 ms a byte on the chip with interrupts on (the hardware clocks the
// bits; an interrupt only delays the polling), and no RAM beyond the
// call's stack. On the host the bytes go to the simulated MCU's attached
// device (mcu/host/twi_slave.hpp) at once.
#pragma once
#include <stdint.h>

namespace mcu {
namespace twi {

enum Result : uint8_t {
  kOk = 0,
  kNoAcknowledge = 1,  // the address or a written byte was not acknowledged (no device)
  kTimeout = 2,        // a step never completed: the bus is held (SCL low)
};

void init();  // the bit rate; the pins go to the TWI when a transfer starts

// `device` is the 7-bit address (the OV6620's 0x60: 0xC0 to write, 0xC1 to read).
Result write(uint8_t device, const uint8_t* data, uint8_t count);
// Acknowledges every byte but the last, as a master reader does.
Result read(uint8_t device, uint8_t* data, uint8_t count);

}  // namespace twi
}  // namespace mcu
