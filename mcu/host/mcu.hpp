// The host backend's simulated MCU: the peripherals behind the HAL, on the
// Scheduler's clock, running one firmware compiled for the PC.
#pragma once
#include <array>
#include <deque>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include "chip.hpp"
#include "firmware_port.hpp"
#include "gpio_port.hpp"
#include "port.hpp"
#include "scheduler.hpp"
#include "twi_slave.hpp"

namespace mcu {
namespace host {

class Mcu final : public Chip, public SerialEndpoint {
 public:
  static constexpr Time kTickPeriod = 500 * kUs;       // mcu::clock::kTickHz
  static constexpr Time kEepromWriteTime = 8500 * kUs;  // ATmega8 datasheet
  static constexpr Time kWatchdogTimeout = 65 * kMs;

  // `tick_phase` offsets this MCU's timer so a bus of them does not tick in step.
  Mcu(Scheduler& scheduler, const Firmware& firmware, std::string name,
      uint16_t eeprom_size = 512, Time tick_phase = 0);
  ~Mcu() override;
  Mcu(const Mcu&) = delete;
  Mcu& operator=(const Mcu&) = delete;

  // Chip
  const std::string& name() const override { return name_; }
  void attach(SerialLine& line) override;
  void power_on() override;
  void power_off() override;
  bool powered() const override { return powered_; }
  void set_analog(uint8_t channel, uint16_t value) override;
  bool set_analog_refresh(AnalogRefresh refresh, void* context, std::shared_ptr<const bool>& alive) override;
  void clear_analog_refresh(void* context) override;
  bool set_pwm_watch(PwmWatch watch, void* context) override;
  void clear_pwm_watch(void* context) override;
  PwmOutput pwm(uint8_t channel) const override;
  bool pin(char port, uint8_t bit) const override;
  uint8_t eeprom(uint16_t address) const override;
  bool load_eeprom(const std::vector<uint8_t>& image) override;
  uint32_t watchdog_resets() const override { return watchdog_resets_; }
  bool console_type(uint8_t byte) override;
  const std::string& console_output() const override { return console_.output; }

  // SerialEndpoint
  void frame_received(uint8_t byte, bool ok) override;
  void frame_done(uint32_t epoch) override;
  // frame_received(byte, true), inline for the bus's loop over its receivers.
  void receive_frame(uint8_t byte) {
    if (rx_skip_ != 0 && skip_frame(byte)) return;
    start_armed(byte);
    if (!powered_) return;
    Entered entered(this);
    uint32_t epoch = epoch_;
    on_uart_receive_(byte);
    if (woken_ && epoch == epoch_ && powered_) {
      woken_ = false;
      firmware_.poll();
    }
  }
  Time receive_bit_time() const override { return bit_time_; }
  bool receiving() const override { return powered_ && rx_enabled_; }

  void set_input_pin(char port, uint8_t bit, bool level) override;
  Scheduler& scheduler() { return scheduler_; }
  uint64_t frames_dropped() const { return frames_dropped_; }

  // The MCU whose event is running; firmware code reaches its peripherals
  // through this. Aborts with a message outside of one.
  static Mcu& current() {
    if (current_ == nullptr) outside_of_an_event();
    return *current_;
  }

