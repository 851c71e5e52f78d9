// A simulated MCU running a firmware, as the models and the bus see it.
//
// Two implementations: mcu::host::Mcu runs the firmware compiled for the PC
// (the host backend of the HAL); host/simavr's AvrChip runs the real AVR
// image in simavr. Models of motors and sensors only use this interface, so
// a robot runs on either backend.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include "serial.hpp"

namespace mcu {
namespace host {

struct PwmOutput {
  bool driven = false;  // false: the half-bridge is released (both switches off)
  double duty = 0.0;    // fraction of each period the output is high, 0..1
};

class Chip {
 public:
  virtual ~Chip() = default;
  virtual const std::string& name() const = 0;
  virtual void attach(SerialLine& line) = 0;
  // Cold start: RAM cleared, EEPROM kept.
  virtual void power_on() = 0;
  virtual void power_off() = 0;
  virtual bool powered() const = 0;

  // The 10-bit reading an analog pin would convert to now (ref = AVcc).
  virtual void set_analog(uint8_t channel, uint16_t value) = 0;
  // A writer of the analog inputs that defers its writes (a ServoModel
  // between physics steps) registers `refresh`; the chip calls it before it
  // samples an input or another write lands, so every reading is the one an
  // eager writer would have left. Returns false when the chip has no such
  // hook or one is registered already: the writer then writes at once.
  // clear_analog_refresh(context) removes that writer's hook; `alive` (set
  // on success) turns false when the chip is destroyed, so a writer that
  // outlives it does not touch it.
  using AnalogRefresh = void (*)(void* context);
  virtual bool set_analog_refresh(AnalogRefresh /*refresh*/, void* /*context*/,
                                  std::shared_ptr<const bool>& /*alive*/) {
    return false;
  }
  virtual void clear_analog_refresh(void* /*context*/) {}
  // A model that keeps what it computes from the PWM between steps (a
  // ServoModel on a Bench) registers `watch`: the chip calls it before
  // either PWM output may change (the firmware writes a channel, a reset, a
  // power cut), and the model reads pwm() again at its next step. Returns
  // false when the chip has no such hook or one is registered already: the
  // model then reads the PWM every step.
  using PwmWatch = void (*)(void* context);
  virtual bool set_pwm_watch(PwmWatch /*watch*/, void* /*context*/) { return false; }
  virtual void clear_pwm_watch(void* /*context*/) {}
  virtual PwmOutput pwm(uint8_t channel) const = 0;
  // What an input pin sees from outside (a button, a sensor's logic output):
  // port 'A'..'G', bit 0..7. Kept across resets.
  virtual void set_input_pin(char port, uint8_t bit, bool level) = 0;
  // Output level of a port pin: port 'A'..'G', bit 0..7.
  virtual bool pin(char port, uint8_t bit) const = 0;

  virtual uint8_t eeprom(uint16_t address) const = 0;
  // Writes an EEPROM image while the chip is off, as avrdude -U eeprom:w:
  // would. Returns false when the image does not fit.
  virtual bool load_eeprom(const std::vector<uint8_t>& image) = 0;
  virtual uint32_t watchdog_resets() const = 0;

  // The second UART (the ATmega128's USART1: the CM5's PC port) as a PC's
  // serial adapter sees it, for the firmware's console (mcu/hal/console.hpp).
  // console_type(byte) puts a byte on the chip's receive line: it starts now,
  // or when the bytes typed before it are through, at the console's rate,
  // and reaches the receiver at its stop bit. console_output() is every byte
  // the chip has sent since power-on, in order, each at its stop bit. A chip
  // without the port returns false and an empty string.
  virtual bool console_type(uint8_t /*byte*/) { return false; }
  virtual const std::string& console_output() const {
    static const std::string none;
    return none;
  }
};

}  // namespace host
}  // namespace mcu
