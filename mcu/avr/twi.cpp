// The TWI master on the ATmega8's TWI hardware (datasheet "Two-wire Serial
// Interface"), polled: each step writes TWCR and waits for TWINT with a
// bounded count, so a stuck bus times out. SCL = F_CPU / (16 + 2 TWBR 4^TWPS).
#include <avr/io.h>
#include "../hal/twi.hpp"

namespace mcu {
namespace twi {
namespace {

constexpr uint32_t kSclHz = 100000;  // SCCB's rate (the OV6620 takes up to 400 kHz)
constexpr uint8_t kTwbr = static_cast<uint8_t>((F_CPU / kSclHz - 16) / 2);
static_assert(F_CPU / (16 + 2 * static_cast<uint32_t>(kTwbr)) == kSclHz, "SCL is exactly 100 kHz");

// TWSR's status codes (prescaler bits masked).
constexpr uint8_t kStarted = 0x08;
constexpr uint8_t kWriteAddressAcked = 0x18;
constexpr uint8_t kDataAcked = 0x28;
constexpr uint8_t kReadAddressAcked = 0x40;
constexpr uint8_t kNoStatus = 0;  // the step did not complete in time
// Turns of the wait loop (8 cycles each: in, sbrs, rjmp, sbiw, brne):
// 1.15 ms at 16 MHz, where a byte takes 90 us at 100 kHz. A bus error
// (status 0x00) ends a step as a timeout does.
constexpr uint16_t kWaitTurns = 2300;

// Starts a step (TWINT cleared, with `bits`) and waits for it: TWSR's status, or kNoStatus.
uint8_t step(uint8_t bits) {
  TWCR = static_cast<uint8_t>(bits | (1 << TWINT) | (1 << TWEN));
  for (uint16_t n = kWaitTurns; n != 0; --n)
    if (TWCR & (1 << TWINT)) return TWSR;  // TWPS = 0: the prescaler bits read 0
  return kNoStatus;
}

// One transfer: `address_byte` is the address with the read bit.
Result transfer(uint8_t address_byte, uint8_t* data, uint8_t count) {
  bool reading = address_byte & 1;
  uint8_t status = step(1 << TWSTA);
  if (status == kStarted) {
    TWDR = address_byte;
    status = step(0);
    if (status == (reading ? kReadAddressAcked : kWriteAddressAcked)) {
      for (; count != 0; --count, ++data) {
        if (reading) {
          status = step(static_cast<uint8_t>((count > 1) << TWEA));  // the last byte is not acknowledged
          if (status == kNoStatus) break;
          *data = TWDR;
        } else {
          TWDR = *data;
          if ((status = step(0)) != kDataAcked) break;
        }
      }
    }
  }
  if (status == kNoStatus) {
    TWCR = 0;  // the TWI lets go of the pins and forgets the transfer
    return kTimeout;
  }
  TWCR = (1 << TWINT) | (1 << TWSTO) | (1 << TWEN);  // STOP (TWSTO clears itself)
  return count == 0 ? kOk : kNoAcknowledge;
}

}  // namespace

void init() { TWBR = kTwbr; }  // TWPS stays at its reset value 0: prescaler 1

Result write(uint8_t device, const uint8_t* data, uint8_t count) {
  return transfer(static_cast<uint8_t>(device << 1), const_cast<uint8_t*>(data), count);
}

Result read(uint8_t device, uint8_t* data, uint8_t count) {
  return transfer(static_cast<uint8_t>(device << 1 | 1), data, count);
}

}  // namespace twi
}  // namespace mcu
