// The HAL on the host: every call goes to the peripherals of the MCU whose
// event is running.
#include "../hal/adc.hpp"
#include "../hal/clock.hpp"
#include "../hal/console.hpp"
#include "../hal/eeprom.hpp"
#include "../hal/pwm.hpp"
#include "../hal/self_program.hpp"
#include "../hal/system.hpp"
#include "../hal/twi.hpp"
#include "../hal/uart.hpp"
#include "../hal/watchdog.hpp"
#include "mcu.hpp"

using mcu::host::Mcu;

namespace mcu {

void idle() {}  // the simulator runs the main loop once after each interrupt
void wake() { Mcu::current().wake(); }

namespace uart {
void init(uint8_t baud_register) {
  Mcu::current().uart_init(baud_register);
}
void set_baud(uint8_t baud_register) { Mcu::current().uart_set_baud(baud_register); }
void transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us, uint8_t ready) {
  Mcu::current().uart_transmit(data, length, delay_2us, ready);
}
bool transmit_on_byte(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t trigger) {
  return Mcu::current().uart_transmit_on_byte(data, length, ready, trigger);
}
bool transmit_on_two(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t sum) {
  return Mcu::current().uart_transmit_on_two(data, length, ready, sum);
}
void transmit_ready(uint8_t ready) { Mcu::current().uart_transmit_ready(ready); }
void transmit_ready(uint8_t ready, uint8_t length) { Mcu::current().uart_transmit_ready(ready, length); }
bool busy() { return Mcu::current().uart_busy(); }
void keep_burst(bool) {}  // the host's bytes cost no time
void skip(uint8_t count) {
  Mcu::current().uart_skip(count, static_cast<mcu::host::Time>(kSkipLifetimeTicks - 1) * Mcu::kTickPeriod);
}
void skip_blocks(uint8_t count, uint8_t left, uint8_t) {
  skip(count);  // the first block only
  Mcu::current().uart_set_skipped_left(left);
}
uint8_t skipped_sum() { return Mcu::current().uart_skipped_sum(); }
uint8_t skipped_left() { return Mcu::current().uart_skipped_left(); }
void hunt(uint8_t) {}  // the host's bytes cost no time: the parser finds every header
bool take_overrun() { return false; }  // its receive interrupt is never held off
}  // namespace uart

namespace console {
void init() { Mcu::current().console_init(); }
bool read(uint8_t& byte) { return Mcu::current().console_read(byte); }
uint8_t write(const uint8_t* data, uint8_t length) { return Mcu::current().console_write(data, length); }
uint8_t lost() { return Mcu::current().console_lost(); }
}  // namespace console

namespace clock {
void init() { Mcu::current().clock_start(); }
uint16_t ticks() { return Mcu::current().ticks(); }
uint8_t take_ticks() { return Mcu::current().take_ticks(); }
}  // namespace clock

namespace pwm {
void init() {
  release(kA);
  release(kB);
}
void set(Channel channel, uint16_t duty) {
  Mcu::Pwm& p = Mcu::current().pwm_channel(channel);
  p.driven = true;
  p.duty = duty > kTop ? kTop : duty;
}
void release(Channel channel) {
  Mcu::Pwm& p = Mcu::current().pwm_channel(channel);
  p.driven = false;
  p.duty = 0;
}
}  // namespace pwm

namespace adc {
void init() {}
void start(uint8_t channel) {
  if (!busy()) Mcu::current().adc_start(channel);
}
bool busy() { return Mcu::current().adc().busy; }
uint16_t result() { return Mcu::current().adc().result; }
}  // namespace adc

namespace self_program {
const uint8_t* block(const uint8_t* object, uint16_t size) {
  Mcu* mcu = Mcu::current_or_null();
  return mcu ? mcu->flash_block(object, size) : object;
}
void fill(const uint8_t* address, uint16_t word) { Mcu::current().flash_fill(address, word); }
bool program(const uint8_t* address) { return Mcu::current().flash_program(address); }
uint16_t block_checksum() {
  uint16_t crc = kChecksumInit;
  for (uint8_t byte : Mcu::current().flash_block()) crc = checksum_update(crc, byte);
  return crc;
}
}  // namespace self_program

namespace port {
uint8_t eeprom_read(uint16_t address) { return Mcu::current().eeprom(address); }
}  // namespace port

namespace eeprom {
uint16_t size() { return Mcu::current().eeprom_size(); }
bool busy() { return Mcu::current().eeprom_busy(); }
void write(uint16_t address, uint8_t value) { Mcu::current().eeprom_write(address, value); }
}  // namespace eeprom

namespace twi {
void init() {}
Result write(uint8_t device, const uint8_t* data, uint8_t count) {
  return static_cast<Result>(
      Mcu::current().twi_transfer(static_cast<uint8_t>(device << 1), const_cast<uint8_t*>(data), count));
}
Result read(uint8_t device, uint8_t* data, uint8_t count) {
  return static_cast<Result>(Mcu::current().twi_transfer(static_cast<uint8_t>(device << 1 | 1), data, count));
}
}  // namespace twi

namespace watchdog {
void enable() { Mcu::current().watchdog_enable(); }
void kick() { Mcu::current().watchdog_kick(); }
bool caused_last_reset() { return Mcu::current().watchdog_caused_reset(); }
}  // namespace watchdog

}  // namespace mcu
