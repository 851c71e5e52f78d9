// The real AVR image in simavr (Debian's libsimavr 1.6), as a Chip on the
// host's virtual bus: the same interface mcu::host::Mcu gives the models.
//
// Time: the AVR runs at 16 MHz, one cycle = 62500 ps of Scheduler time. A
// per-scheduler driver advances every AvrChip in slices that never pass the
// next pending event nor now + 4 us (a bus frame lasts at least 5 us), so no
// input the AVR could react to arrives while it is ahead. Sleeping cycles are
// skipped to the next cycle timer, never waited for on the wall clock.
//
// The USART is modelled here, not by simavr (its UDR/UCSRA/UCSRB/UBRR
// handlers are replaced): frames start on the exact cycle of a real USART
// (double-buffered UDR, 10 bit times per 8N1 frame, URSEL decoded), RXC rises
// when the stop bit ends. See docs/simavr.md.
//
// make_avr_chip throws std::runtime_error with a readable message when the
// image is missing or not an AVR ELF.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mcu/host/chip.hpp"
#include "mcu/host/scheduler.hpp"
#include "mcu/host/serial.hpp"

struct avr_t;
struct avr_uart_t;
struct avr_irq_t;

namespace host {
namespace simavr {

using mcu::host::Scheduler;
using mcu::host::Time;

constexpr uint32_t kCpuHz = 16000000;
constexpr Time kCycle = mcu::host::kS / kCpuHz;  // 62500 ps
static_assert(kCycle * kCpuHz == mcu::host::kS, "a cycle is a whole number of picoseconds");

// Where the simavr tier finds the images: $FUMANOID_AVR_DIR, else build/avr.
std::string avr_image_dir();

class Driver;

class AvrChip final : public mcu::host::Chip, public mcu::host::SerialEndpoint {
 public:
  // Loads the image; throws std::runtime_error when it cannot.
  AvrChip(Scheduler& scheduler, const std::string& elf_path, std::string name, Time tick_phase = 0);
  ~AvrChip() override;
  AvrChip(const AvrChip&) = delete;
  AvrChip& operator=(const AvrChip&) = delete;

  // Chip
  const std::string& name() const override { return name_; }
  void attach(mcu::host::SerialLine& line) override;
  void power_on() override;
  void power_off() override;
  bool powered() const override { return powered_; }
  void set_analog(uint8_t channel, uint16_t value) override;
  mcu::host::PwmOutput pwm(uint8_t channel) const override;
  bool pin(char port, uint8_t bit) const override;
  void set_input_pin(char port, uint8_t bit, bool level) override;
  uint8_t eeprom(uint16_t address) const override;
  bool load_eeprom(const std::vector<uint8_t>& image) override;
  uint32_t watchdog_resets() const override { return watchdog_resets_; }
  // USART1 (the ATmega128's console port) is simavr's own UART, wired by its
  // IRQs: its UDR1 write is the byte's output (at the write, not the stop
  // bit: a frame early), its receive FIFO paces what is typed.
  bool console_type(uint8_t byte) override;
  const std::string& console_output() const override { return console_output_; }

  // SerialEndpoint
  void frame_received(uint8_t byte, bool ok) override;
  Time receive_bit_time() const override { return cycles_per_bit() * kCycle; }
  bool receiving() const override;

  // --- measurement ---
  const std::string& mcu_name() const { return mcu_name_; }
  uint64_t cycles() const;           // since the last reset
  uint64_t sleep_cycles() const { return sleep_cycles_; }
  uint64_t total_cycles() const { return total_cycles_before_reset_ + cycles(); }
  // Deepest stack byte written since power-on (painted RAM scan), in bytes.
  uint16_t stack_high_water() const;
  uint16_t static_ram() const { return static_cast<uint16_t>(stack_paint_start_ - ram_start_); }
  uint16_t ram_size() const { return static_cast<uint16_t>(ram_end_ + 1 - ram_start_); }
  int stack_margin() const { return ram_size() - static_ram() - stack_high_water(); }
  // Frames from the AVR that started less than 10 bit times after the last.
  uint64_t tx_spacing_violations() const { return tx_spacing_violations_; }
  uint64_t frames_sent() const { return frames_sent_; }
  uint64_t frames_received() const { return frames_received_; }
  uint64_t overruns() const { return overruns_; }
  // ADC conversions started (servo_fw: one per control step, plus 3 at init).
  uint64_t adc_conversions() const { return adc_conversions_; }
  // Bytes that arrived while the AVR had already run past their time (must stay 0).
  uint64_t late_inputs() const { return late_inputs_; }
  // Scheduler time of the AVR's current cycle.
  Time local_time() const;
  // Reads a data-space byte (registers, I/O, SRAM), for tests.
  uint8_t data(uint16_t address) const;
  // Reads a flash byte (as self-programming left it), for tests.
  uint8_t flash(uint16_t address) const;
  uint32_t flash_size() const;
  // CPU, interrupt and USART model state in one line, for failing tests.
  std::string debug_state() const;
  // Runs the AVR up to `until` (the driver calls this; tests need not).
  void advance_to(Time until);
  // The simavr core, for parts wired to the chip's pins (camera_part.hpp,
  // pin_meter.hpp); the same for the chip's life (resets keep it).
  avr_t* core() const { return avr_; }