  // --- the peripherals, as the HAL backend (hal.cpp) drives them ---
  struct Uart {
    const uint8_t* data = nullptr;
    uint8_t remaining = 0;   // bytes not yet sent
    uint8_t unready = 0;     // of those, bytes not yet final
    uint8_t length = 0;
    bool busy = false;
    bool started = false;    // past the return delay
    bool waiting = false;    // stalled for transmit_ready()
    bool armed = false;      // transmit_on_byte(): data, length, unready are prepared
    uint8_t trigger = 0;
    bool first_of_two = false;  // transmit_on_two(): the next byte sets the trigger
    Time armed_at = 0;
  };
  struct Pwm {
    bool driven = false;
    uint16_t duty = 0;
  };
  struct Adc {
    bool busy = false;
    uint16_t result = 0;
  };
  // The console UART (mcu/hal/console.hpp): rings as the AVR backend's.
  struct Console {
    bool on = false;
    std::deque<uint8_t> rx;       // received, not yet read
    std::deque<uint8_t> tx;       // queued, not yet on the line
    bool sending = false;
    Time rx_line_free = 0;        // when the line is free for the next typed byte
    uint8_t lost = 0;
    std::string output;           // every byte sent since power-on
  };
  void console_init() { console_.on = true; }
  bool console_read(uint8_t& byte);
  uint8_t console_write(const uint8_t* data, uint8_t length);
  uint8_t console_lost() const { return console_.lost; }
  void uart_init(uint8_t baud_register) {
    uart_set_baud(baud_register);
    rx_enabled_ = true;
    rx_skip_ = 0;
  }
  // mcu::uart::skip: the next `count` frames are dropped, until the skip
  // lapses (kSkipLifetimeTicks - 1 tick periods, the AVR's shortest).
  void uart_skip(uint8_t count, Time lifetime) {
    rx_skip_ = count;
    rx_skip_sum_ = 0;
    rx_skip_until_ = scheduler_.now() + lifetime;
  }
  // mcu::uart::skipped_sum: the sum of the frames the last skip dropped;
  // skipped_left: skip_blocks()'s parameters left (the host skips one block).
  uint8_t uart_skipped_sum() const { return rx_skip_sum_; }
  void uart_set_skipped_left(uint8_t left) { rx_skip_left_ = left; }
  uint8_t uart_skipped_left() const { return rx_skip_left_; }
  void uart_set_baud(uint8_t baud_register) { bit_time_ = bit_time_of_register(baud_register); }
  void uart_transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us, uint8_t ready);
  bool uart_transmit_on_byte(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t trigger);
  bool uart_transmit_on_two(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t sum);
  void uart_transmit_ready(uint8_t ready);
  void uart_transmit_ready(uint8_t ready, uint8_t length);
  bool uart_busy() const { return uart_.busy; }
  uint16_t ticks() const { return ticks_; }
  uint8_t take_ticks();
  void clock_start();
  // For a write: the PWM watch (Chip::set_pwm_watch) hears of it first.
  Pwm& pwm_channel(uint8_t channel) {
    pwm_may_change();
    return pwm_[channel & 1];
  }
  void adc_start(uint8_t channel);
  Adc& adc() { return adc_; }
  bool eeprom_busy() const { return scheduler_.now() < eeprom_ready_at_; }
  void eeprom_write(uint16_t address, uint8_t value);
  uint16_t eeprom_size() const { return static_cast<uint16_t>(eeprom_.size()); }
  void watchdog_enable();
  // The device on the TWI bus (mcu/hal/twi.hpp; nullptr: none, every
  // address unacknowledged). Kept across resets, as the board's wiring is.
  void attach_twi(TwiSlave* slave) { twi_slave_ = slave; }
  uint8_t twi_transfer(uint8_t address_byte, uint8_t* data, uint8_t count) {
    return host::twi_transfer(twi_slave_, address_byte, data, count);
  }
  void watchdog_kick() { watchdog_kicked_at_ = scheduler_.now(); }
  bool watchdog_caused_reset() const { return last_reset_by_watchdog_; }
  void* state(int slot, std::size_t size);
  // Self-programming (mcu/hal/self_program.hpp): this MCU's copy of the
  // firmware's flash block, made from the image's `object` at its first use
  // and kept across resets and power cycles, as flash is.
  const uint8_t* flash_block(const uint8_t* object, uint16_t size);
  void flash_fill(const uint8_t* address, uint16_t word);
  bool flash_program(const uint8_t* address);
  // The block as it is now (empty before the firmware first used it), for tests.
  const std::vector<uint8_t>& flash_block() const { return flash_block_; }
  // The MCU whose event is running, or null (host tools outside of one).
  static Mcu* current_or_null() { return current_; }
  // This MCU's firmware state of type T, for tests and tools looking in.
  template <class T>
  T& firmware_state() {
    return *static_cast<T*>(state(port::state_slot<T>(), sizeof(T)));
  }
  PortRegisters& port(char name);
  // A part outside the chip that the firmware's host backend reads (the
  // vision module's camera feed, vision_fw/host/camera_feed.hpp): one an
  // MCU, wired by its owner and kept across resets and power cycles, as a
  // board's wiring is (RAM, the state slots, is not). nullptr: none.
  void set_external_part(void* part) { external_part_ = part; }
  void* external_part() const { return external_part_; }
  void wake() { woken_ = true; }
  // A timer interrupt `delay` from now: runs isr(arg) as this MCU's
  // interrupt, then poll() if it called wake(); dropped at a reset.
  // (cm5_os's host backend times a thread's CPU time with it.)
  void interrupt_after(Time delay, void (*isr)(uint32_t), uint32_t arg);

