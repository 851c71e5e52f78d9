// An output pin's edges at the exact cycle the AVR wrote them (simavr's pin
// IRQ), for timing firmware from outside: PinMeter busy(chip, 'B', 2).
// probe.hpp's pin_edges polls instead and sees an edge within a step.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"

struct avr_irq_t;

namespace host {
namespace simavr {

class PinMeter {
 public:
  PinMeter(AvrChip& chip, char port, uint8_t bit);
  ~PinMeter();
  PinMeter(const PinMeter&) = delete;
  PinMeter& operator=(const PinMeter&) = delete;
  // Every change of level since the meter was made (the pin low before), in order.
  const std::vector<PinEdge>& edges() const { return edges_; }
  // Called at each edge, with the AVR stopped on that cycle (a test reads
  // RAM there, before the firmware goes on).
  std::function<void(const PinEdge&)> on_edge;
  // Cycles the pin was high within [from, to).
  uint64_t high_cycles(uint64_t from, uint64_t to) const;

 private:
  static void notify(avr_irq_t* irq, uint32_t value, void* param);
  AvrChip& chip_;
  avr_irq_t* irq_;
  bool level_ = false;
  std::vector<PinEdge> edges_;
};

}  // namespace simavr
}  // namespace host
