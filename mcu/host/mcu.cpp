#include "mcu.hpp"
#include "../hal/console.hpp"
#include "../hal/uart.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstddef>
#include <cstring>

namespace mcu {
namespace host {

Mcu* Mcu::current_ = nullptr;

namespace {
void* g_no_slots[kMaxStateTypes] = {};

std::vector<std::size_t>& state_types() {
  static std::vector<std::size_t> sizes;
  return sizes;
}
}  // namespace

void** g_state_slots = g_no_slots;

int register_state_type(std::size_t size, std::size_t /*align*/) {
  if (state_types().size() >= static_cast<std::size_t>(kMaxStateTypes)) {
    std::fprintf(stderr, "mcu::host: more than %d firmware state types\n", kMaxStateTypes);
    std::abort();
  }
  state_types().push_back(size);
  return static_cast<int>(state_types().size() - 1);
}

void* allocate_state(int slot) {
  return Mcu::current().state(slot, state_types()[static_cast<std::size_t>(slot)]);
}

PortRegisters& current_port(char name) { return Mcu::current().port(name); }

void Mcu::outside_of_an_event() {
  std::fprintf(stderr, "mcu::host: firmware code ran outside a simulated MCU's event\n");
  std::abort();
}

Mcu::Mcu(Scheduler& scheduler, const Firmware& firmware, std::string name, uint16_t eeprom_size,
         Time tick_phase)
    : scheduler_(scheduler),
      firmware_(firmware),
      on_uart_receive_(firmware.on_uart_receive),
      name_(std::move(name)),
      tick_phase_(tick_phase),
      eeprom_(eeprom_size, 0xFF) {  // an erased EEPROM reads 0xFF
  page_buffer_.fill(0xFF);
}

Mcu::~Mcu() {
  if (alive_) *alive_ = false;
  if (line_ != nullptr) line_->detach(*this);
}

void Mcu::attach(SerialLine& line) {
  if (line_ != nullptr) line_->detach(*this);
  line_ = &line;
  line.attach(*this);
}

void* Mcu::state(int slot, std::size_t size) {
  auto index = static_cast<std::size_t>(slot);
  Slot& s = slots_[index];
  if (!s.bytes) {
    // new[] of unsigned char is aligned for any fundamental type.
    s.bytes.reset(new unsigned char[size]());
    s.size = size;
    slot_objects_[index] = s.bytes.get();
  }
  return s.bytes.get();
}

PortRegisters& Mcu::port(char name) {
  int index = name - 'A';
  if (index < 0 || index >= static_cast<int>(ports_.size())) {
    std::fprintf(stderr, "mcu::host: no port %c\n", name);
    std::abort();
  }
  return ports_[static_cast<std::size_t>(index)];
}

template <class Body>
void Mcu::interrupt(Body body) {
  if (!powered_) return;
  Entered entered(this);
  uint32_t epoch = epoch_;
  body();
  // The main loop wakes only when the interrupt left it work (mcu::idle).
  if (epoch == epoch_ && powered_ && woken_) {
    woken_ = false;
    firmware_.poll();
  }
}

void Mcu::reset(bool by_watchdog) {
  pwm_may_change();  // powered and the channels change
  ++epoch_;
  last_reset_by_watchdog_ = by_watchdog;
  // RAM starts zeroed, as the C runtime leaves .bss; the peripherals return
  // to their reset state. EEPROM is kept.
  for (Slot& s : slots_) {
    if (s.bytes) std::memset(s.bytes.get(), 0, s.size);
  }
  rx_enabled_ = false;
  bit_time_ = bit_time_of_register(1);
  uart_ = Uart{};
  console_ = Console{};
  ticks_ = 0;
  pending_ticks_ = 0;
  clock_running_ = false;
  pwm_ = {};
  adc_ = Adc{};
  for (PortRegisters& p : ports_) {
    p.ddr = 0;
    p.port = 0;
  }
  watchdog_enabled_ = false;
  woken_ = false;
  powered_ = true;
  Entered entered(this);
  uint32_t epoch = epoch_;
  firmware_.init();
  if (epoch == epoch_) firmware_.poll();  // main(): init, then the loop's first pass
}

void Mcu::power_on() { reset(false); }

void Mcu::power_off() {
  pwm_may_change();
  ++epoch_;
  powered_ = false;
  rx_enabled_ = false;
  pwm_ = {};
}

void Mcu::set_analog(uint8_t channel, uint16_t value) {
  if (analog_refresh_ != nullptr) analog_refresh_(analog_refresh_context_);  // deferred writes land first
  analog_[channel & 7] = value > 1023 ? 1023 : value;
}

bool Mcu::set_analog_refresh(AnalogRefresh refresh, void* context, std::shared_ptr<const bool>& alive) {
  if (analog_refresh_ != nullptr) return false;
  if (!alive_) alive_ = std::make_shared<bool>(true);
  alive = alive_;
  analog_refresh_ = refresh;
  analog_refresh_context_ = context;
  return true;
}

void Mcu::clear_analog_refresh(void* context) {
  if (analog_refresh_context_ != context) return;
  analog_refresh_ = nullptr;
  analog_refresh_context_ = nullptr;
}

bool Mcu::set_pwm_watch(PwmWatch watch, void* context) {
  if (pwm_watch_ != nullptr) return false;
  pwm_watch_ = watch;
  pwm_watch_context_ = context;
  return true;
}

void Mcu::clear_pwm_watch(void* context) {
  if (pwm_watch_context_ != context) return;
  pwm_watch_ = nullptr;
  pwm_watch_context_ = nullptr;
}

namespace {
// duty / 1023.0 for every duty the HAL stores (it clamps to 1023): the
// models read both channels every physics step.
struct DutyFractions {
  double of[1024];
  DutyFractions() {
    for (int d = 0; d < 1024; ++d) of[d] = static_cast<double>(d) / 1023.0;
  }
};
const DutyFractions kDutyFractions;
}  // namespace

PwmOutput Mcu::pwm(uint8_t channel) const {
  const Pwm& p = pwm_[channel & 1];
  PwmOutput out;
  out.driven = powered_ && p.driven;
  out.duty = !out.driven ? 0.0 : p.duty < 1024 ? kDutyFractions.of[p.duty] : static_cast<double>(p.duty) / 1023.0;
  return out;
}

bool Mcu::pin(char port_name, uint8_t bit) const {
  int index = port_name - 'A';
  if (index < 0 || index >= static_cast<int>(ports_.size())) return false;
  const PortRegisters& p = ports_[static_cast<std::size_t>(index)];
  return powered_ && (p.ddr & p.port & (1u << bit)) != 0;
}

void Mcu::set_input_pin(char port_name, uint8_t bit, bool level) {
  PortRegisters& p = port(port_name);
  if (level) p.pin |= static_cast<uint8_t>(1u << bit);
  else p.pin &= static_cast<uint8_t>(~(1u << bit));
}

uint8_t Mcu::eeprom(uint16_t address) const { return address < eeprom_.size() ? eeprom_[address] : 0xFF; }

bool Mcu::load_eeprom(const std::vector<uint8_t>& image) {
  if (image.size() > eeprom_.size()) return false;
  std::copy(image.begin(), image.end(), eeprom_.begin());
  return true;
}

void Mcu::frame_received(uint8_t byte, bool ok) {
  if (!ok) {
    if (rx_skip_ != 0) skip_frame(byte);  // counted as a byte of the skipped packet, as on the AVR
    ++frames_dropped_;  // the backend drops frames with a framing error
    return;
  }
  receive_frame(byte);
}

// --- UART: direction pin and receiver handled as on the AVR (no echo) ---

void Mcu::uart_transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us, uint8_t ready) {
  uart_.armed = false;  // this transmission replaces an armed one
  if (uart_.busy || length == 0) return;
  uart_.data = data;
  uart_.remaining = length;
  uart_.length = length;
  uart_.unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  uart_.busy = true;
  uart_.started = false;
  uart_.waiting = false;
  uint32_t epoch = epoch_;
  scheduler_.after(static_cast<Time>(delay_2us) * 2 * kUs, [this, epoch] {
    if (epoch != epoch_) return;
    rx_enabled_ = false;
    uart_.started = true;
    send_next_frame();
  });
}

// Bytes reach the firmware one at a time, so the next one is always still to come.
bool Mcu::uart_transmit_on_byte(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t trigger) {
  uart_.armed = false;
  if (uart_.busy || length == 0) return false;
  uart_.data = data;
  uart_.remaining = length;
  uart_.length = length;
  uart_.unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  uart_.trigger = trigger;
  uart_.first_of_two = false;
  uart_.armed_at = scheduler_.now();
  uart_.armed = true;
  return true;
}

bool Mcu::uart_transmit_on_two(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t sum) {
  if (!uart_transmit_on_byte(data, length, ready, static_cast<uint8_t>(0xFF - sum))) return false;
  uart_.first_of_two = true;
  return true;
}

// Any byte disarms, but the first of transmit_on_two()'s two.
void Mcu::start_armed_slow(uint8_t byte) {
  if (!powered_) return;
  if (uart_.first_of_two) {  // as the AVR's top half: the trigger follows, the lapse starts anew
    uart_.first_of_two = false;
    if (scheduler_.now() - uart_.armed_at > kTickPeriod * uart::kArmLifetimeTicks) {
      uart_.armed = false;
      return;
    }
    uart_.trigger = static_cast<uint8_t>(uart_.trigger - byte);
    uart_.armed_at = scheduler_.now();
    return;
  }
  uart_.armed = false;
  if (byte != uart_.trigger || scheduler_.now() - uart_.armed_at > kTickPeriod * uart::kArmLifetimeTicks) return;
  uart_.busy = true;
  uart_.started = true;
  uart_.waiting = false;
  rx_enabled_ = false;
  send_next_frame();
}

void Mcu::uart_transmit_ready(uint8_t ready) {
  if (!uart_.busy) return;
  uart_.unready = static_cast<uint8_t>(ready >= uart_.length ? 0 : uart_.length - ready);
  if (uart_.waiting && uart_.remaining > uart_.unready) {
    uart_.waiting = false;
    send_next_frame();
  }
}

// Armed (not started): nothing taken yet; running: length - remaining taken.
void Mcu::uart_transmit_ready(uint8_t ready, uint8_t length) {
  if (!uart_.busy && !uart_.armed) return;
  uint8_t taken = static_cast<uint8_t>(uart_.length - uart_.remaining);
  uart_.length = length;
  uart_.remaining = static_cast<uint8_t>(length - taken);
  uart_.unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  uart_transmit_ready(ready);
}

void Mcu::send_next_frame() {
  if (uart_.remaining <= uart_.unready) {
    uart_.waiting = true;  // the line idles until the bytes are final
    return;
  }
  uint8_t byte = *uart_.data++;
  --uart_.remaining;
  // The frame's end: by the line, right after it delivered the frame, or by
  // an event of its own at the same point of the run.
  if (line_ != nullptr && line_->begin_frame_then_notify(*this, byte, bit_time_, epoch_)) return;
  uint32_t epoch = epoch_;
  scheduler_.after(kBitsPerFrame * bit_time_, [this, epoch] { frame_done(epoch); });
}

void Mcu::frame_done(uint32_t epoch) {
  if (epoch != epoch_) return;
  if (uart_.remaining > 0) {
    send_next_frame();  // the double-buffered UDR sends back to back
    return;
  }
  interrupt([&] {  // transmit complete: hand the line back
    uart_.busy = false;
    rx_enabled_ = true;
    woken_ = true;
  });
}

void Mcu::interrupt_after(Time delay, void (*isr)(uint32_t), uint32_t arg) {
  uint32_t epoch = epoch_;
  scheduler_.after(delay, [this, epoch, isr, arg] {
    if (epoch == epoch_) interrupt([&] { isr(arg); });
  });
}

// --- tick timer ---

void Mcu::clock_start() {
  if (clock_running_) return;
  clock_running_ = true;
  uint32_t epoch = epoch_;
  scheduler_.after(kTickPeriod + tick_phase_, [this, epoch] {
    if (epoch == epoch_) tick();
  });
}

void Mcu::tick() {
  if (watchdog_enabled_ && scheduler_.now() - watchdog_kicked_at_ > kWatchdogTimeout) {
    ++watchdog_resets_;
    reset(true);
    return;
  }
  uint32_t epoch = epoch_;
  scheduler_.after(kTickPeriod, [this, epoch] {
    if (epoch == epoch_) tick();
  });
  interrupt([&] {
    ++ticks_;
    if (pending_ticks_ < 255) ++pending_ticks_;
    woken_ = true;
  });
}

uint8_t Mcu::take_ticks() {
  uint8_t n = pending_ticks_;
  pending_ticks_ = 0;
  return n;
}

// --- ADC: the sample is taken when the conversion starts ---

void Mcu::adc_start(uint8_t channel) {
  if (analog_refresh_ != nullptr) analog_refresh_(analog_refresh_context_);
  adc_.result = analog_[channel & 7];
  adc_.busy = false;
}

// --- EEPROM ---

void Mcu::eeprom_write(uint16_t address, uint8_t value) {
  if (eeprom_busy() || address >= eeprom_.size()) return;
  eeprom_[address] = value;
  eeprom_ready_at_ = scheduler_.now() + kEepromWriteTime;
}

// --- self-programming: as mcu/avr/boot_spm.S, on this MCU's copy ---

const uint8_t* Mcu::flash_block(const uint8_t* object, uint16_t size) {
  if (flash_block_.empty()) flash_block_.assign(object, object + size);
  return flash_block_.data();
}

void Mcu::flash_fill(const uint8_t* address, uint16_t word) {
  std::size_t at = reinterpret_cast<std::uintptr_t>(address) % page_buffer_.size() & ~std::size_t{1};
  page_buffer_[at] = static_cast<uint8_t>(word);
  page_buffer_[at + 1] = static_cast<uint8_t>(word >> 8);
}

bool Mcu::flash_program(const uint8_t* address) {
  const uint8_t* begin = flash_block_.data();
  bool inside = !flash_block_.empty() && address >= begin && address < begin + flash_block_.size();
  if (inside) {
    std::size_t page = static_cast<std::size_t>(address - begin) / page_buffer_.size() * page_buffer_.size();
    std::copy(page_buffer_.begin(), page_buffer_.end(), flash_block_.begin() + static_cast<long>(page));
  }
  page_buffer_.fill(0xFF);
  return inside;
}

// --- watchdog ---

void Mcu::watchdog_enable() {
  watchdog_enabled_ = true;
  watchdog_kicked_at_ = scheduler_.now();
}

// --- the console UART ---

namespace {
constexpr Time kConsoleFrame = kBitsPerFrame * kS / static_cast<Time>(console::kActualBaud);
}

bool Mcu::console_type(uint8_t byte) {
  if (!powered_) return false;
  const Time start = std::max(scheduler_.now(), console_.rx_line_free);
  console_.rx_line_free = start + kConsoleFrame;
  uint32_t epoch = epoch_;
  scheduler_.at(start + kConsoleFrame, [this, epoch, byte] {
    if (epoch != epoch_ || !console_.on) return;
    if (console_.rx.size() + 1 >= console::kRxRingBytes) {
      if (console_.lost != 0xFF) ++console_.lost;
      return;
    }
    console_.rx.push_back(byte);
  });
  return true;
}

bool Mcu::console_read(uint8_t& byte) {
  if (console_.rx.empty()) return false;
  byte = console_.rx.front();
  console_.rx.pop_front();
  return true;
}

uint8_t Mcu::console_write(const uint8_t* data, uint8_t length) {
  uint8_t n = 0;
  while (n < length && console_.tx.size() + 1 < console::kTxRingBytes) console_.tx.push_back(data[n++]);
  if (!console_.sending) console_send_next();
  return n;
}

// One frame at a time: the byte is out at its stop bit.
void Mcu::console_send_next() {
  if (console_.tx.empty()) {
    console_.sending = false;
    return;
  }
  console_.sending = true;
  uint8_t byte = console_.tx.front();
  console_.tx.pop_front();
  uint32_t epoch = epoch_;
  scheduler_.after(kConsoleFrame, [this, epoch, byte] {
    if (epoch != epoch_) return;
    console_.output.push_back(static_cast<char>(byte));
    console_send_next();
  });
}

}  // namespace host
}  // namespace mcu