 private:
  // Runs `body` as this MCU's interrupt, then one pass of its main loop.
  template <class Body>
  void interrupt(Body body);
  // Sets the current MCU for the length of a scope; nests.
  class Entered {
   public:
    explicit Entered(Mcu* mcu) : previous_(current_), previous_slots_(g_state_slots) {
      current_ = mcu;
      g_state_slots = mcu->slot_objects_.data();
    }
    ~Entered() {
      current_ = previous_;
      g_state_slots = previous_slots_;
    }
    Entered(const Entered&) = delete;
    Entered& operator=(const Entered&) = delete;

   private:
    Mcu* previous_;
    void** previous_slots_;
  };

  // As the AVR's receive interrupt does before it hands the byte on: an
  // armed transmission starts on its trigger (within the lapse).
  void start_armed(uint8_t byte) {
    if (uart_.armed) start_armed_slow(byte);
  }
  void start_armed_slow(uint8_t byte);
  void pwm_may_change() {
    if (pwm_watch_ != nullptr) pwm_watch_(pwm_watch_context_);
  }
  void reset(bool by_watchdog);
  void tick();
  void send_next_frame();
  void console_send_next();

  [[noreturn]] static void outside_of_an_event();
  static Mcu* current_;

  Scheduler& scheduler_;
  const Firmware& firmware_;
  void (*on_uart_receive_)(uint8_t byte);  // firmware_.on_uart_receive
  std::string name_;
  Time tick_phase_;
  SerialLine* line_ = nullptr;
  bool powered_ = false;
  uint32_t epoch_ = 0;  // bumped at each reset: stale events see a new epoch and do nothing
  bool rx_enabled_ = false;
  uint8_t rx_skip_ = 0;  // uart_skip(): frames still to drop
  uint8_t rx_skip_sum_ = 0;  // their bytes' sum (mcu::uart::skipped_sum)
  uint8_t rx_skip_left_ = 0;  // mcu::uart::skipped_left
  Time rx_skip_until_ = 0;
  // A frame while a skip runs: true when it was dropped (else the skip lapsed).
  bool skip_frame(uint8_t byte) {
    if (scheduler_.now() > rx_skip_until_) {
      rx_skip_ = 0;
      return false;
    }
    --rx_skip_;
    rx_skip_sum_ = static_cast<uint8_t>(rx_skip_sum_ + byte);
    return true;
  }
  Time bit_time_ = bit_time_of_register(1);
  Uart uart_;
  Console console_;
  uint16_t ticks_ = 0;
  uint8_t pending_ticks_ = 0;
  bool clock_running_ = false;
  std::array<Pwm, 2> pwm_{};  // changed (as is powered_, which pwm() reads) only after pwm_may_change()
  Adc adc_;
  std::array<uint16_t, 8> analog_{};
  AnalogRefresh analog_refresh_ = nullptr;  // see Chip::set_analog_refresh
  void* analog_refresh_context_ = nullptr;
  PwmWatch pwm_watch_ = nullptr;  // see Chip::set_pwm_watch
  void* pwm_watch_context_ = nullptr;
  std::shared_ptr<bool> alive_;  // false once destroyed; made for the first refresh hook
  std::array<PortRegisters, 7> ports_{};
  std::vector<uint8_t> eeprom_;
  std::vector<uint8_t> flash_block_;
  std::array<uint8_t, 64> page_buffer_;  // SPM's, 0xFF when empty
  Time eeprom_ready_at_ = 0;
  bool watchdog_enabled_ = false;
  Time watchdog_kicked_at_ = 0;
  bool last_reset_by_watchdog_ = false;
  uint32_t watchdog_resets_ = 0;
  uint64_t frames_dropped_ = 0;
  TwiSlave* twi_slave_ = nullptr;
  bool woken_ = false;
  void* external_part_ = nullptr;
  struct Slot {
    std::unique_ptr<unsigned char[]> bytes;
    std::size_t size = 0;
  };
  std::array<Slot, kMaxStateTypes> slots_{};
  std::array<void*, kMaxStateTypes> slot_objects_{};  // what g_state_slots points at
};

}  // namespace host
}  // namespace mcu
