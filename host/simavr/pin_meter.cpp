#include "host/simavr/pin_meter.hpp"

#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <algorithm>
#include <stdexcept>

namespace host {
namespace simavr {

PinMeter::PinMeter(AvrChip& chip, char port, uint8_t bit) : chip_(chip) {
  irq_ = avr_io_getirq(chip_.core(), AVR_IOCTL_IOPORT_GETIRQ(port), bit);
  if (!irq_) throw std::invalid_argument(std::string("pin meter: no pin P") + port + std::to_string(bit));
  avr_irq_register_notify(irq_, &PinMeter::notify, this);
}

PinMeter::~PinMeter() { avr_irq_unregister_notify(irq_, &PinMeter::notify, this); }

void PinMeter::notify(avr_irq_t*, uint32_t value, void* param) {
  auto* self = static_cast<PinMeter*>(param);
  bool level = value != 0;
  if (level == self->level_) return;  // the pin starts low (reset): only changes
  self->level_ = level;
  self->edges_.push_back({level, self->chip_.core()->cycle});
  if (self->on_edge) self->on_edge(self->edges_.back());
}

uint64_t PinMeter::high_cycles(uint64_t from, uint64_t to) const {
  uint64_t high = 0;
  for (size_t i = 0; i < edges_.size(); ++i) {
    if (!edges_[i].level) continue;
    uint64_t start = std::max(edges_[i].cycle, from);
    uint64_t end = std::min(i + 1 < edges_.size() ? edges_[i + 1].cycle : to, to);
    if (end > start) high += end - start;
  }
  return high;
}

}  // namespace simavr
}  // namespace host
