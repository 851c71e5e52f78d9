#include "host/simavr/twi_part.hpp"

#include <avr_twi.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <stdexcept>

namespace host {
namespace simavr {
namespace {
constexpr uint16_t kTwcr = 0x56;  // ATmega8 data-space addresses of TWCR, TWSR
constexpr uint16_t kTwsr = 0x21;
constexpr uint8_t kTwint = 1 << 7;
// What simavr 1.6 reports after SLA+W, and what the chip does.
constexpr uint8_t kDataAcked = 0x28, kDataNotAcked = 0x30;
constexpr uint8_t kWriteAddressAcked = 0x18, kWriteAddressNotAcked = 0x20;
}  // namespace

TwiPart::TwiPart(AvrChip& chip, mcu::host::TwiSlave& slave) : chip_(chip), slave_(slave) {
  avr_t* avr = chip_.core();
  input_ = avr ? avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT) : nullptr;
  output_ = avr ? avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT) : nullptr;
  if (!input_ || !output_ || chip_.mcu_name() != "atmega8")
    throw std::invalid_argument("twi part: the chip has no ATmega8 TWI");
  avr_irq_register_notify(output_, &TwiPart::on_output, this);
  auto& slot = avr->io[AVR_DATA_TO_IO(kTwcr)].w;
  saved_write_ = reinterpret_cast<void*>(slot.c);
  saved_param_ = slot.param;
  slot.c = &TwiPart::write_twcr;
  slot.param = this;
  auto& status = avr->io[AVR_DATA_TO_IO(kTwsr)].r;
  if (status.c) throw std::invalid_argument("twi part: TWSR has a read handler already");
  status.c = &TwiPart::read_twsr;
  status.param = this;
}

TwiPart::~TwiPart() {
  avr_irq_unregister_notify(output_, &TwiPart::on_output, this);
  auto& slot = chip_.core()->io[AVR_DATA_TO_IO(kTwcr)].w;
  slot.c = reinterpret_cast<avr_io_write_t>(saved_write_);
  slot.param = saved_param_;
  auto& status = chip_.core()->io[AVR_DATA_TO_IO(kTwsr)].r;
  status.c = nullptr;
  status.param = nullptr;
}

void TwiPart::answer(uint8_t msg, uint8_t addr, uint8_t data) {
  avr_raise_irq(input_, avr_twi_irq_msg(msg, addr, data));
}

// simavr expects the device's ACK (or READ data) from within this call.
void TwiPart::on_output(avr_irq_t*, uint32_t value, void* param) {
  auto* self = static_cast<TwiPart*>(param);
  avr_twi_msg_irq_t m;
  m.u.v = value;
  uint8_t msg = m.u.twi.msg, addr = m.u.twi.addr;
  ++self->messages_;
  self->message_cycles_.push_back(self->chip_.core()->cycle);
  if (msg & TWI_COND_START) {
    self->write_address_sent_ = !(addr & 1);
    self->selected_ = self->slave_.start(addr);
    if (self->selected_) self->answer(TWI_COND_ACK, addr, 1);
  }
  if (self->selected_ && (msg & TWI_COND_WRITE)) {
    if (self->slave_.write(m.u.twi.data)) self->answer(TWI_COND_ACK, addr, 1);
  }
  if (self->selected_ && (msg & TWI_COND_READ)) {
    self->answer(TWI_COND_READ, addr, self->slave_.read((msg & TWI_COND_ACK) != 0));
  }
  if (msg & TWI_COND_STOP) {
    if (self->selected_) self->slave_.stop();
    self->selected_ = false;
  }
}

// A write of 1 to TWINT clears it (simavr 1.6 leaves it set, so a polled
// driver would read the last step's status as the next one's); the step's
// status sets it again when it is done.
void TwiPart::write_twcr(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  auto* self = static_cast<TwiPart*>(param);
  self->write_address_sent_ = false;
  if (self->slave_.holds_clock_low()) {
    // No step starts: the value is kept, TWINT cleared by the write of a 1 and never set again.
    avr->data[addr] = static_cast<uint8_t>(v & ~kTwint);
    return;
  }
  reinterpret_cast<avr_io_write_t>(self->saved_write_)(avr, static_cast<avr_io_addr_t>(addr), v, self->saved_param_);
  if (v & kTwint) avr->data[addr] = static_cast<uint8_t>(avr->data[addr] & ~kTwint);
}

// simavr 1.6 reports SLA+W's acknowledge as a data byte's (0x28, 0x30):
// the chip's 0x18 and 0x20 in their place.
uint8_t TwiPart::read_twsr(avr_t* avr, uint16_t addr, void* param) {
  auto* self = static_cast<TwiPart*>(param);
  uint8_t v = avr->data[addr];
  if (self->write_address_sent_ && (v & 0xF8) == kDataAcked) return static_cast<uint8_t>((v & 0x07) | kWriteAddressAcked);
  if (self->write_address_sent_ && (v & 0xF8) == kDataNotAcked)
    return static_cast<uint8_t>((v & 0x07) | kWriteAddressNotAcked);
  return v;
}

}  // namespace simavr
}  // namespace host