 private:
  friend class Driver;
  struct RxEntry {
    uint8_t byte;
    bool framing_error;
  };
  void cold_reset();
  void after_reset();
  void install_usart();
  void paint_stack();
  uint32_t cycles_per_bit() const;
  void start_frame(uint64_t start_cycle, uint8_t byte);
  void update_interrupts();
  void flush_receiver();

  // simavr callbacks (C linkage-compatible statics with `this` in param)
  static void sleep_hook(avr_t* avr, uint64_t how_long);
  static uint64_t horizon_timer(avr_t* avr, uint64_t when, void* param);
  static uint64_t shift_done_timer(avr_t* avr, uint64_t when, void* param);
  static uint8_t read_udr(avr_t* avr, uint16_t addr, void* param);
  static uint8_t read_ucsra(avr_t* avr, uint16_t addr, void* param);
  static void write_udr(avr_t* avr, uint16_t addr, uint8_t v, void* param);
  static void write_ucsra(avr_t* avr, uint16_t addr, uint8_t v, void* param);
  static void write_ucsrb(avr_t* avr, uint16_t addr, uint8_t v, void* param);
  static void write_ubrrl(avr_t* avr, uint16_t addr, uint8_t v, void* param);
  static void write_ubrrh_ucsrc(avr_t* avr, uint16_t addr, uint8_t v, void* param);

  Scheduler& scheduler_;
  std::string name_;
  std::string elf_path_;
  std::string mcu_name_;
  Time tick_phase_;
  avr_t* avr_ = nullptr;
  avr_uart_t* uart_ = nullptr;
  avr_uart_t* console_uart_ = nullptr;  // USART1, when the core has one
  std::string console_output_;
  Time console_line_free_ = 0;
  static void console_output_hook(avr_irq_t* irq, uint32_t value, void* param);
  std::shared_ptr<Driver> driver_;
  mcu::host::SerialLine* line_ = nullptr;
  bool powered_ = false;
  uint32_t epoch_ = 0;    // bumped at each reset: frames scheduled before it are dropped
  Time time_base_ = 0;    // Scheduler time of cycle 0 of the current run
  std::vector<uint8_t> flash_image_;
  std::vector<uint8_t> eeprom_image_;
  std::vector<uint16_t> analog_mv_;
  struct InputPin {
    char port;
    uint8_t bit;
    bool level;
  };
  std::vector<InputPin> input_pins_;  // set_input_pin, applied again after each reset
  void apply_input_pins(char port);
  uint16_t ram_start_ = 0x60;
  uint16_t ram_end_ = 0x45F;
  uint16_t stack_paint_start_ = 0x60;
  uint16_t lowest_stack_seen_ = 0;  // across watchdog resets since power-on
  uint64_t stack_folded_at_ = 0;
  // USART model
  uint16_t ucsrc_ = 0x86;
  uint64_t baud_origin_cycle_ = 0;  // the baud generator restarts at a UBRRL write
  uint64_t shift_busy_until_ = 0;   // cycle the frame in the shift register ends
  bool shift_busy_ = false;
  bool tx_buffer_full_ = false;
  uint8_t tx_buffer_ = 0;
  std::vector<RxEntry> rx_fifo_;    // two-level receive buffer (datasheet 19.7.4)
  bool data_overrun_ = false;
  Time last_frame_start_ = INT64_MIN / 2;
  Time last_frame_bit_time_ = 0;
  // counters
  uint64_t sleep_cycles_ = 0;
  uint64_t total_cycles_before_reset_ = 0;
  uint64_t tx_spacing_violations_ = 0;
  uint64_t frames_sent_ = 0;
  uint64_t frames_received_ = 0;
  uint64_t overruns_ = 0;
  uint64_t late_inputs_ = 0;
  uint64_t adc_conversions_ = 0;
  uint32_t watchdog_resets_ = 0;
};

std::unique_ptr<mcu::host::Chip> make_avr_chip(Scheduler& scheduler, const std::string& elf_path, std::string name,
                                               Time tick_phase = 0);

}  // namespace simavr
}  // namespace host
