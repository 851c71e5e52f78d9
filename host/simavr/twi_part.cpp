#include "host/simavr/twi_part.hpp"

#include <avr_twi.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <stdexcept>

namespace host {
namespace simavr {
namespace {
constexpr uint16_t kTwcr = 0x56;  // ATmega8 data-space address of TWCR
constexpr uint8_t kTwint = 1 << 7;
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
}

TwiPart::~TwiPart() {
  avr_irq_unregister_notify(output_, &TwiPart::on_output, this);
  auto& slot = chip_.core()->io[AVR_DATA_TO_IO(kTwcr)].w;
  slot.c = reinterpret_cast<avr_io_write_t>(saved_write_);
  slot.param = saved_param_;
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
  if (msg & TWI_COND_START) {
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

void TwiPart::write_twcr(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  auto* self = static_cast<TwiPart*>(param);
  if (self->slave_.holds_clock_low()) {
    // No step starts: the value is kept, TWINT cleared by the write of a 1 and never set again.
    avr->data[addr] = static_cast<uint8_t>(v & ~kTwint);
    return;
  }
  reinterpret_cast<avr_io_write_t>(self->saved_write_)(avr, static_cast<avr_io_addr_t>(addr), v, self->saved_param_);
}

}  // namespace simavr
}  // namespace host
