#include "avr_chip.hpp"

#include <fcntl.h>
#include <gelf.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

#include "mcu/hal/console.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#include <avr_adc.h>
#include <avr_eeprom.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_regbit.h>
#pragma GCC diagnostic pop

namespace host {
namespace simavr {

using mcu::host::kMs;
using mcu::host::kNs;
using mcu::host::kUs;

namespace {

// A frame at 2 Mbps (the fastest Dynamixel rate) lasts 5 us: a slice shorter
// than that cannot miss the end of a frame that had not begun when it started.
constexpr Time kLookahead = 4 * kUs;
constexpr uint8_t kStackPaint = 0xA5;

// USART bits, the same on the ATmega8 and the ATmega128 (datasheet 19.10 / 20.10).
constexpr uint8_t kRxc = 1 << 7, kTxc = 1 << 6, kUdre = 1 << 5, kFe = 1 << 4, kDor = 1 << 3, kU2x = 1 << 1;
constexpr uint8_t kRxen = 1 << 4, kTxen = 1 << 3, kRxb8 = 1 << 1;
constexpr uint8_t kUrsel = 1 << 7;
constexpr int kBitsPerFrame = mcu::host::kBitsPerFrame;

// Timer1 (both chips): TCCR1A, OCR1A, OCR1B data addresses; COM1A1, COM1B1.
constexpr uint16_t kTccr1a = 0x4F, kOcr1al = 0x4A, kOcr1bl = 0x48;
constexpr uint8_t kCom1a1 = 1 << 7, kCom1b1 = 1 << 5;
constexpr uint16_t kDdrb = 0x37, kPortb = 0x38;  // data-space addresses, ATmega8 and ATmega128

struct ImageInfo {
  std::string mcu;
  uint16_t ram_start = 0;
  uint16_t ram_size = 0;
  uint16_t static_end = 0;  // first byte after .data/.bss/.noinit
  // Flash sections simavr's loader skips (it takes .text and .data only):
  // vision_fw's LUT block and boot section, at their own addresses.
  struct FlashSection {
    uint32_t address;
    std::vector<uint8_t> bytes;
  };
  std::vector<FlashSection> extra_flash;
};

// Validates the file and reads what simavr's loader does not give us: the
// device from avr-libc's .note.gnu.avr.deviceinfo (our images have no .mmcu
// section) and the end of static RAM from the linker's symbols.
ImageInfo inspect_image(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("simavr: cannot open AVR image '" + path + "': " + std::strerror(errno));
  elf_version(EV_CURRENT);
  Elf* elf = elf_begin(fd, ELF_C_READ, nullptr);
  auto fail = [&](const std::string& why) {
    if (elf) elf_end(elf);
    ::close(fd);
    throw std::runtime_error("simavr: '" + path + "' " + why);
  };
  GElf_Ehdr ehdr;
  if (!elf || elf_kind(elf) != ELF_K_ELF || !gelf_getehdr(elf, &ehdr)) fail("is not an ELF file");
  if (ehdr.e_machine != EM_AVR) fail("is an ELF file but not for the AVR (e_machine " + std::to_string(ehdr.e_machine) + ")");
  ImageInfo info;
  size_t shstrndx = 0;
  elf_getshdrstrndx(elf, &shstrndx);
  uint32_t bss_end = 0, noinit_end = 0, end = 0;
  for (Elf_Scn* scn = elf_nextscn(elf, nullptr); scn; scn = elf_nextscn(elf, scn)) {
    GElf_Shdr shdr;
    gelf_getshdr(scn, &shdr);
    const char* sname = elf_strptr(elf, shstrndx, shdr.sh_name);
    Elf_Data* d = elf_getdata(scn, nullptr);
    if (!d || !sname) continue;
    if (shdr.sh_type == SHT_PROGBITS && (shdr.sh_flags & SHF_ALLOC) && shdr.sh_addr < 0x800000 && d->d_buf &&
        std::strcmp(sname, ".text") != 0 && std::strcmp(sname, ".data") != 0) {
      const uint8_t* p = static_cast<const uint8_t*>(d->d_buf);
      info.extra_flash.push_back({static_cast<uint32_t>(shdr.sh_addr), std::vector<uint8_t>(p, p + d->d_size)});
    }
    if (std::strcmp(sname, ".note.gnu.avr.deviceinfo") == 0 && d->d_size >= 0x30) {
      const uint8_t* p = static_cast<const uint8_t*>(d->d_buf);
      auto u32 = [&](size_t o) { return uint32_t(p[o]) | uint32_t(p[o + 1]) << 8 | uint32_t(p[o + 2]) << 16 | uint32_t(p[o + 3]) << 24; };
      // namesz 4, "AVR\0", then flash start/size, sram start/size, eeprom start/size, strings
      info.ram_start = static_cast<uint16_t>(u32(0x18));
      info.ram_size = static_cast<uint16_t>(u32(0x1C));
      size_t i = d->d_size;
      while (i > 0 && p[i - 1] == 0) --i;
      size_t j = i;
      while (j > 0 && p[j - 1] != 0) --j;
      info.mcu.assign(reinterpret_cast<const char*>(p + j), i - j);
    }
    if (shdr.sh_type == SHT_SYMTAB) {
      size_t n = shdr.sh_entsize ? shdr.sh_size / shdr.sh_entsize : 0;
      for (size_t k = 0; k < n; ++k) {
        GElf_Sym sym;
        if (!gelf_getsym(d, static_cast<int>(k), &sym)) continue;
        const char* name = elf_strptr(elf, shdr.sh_link, sym.st_name);
        if (!name) continue;
        uint32_t v = static_cast<uint32_t>(sym.st_value) & 0xFFFF;  // data space is at 0x800000 in the ELF
        if (!std::strcmp(name, "__bss_end")) bss_end = v;
        else if (!std::strcmp(name, "__noinit_end")) noinit_end = v;
        else if (!std::strcmp(name, "_end")) end = v;
      }
    }
  }
  info.static_end = static_cast<uint16_t>(std::max({bss_end, noinit_end, end}));
  elf_end(elf);
  ::close(fd);
  if (info.mcu.empty()) throw std::runtime_error("simavr: '" + path + "' names no AVR device (no .note.gnu.avr.deviceinfo)");
  return info;
}

inline uint8_t bits_of(const avr_t* avr, uint16_t addr) { return avr->data[addr]; }
inline bool is_set(avr_t* avr, avr_regbit_t rb) { return avr_regbit_get(avr, rb) != 0; }
// Level-triggered flags (RXC, UDRE, TXC): a flag that is set with its enable
// set is an interrupt request, as on the chip; simavr only latches edges.
inline void request_if_level(avr_t* avr, avr_int_vector_t& v) {
  if (!v.pending && is_set(avr, v.raised) && is_set(avr, v.enable)) avr_raise_interrupt(avr, &v);
}
// Clears a flag simavr marks sticky (it keeps the raised bit on service).
inline void drop_flag(avr_t* avr, avr_int_vector_t& v) {
  avr_clear_interrupt(avr, &v);
  avr_regbit_clear(avr, v.raised);
}

AvrChip* chip_of(avr_t* avr) { return static_cast<AvrChip*>(avr->custom.data); }

}  // namespace

std::string avr_image_dir() {
  const char* dir = std::getenv("FUMANOID_AVR_DIR");
  return dir && *dir ? dir : "build/avr";
}

// One per Scheduler: advances every AvrChip on it in the same slices, so one
// chip's pending slice event never hides the next real event from another.
class Driver {
 public:
  explicit Driver(Scheduler& scheduler) : scheduler_(scheduler) {}
  static std::shared_ptr<Driver> of(Scheduler& scheduler) {
    static std::map<Scheduler*, std::weak_ptr<Driver>> drivers;
    std::shared_ptr<Driver> d = drivers[&scheduler].lock();
    if (!d) {
      d = std::make_shared<Driver>(scheduler);
      d->self_ = d;
      drivers[&scheduler] = d;
    }
    return d;
  }
  void add(AvrChip* chip) { chips_.push_back(chip); }
  void remove(AvrChip* chip) { chips_.erase(std::remove(chips_.begin(), chips_.end(), chip), chips_.end()); }
  void wake() {
    if (scheduled_) return;
    schedule(scheduler_.now());
  }

 private:
  void schedule(Time when) {
    scheduled_ = true;
    std::weak_ptr<Driver> self = self_;
    scheduler_.at(when, [self] {
      if (std::shared_ptr<Driver> d = self.lock()) d->step();
    });
  }
  // The horizon: the next pending event (a frame end, a model's step) or
  // now + kLookahead, whichever is first. Nothing the AVR reacts to can
  // happen before it, so running every chip up to it is never too far.
  void step() {
    scheduled_ = false;
    Time now = scheduler_.now();
    Time horizon = std::min(scheduler_.next_time(), now + kLookahead);
    bool any = false;
    std::vector<AvrChip*> chips = chips_;
    for (AvrChip* c : chips) {
      if (!c->powered()) continue;
      any = true;
      if (horizon > now) c->advance_to(horizon);
    }
    // horizon == now: events at this time are still queued; run after them.
    if (any) schedule(horizon);
  }

  Scheduler& scheduler_;
  std::vector<AvrChip*> chips_;
  bool scheduled_ = false;
  std::weak_ptr<Driver> self_;
};

namespace {
// simavr calls avr->reset from avr_reset(); the watchdog's reset path goes
// through it too. The original hook (the core's) is chained.
struct ResetHooks {
  std::map<avr_t*, void (*)(avr_t*)> originals;
};
ResetHooks& reset_hooks() {
  static ResetHooks h;
  return h;
}
bool g_cold_reset = false;
uint32_t g_resets_seen = 0;
void reset_hook(avr_t* avr) {
  auto it = reset_hooks().originals.find(avr);
  if (it != reset_hooks().originals.end() && it->second) it->second(avr);
  if (!g_cold_reset) ++g_resets_seen;
}
}  // namespace

AvrChip::AvrChip(Scheduler& scheduler, const std::string& elf_path, std::string name, Time tick_phase)
    : scheduler_(scheduler), name_(std::move(name)), elf_path_(elf_path), tick_phase_(tick_phase), analog_mv_(16, 0) {
  ImageInfo info = inspect_image(elf_path);
  mcu_name_ = info.mcu;
  auto fw = std::make_unique<elf_firmware_t>();
  std::memset(fw.get(), 0, sizeof(elf_firmware_t));
  if (elf_read_firmware(elf_path.c_str(), fw.get()) != 0)
    throw std::runtime_error("simavr: elf_read_firmware failed on '" + elf_path + "'");
  if (!fw->mmcu[0]) std::snprintf(fw->mmcu, sizeof fw->mmcu, "%s", mcu_name_.c_str());
  fw->frequency = kCpuHz;
  fw->vcc = fw->avcc = fw->aref = 5000;
  avr_ = avr_make_mcu_by_name(fw->mmcu);
  if (!avr_) throw std::runtime_error("simavr: libsimavr does not know the AVR '" + std::string(fw->mmcu) + "' of '" + elf_path + "'");
  avr_init(avr_);
  avr_->log = LOG_ERROR;
  avr_load_firmware(avr_, fw.get());
  for (const ImageInfo::FlashSection& section : info.extra_flash) {
    if (section.address + section.bytes.size() > avr_->flashend + 1u)
      throw std::runtime_error("simavr: '" + elf_path + "' has flash past the " + mcu_name_ + "'s end");
    std::copy(section.bytes.begin(), section.bytes.end(), avr_->flash + section.address);
  }
  avr_->frequency = kCpuHz;
  // ADC reference: AVcc = AREF = 5 V (servo board; REFS0 selects AVcc).
  avr_->vcc = avr_->avcc = avr_->aref = 5000;
  avr_->custom.data = this;
  // Sleep: count the skipped cycles instead of usleep()ing them (sim_avr.c
  // avr_callback_sleep_raw waits on the wall clock).
  avr_->sleep = &AvrChip::sleep_hook;
  reset_hooks().originals[avr_] = avr_->reset;
  avr_->reset = reset_hook;
  ram_start_ = info.ram_start ? info.ram_start : 0x60;
  ram_end_ = static_cast<uint16_t>(avr_->ramend);
  stack_paint_start_ = std::max<uint16_t>(info.static_end, ram_start_);
  if (fw->flash) free(fw->flash);
  if (fw->eeprom) free(fw->eeprom);
  if (fw->fuse) free(fw->fuse);
  if (fw->lockbits) free(fw->lockbits);
#if ELF_SYMBOLS
  for (uint32_t i = 0; i < fw->symbolcount; ++i) free(fw->symbol[i]);
  free(fw->symbol);
#endif
  // The bus is USART0 (the ATmega128 has a second, the CM5's PC link;
  // simavr lists it first).
  for (avr_io_t* io = avr_->io_port; io; io = io->next) {
    if (std::strcmp(io->kind, "uart") != 0) continue;
    avr_uart_t* uart = reinterpret_cast<avr_uart_t*>(io);  // avr_io_t is its first member
    if (!uart_ || uart->name == '0') uart_ = uart;
    if (uart->name == '1') console_uart_ = uart;
  }
  if (!uart_) throw std::runtime_error("simavr: the " + mcu_name_ + " core has no UART");
  // simavr 1.6's ATmega8 core (sim_megax.h) gives Timer2's CS2 = 011 the
  // exponent 4 (/16); the datasheet (table 46) says clk/32. The return-delay
  // timer would run twice too fast.
  for (avr_io_t* io = avr_->io_port; io; io = io->next) {
    if (std::strcmp(io->kind, "timer") != 0) continue;
    avr_timer_t* t = reinterpret_cast<avr_timer_t*>(io);
    if (mcu_name_ == "atmega8" && t->name == '2' && t->cs_div[3] == 4) t->cs_div[3] = 5;
  }
  // Both UART flags wait on or print to the host: POLL_SLEEP usleep()s on
  // a UCSRA read, STDIO prints bytes. Our handlers replace those reads, but
  // clear them for anything that still reaches simavr's code.
  uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  install_usart();
  if (console_uart_) {
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('1'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_OUTPUT),
                            &AvrChip::console_output_hook, this);
  }
  // Each conversion start: servo_fw starts one per control step.
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER),
                          [](avr_irq_t*, uint32_t, void* param) { ++static_cast<AvrChip*>(param)->adc_conversions_; },
                          this);
  driver_ = Driver::of(scheduler_);
  driver_->add(this);
}

AvrChip::~AvrChip() {
  ++epoch_;
  if (driver_) driver_->remove(this);
  if (line_) line_->detach(*this);
  if (avr_) {
    reset_hooks().originals.erase(avr_);
    avr_terminate(avr_);
    free(avr_);
  }
}

void AvrChip::attach(mcu::host::SerialLine& line) {
  if (line_) line_->detach(*this);
  line_ = &line;
  line.attach(*this);
}

// simavr's UART is replaced on the registers the firmware touches: its UDR
// write raises the output IRQ at the write, counts 11 bits per 8N1 frame (a
// parity bit that is not there), has no transmit double buffer, and on the
// ATmega8 takes a UCSRC write (URSEL set) for UBRRH.
void AvrChip::install_usart() {
  auto set_read = [&](uint16_t addr, avr_io_read_t r) {
    avr_->io[AVR_DATA_TO_IO(addr)].r.c = r;
    avr_->io[AVR_DATA_TO_IO(addr)].r.param = this;
  };
  auto set_write = [&](uint16_t addr, avr_io_write_t w) {
    avr_->io[AVR_DATA_TO_IO(addr)].w.c = w;
    avr_->io[AVR_DATA_TO_IO(addr)].w.param = this;
  };
  set_read(uart_->r_udr, &AvrChip::read_udr);
  set_write(uart_->r_udr, &AvrChip::write_udr);
  set_read(uart_->r_ucsra, &AvrChip::read_ucsra);
  set_write(uart_->r_ucsra, &AvrChip::write_ucsra);
  set_write(uart_->r_ucsrb, &AvrChip::write_ucsrb);
  set_write(uart_->ubrrl.reg, &AvrChip::write_ubrrl);
  set_write(uart_->ubrrh.reg, &AvrChip::write_ubrrh_ucsrc);
  if (uart_->r_ucsrc && uart_->r_ucsrc != uart_->ubrrh.reg) set_write(uart_->r_ucsrc, &AvrChip::write_ubrrh_ucsrc);
}

uint8_t AvrChip::flash(uint16_t address) const { return address <= avr_->flashend ? avr_->flash[address] : 0xFF; }
uint32_t AvrChip::flash_size() const { return avr_->flashend + 1u; }

void AvrChip::power_on() {
  if (powered_) power_off();
  cold_reset();
  powered_ = true;
  driver_->wake();
}

void AvrChip::power_off() {
  if (!powered_) return;
  lowest_stack_seen_ = stack_high_water();
  total_cycles_before_reset_ += avr_->cycle;
  powered_ = false;
  ++epoch_;  // frames not yet on the wire never start
}

// Cold start: RAM and registers cleared, EEPROM kept (simavr's reset leaves
// it alone, but restore it to be sure), time base at now + tick phase.
void AvrChip::cold_reset() {
  std::vector<uint8_t> ee(avr_->e2end + 1);
  avr_eeprom_desc_t desc{ee.data(), 0, static_cast<uint32_t>(ee.size())};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  g_cold_reset = true;
  avr_reset(avr_);
  g_cold_reset = false;
  desc = avr_eeprom_desc_t{ee.data(), 0, static_cast<uint32_t>(ee.size())};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &desc);
  avr_->cycle = 0;
  avr_->state = cpu_Running;
  sleep_cycles_ = 0;
  lowest_stack_seen_ = 0;
  stack_folded_at_ = 0;
  time_base_ = scheduler_.now() + tick_phase_;
  ++epoch_;
  console_output_.clear();
  console_line_free_ = 0;
  after_reset();
  for (uint8_t ch = 0; ch < 8; ++ch)
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + ch), analog_mv_[ch]);
  for (const InputPin& p : input_pins_) apply_input_pins(p.port);
}

// After any reset (cold or watchdog): USART registers at their reset values
// (simavr's UART reset sets TXEN "to allow printf"), the model idle, the free
// RAM painted for the high-water scan.
void AvrChip::after_reset() {
  // simavr 1.6 holds a low-level external interrupt (the reset default,
  // ISC = 00) "strictly": while INTn's pin is low it polls the pin every
  // cycle, enabled or not. INT0 is PD2 on the ATmega8, the bus direction
  // pin, low whenever the board listens: half of a robot's run went there.
  // No firmware here enables INT0-7; should one use a level interrupt, it
  // would still be raised on the pin's falling edge. simavr's reset turns
  // the polling on again, so this follows every reset.
  for (uint8_t i = 0; i < EXTINT_COUNT; ++i) avr_extint_set_strict_lvl_trig(avr_, i, 0);
  avr_->data[uart_->r_ucsra] = kUdre;
  avr_->data[uart_->r_ucsrb] = 0;
  avr_->data[uart_->ubrrl.reg] = 0;
  avr_->data[uart_->ubrrh.reg] = 0;
  ucsrc_ = 0x86;  // URSEL, UCSZ1:0 = 8 bits (ATmega8 datasheet, UCSRC initial value)
  avr_cycle_timer_cancel(avr_, &AvrChip::shift_done_timer, this);
  shift_busy_ = false;
  tx_buffer_full_ = false;
  rx_fifo_.clear();
  data_overrun_ = false;
  baud_origin_cycle_ = avr_->cycle;
  paint_stack();
}

void AvrChip::console_output_hook(avr_irq_t*, uint32_t value, void* param) {
  static_cast<AvrChip*>(param)->console_output_.push_back(static_cast<char>(value & 0xFF));
}

// A typed byte enters simavr's receive FIFO at its stop bit (simavr then
// raises RXC a frame later again, and drops it while RXEN1 is off).
bool AvrChip::console_type(uint8_t byte) {
  if (!powered_ || !console_uart_) return false;
  const Time frame = kBitsPerFrame * mcu::host::kS / static_cast<Time>(mcu::console::kActualBaud);
  const Time start = std::max(scheduler_.now(), console_line_free_);
  console_line_free_ = start + frame;
  uint32_t epoch = epoch_;
  scheduler_.at(start + frame, [this, epoch, byte] {
    if (epoch != epoch_ || !powered_) return;
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('1'), UART_IRQ_INPUT), byte);
  });
  return true;
}

void AvrChip::paint_stack() {
  // The reset handler has set SP to RAMEND and nothing has run yet.
  for (uint32_t a = stack_paint_start_; a <= ram_end_; ++a) avr_->data[a] = kStackPaint;
}

uint16_t AvrChip::stack_high_water() const {
  uint32_t a = stack_paint_start_;
  while (a <= ram_end_ && avr_->data[a] == kStackPaint) ++a;
  int used = static_cast<int>(ram_end_) + 1 - static_cast<int>(a);
  return static_cast<uint16_t>(std::max<int>(used, lowest_stack_seen_));
}

uint64_t AvrChip::cycles() const { return powered_ ? avr_->cycle : 0; }

Time AvrChip::local_time() const { return time_base_ + static_cast<Time>(avr_->cycle) * kCycle; }

uint8_t AvrChip::data(uint16_t address) const { return address <= avr_->ramend ? avr_->data[address] : 0; }

void AvrChip::advance_to(Time until) {
  if (!powered_ || until <= time_base_) return;
  uint64_t target = static_cast<uint64_t>((until - time_base_) / kCycle);
  while (powered_ && avr_->cycle < target) {
    // A timer one cycle short of the target: simavr's sleep ends one cycle
    // after the next timer (sim_avr.c: cycle += 1 + sleep). One cycle short
    // already: a timer now.
    if (avr_cycle_timer_status(avr_, &AvrChip::horizon_timer, this) == 0)
      avr_cycle_timer_register(avr_, target - 1 > avr_->cycle ? target - 1 - avr_->cycle : 0, &AvrChip::horizon_timer,
                               this);
    uint32_t resets_before = g_resets_seen;
    int state = avr_run(avr_);
    if (g_resets_seen != resets_before) {
      ++watchdog_resets_;
      stack_folded_at_ = avr_->cycle;
      after_reset();
    }
    if (state == cpu_Done || state == cpu_Crashed) {
      // Sleeping with interrupts off or a crash: the chip is dead until power-on.
      power_off();
      break;
    }
  }
  avr_cycle_timer_cancel(avr_, &AvrChip::horizon_timer, this);
  // avr_reset() zeroes RAM, so a watchdog reset would lose the mark: keep
  // it every millisecond (a reset loses at most the last one).
  if (powered_ && avr_->cycle >= stack_folded_at_ + kCpuHz / 1000) {
    stack_folded_at_ = avr_->cycle;
    lowest_stack_seen_ = stack_high_water();
  }
}

// simavr 1.6 (sim_avr.c, avr_callback_run_raw) calls this, then adds
// 1 + how_long cycles and only then services interrupts, even one already
// pending when `sleep` ran. The chip wakes at once instead (datasheet
// "Sleep Modes": an enabled interrupt wakes the MCU): the `sei; sleep` of
// mcu::idle() meets a pending interrupt whenever one came in its critical
// section, and skipping would delay the answer to a packet by up to a slice.
void AvrChip::sleep_hook(avr_t* avr, uint64_t how_long) {
  if (avr_has_pending_interrupts(avr)) {
    avr->cycle -= how_long;  // net: the one cycle of the sleep instruction
    return;
  }
  chip_of(avr)->sleep_cycles_ += 1 + how_long;
}

// Fires again every cycle until advance_to() cancels it: an instruction that
// takes the core past the first firing must not leave a SLEEP right after it
// to run on to the next real timer (hundreds of microseconds past bytes due).
uint64_t AvrChip::horizon_timer(avr_t*, uint64_t when, void*) { return when + 1; }

void AvrChip::set_analog(uint8_t channel, uint16_t value) {
  if (channel >= 8) return;
  advance_to(scheduler_.now());
  if (value > 1023) value = 1023;
  // simavr converts mV x 1023 / Vref (avr_adc.c); the smallest mV that
  // converts back to `value` makes the AVR read exactly the given count.
  uint32_t mv = (static_cast<uint32_t>(value) * 5000 + 1022) / 1023;
  analog_mv_[channel] = static_cast<uint16_t>(mv);
  avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel), mv);
}

mcu::host::PwmOutput AvrChip::pwm(uint8_t channel) const {
  mcu::host::PwmOutput out;
  if (!powered_) return out;
  // OC1A/OC1B pins: PB1/PB2 on the ATmega8, PB5/PB6 on the ATmega128.
  bool mega8 = mcu_name_ == "atmega8";
  uint8_t bit = static_cast<uint8_t>((channel & 1) == 0 ? (mega8 ? 1 : 5) : (mega8 ? 2 : 6));
  // DDRB and PORTB straight from the data space (0x37, 0x38 on both parts):
  // a model reads them every physics step, and simavr's ioctl searches
  // every peripheral for its code (a fifth of a robot's run).
  uint8_t ddr = avr_->data[kDdrb], port = avr_->data[kPortb];
  if (!(ddr & (1u << bit))) return out;  // input: the half-bridge is released
  out.driven = true;
  uint8_t com = (channel & 1) == 0 ? kCom1a1 : kCom1b1;
  if (avr_->data[kTccr1a] & com) {
    uint16_t lo = (channel & 1) == 0 ? kOcr1al : kOcr1bl;
    uint16_t ocr = static_cast<uint16_t>((avr_->data[lo] | avr_->data[lo + 1] << 8) & 0x3FF);
    // Fast PWM, TOP 0x3FF, non-inverting: high from BOTTOM through the match.
    out.duty = static_cast<double>(ocr + 1) / 1024.0;
  } else {
    out.duty = (port & (1u << bit)) ? 1.0 : 0.0;
  }
  return out;
}

void AvrChip::set_input_pin(char port, uint8_t bit, bool level) {
  if (bit > 7) return;
  advance_to(scheduler_.now());
  bool known = false;
  for (InputPin& p : input_pins_) {
    if (p.port == port && p.bit == bit) {
      p.level = level;
      known = true;
    }
  }
  if (!known) input_pins_.push_back({port, bit, level});
  apply_input_pins(port);
}

// simavr re-derives an input pin from PORT (the pull-up) at every PORT or
// DDR write; only its "external" drive survives those, so the levels go
// there (AVR_IOCTL_IOPORT_SET_EXTERNAL, a whole port at once), and to the
// pin's IRQ for at once.
void AvrChip::apply_input_pins(char port) {
  avr_ioport_external_t external{};
  external.name = static_cast<unsigned long>(port) & 0x7F;
  for (const InputPin& p : input_pins_) {
    if (p.port != port) continue;
    external.mask |= 1u << p.bit;
    if (p.level) external.value |= 1u << p.bit;
  }
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL(port), &external);
  for (const InputPin& p : input_pins_) {
    if (p.port != port) continue;
    avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), p.bit);
    if (!irq) continue;
    // simavr drops a raise of the value the IRQ holds already, but a reset
    // cleared PINx under it: make the raise go through.
    irq->value = p.level ? 0 : 1;
    avr_raise_irq(irq, p.level ? 1 : 0);
  }
}

bool AvrChip::pin(char port, uint8_t bit) const {
  if (!powered_ || bit > 7) return false;
  avr_ioport_state_t st{};
  if (avr_ioctl(avr_, AVR_IOCTL_IOPORT_GETSTATE(port), &st) != 0) return false;
  return (st.port & st.ddr & (1u << bit)) != 0;
}

uint8_t AvrChip::eeprom(uint16_t address) const {
  if (address > avr_->e2end) return 0xFF;
  uint8_t b = 0xFF;
  avr_eeprom_desc_t desc{&b, address, 1};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  return b;
}

bool AvrChip::load_eeprom(const std::vector<uint8_t>& image) {
  if (powered_ || image.size() > avr_->e2end + 1u) return false;
  std::vector<uint8_t> copy = image;
  avr_eeprom_desc_t desc{copy.data(), 0, static_cast<uint32_t>(copy.size())};
  // simavr 1.6's EEPROM ioctl reports -1 even when it has copied the image:
  // check by reading it back instead.
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &desc);
  std::vector<uint8_t> back(image.size());
  desc = avr_eeprom_desc_t{back.data(), 0, static_cast<uint32_t>(back.size())};
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
  return back == image;
}

std::string AvrChip::debug_state() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "cycle %llu pc %04x state %d I %d int_state %d | UCSRA %02x UCSRB %02x pending rxc %d udre %d txc %d | "
                "shift %d buf %d rx %zu",
                static_cast<unsigned long long>(avr_->cycle), avr_->pc, avr_->state, avr_->sreg[7], avr_->interrupt_state,
                avr_->data[uart_->r_ucsra], avr_->data[uart_->r_ucsrb], uart_->rxc.pending, uart_->udrc.pending,
                uart_->txc.pending, shift_busy_, tx_buffer_full_, rx_fifo_.size());
  return buf;
}

// --- the USART ---

uint32_t AvrChip::cycles_per_bit() const {
  uint32_t ubrr = avr_->data[uart_->ubrrl.reg] | (avr_->data[uart_->ubrrh.reg] & 0x0F) << 8;
  bool u2x = (avr_->data[uart_->r_ucsra] & kU2x) != 0;
  return (ubrr + 1) * (u2x ? 8 : 16);  // datasheet table 60: fosc / (8 or 16 x (UBRR + 1))
}

bool AvrChip::receiving() const { return powered_ && (avr_->data[uart_->r_ucsrb] & kRxen) != 0; }

void AvrChip::update_interrupts() {
  request_if_level(avr_, uart_->rxc);
  request_if_level(avr_, uart_->udrc);
  request_if_level(avr_, uart_->txc);
}

void AvrChip::flush_receiver() {
  rx_fifo_.clear();
  data_overrun_ = false;
  drop_flag(avr_, uart_->rxc);
}

void AvrChip::start_frame(uint64_t start_cycle, uint8_t byte) {
  uint32_t cpb = cycles_per_bit();
  shift_busy_ = true;
  shift_busy_until_ = start_cycle + static_cast<uint64_t>(kBitsPerFrame) * cpb;
  avr_cycle_timer_register(avr_, shift_busy_until_ - avr_->cycle, &AvrChip::shift_done_timer, this);
  Time start = time_base_ + static_cast<Time>(start_cycle) * kCycle;
  Time bit_time = static_cast<Time>(cpb) * kCycle;
  uint32_t epoch = epoch_;
  scheduler_.at(start, [this, epoch, start, byte, bit_time] {
    if (epoch != epoch_ || !line_) return;
    if (start - last_frame_start_ < kBitsPerFrame * last_frame_bit_time_) ++tx_spacing_violations_;
    last_frame_start_ = start;
    last_frame_bit_time_ = bit_time;
    ++frames_sent_;
    line_->begin_frame(*this, byte, bit_time);
  });
}

// The stop bit of the frame in the shift register ends: the buffered byte
// starts at once, else the transmitter is done (TXC).
uint64_t AvrChip::shift_done_timer(avr_t* avr, uint64_t when, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  c->shift_busy_ = false;
  if (c->tx_buffer_full_) {
    c->tx_buffer_full_ = false;
    c->start_frame(when, c->tx_buffer_);
    avr_raise_interrupt(avr, &c->uart_->udrc);
  } else {
    avr_raise_interrupt(avr, &c->uart_->txc);
  }
  return 0;
}

void AvrChip::write_udr(avr_t* avr, uint16_t, uint8_t v, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  if (!(avr->data[c->uart_->r_ucsrb] & kTxen)) return;
  // The write lands at the end of the (one-cycle) OUT instruction.
  uint64_t now = avr->cycle + 1;
  if (!c->shift_busy_) {
    // Idle: straight into the shift register; the start bit waits for the
    // next transmit clock edge, the baud generator counting since the last
    // UBRRL write (datasheet 19.3, "Internal Clock Generation").
    uint64_t cpb = c->cycles_per_bit();
    uint64_t since = now - c->baud_origin_cycle_;
    uint64_t start = c->baud_origin_cycle_ + (since + cpb - 1) / cpb * cpb;
    c->start_frame(start, v);
    // UDRE stays set: a level request, so an enabled UDRE interrupt fires
    // again (simavr only queues it on a raise).
    request_if_level(avr, c->uart_->udrc);
  } else if (!c->tx_buffer_full_) {
    c->tx_buffer_full_ = true;
    c->tx_buffer_ = v;
    drop_flag(avr, c->uart_->udrc);
  }
  // else: UDRE was clear, the write is ignored (datasheet 19.5.1).
}

uint8_t AvrChip::read_udr(avr_t* avr, uint16_t addr, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  if (c->rx_fifo_.empty()) return avr->data[addr];
  RxEntry e = c->rx_fifo_.front();
  c->rx_fifo_.erase(c->rx_fifo_.begin());
  avr->data[addr] = e.byte;
  c->data_overrun_ = false;
  if (c->rx_fifo_.empty()) drop_flag(avr, c->uart_->rxc);
  else request_if_level(avr, c->uart_->rxc);
  return e.byte;
}

uint8_t AvrChip::read_ucsra(avr_t* avr, uint16_t addr, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  uint8_t v = static_cast<uint8_t>(bits_of(avr, addr) & ~(kFe | kDor));
  if (!c->rx_fifo_.empty() && c->rx_fifo_.front().framing_error) v |= kFe;
  if (c->data_overrun_) v |= kDor;
  return v;
}

void AvrChip::write_ucsra(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  // Only U2X and MPCM are writable; TXC is cleared by writing a one.
  avr->data[addr] = static_cast<uint8_t>((avr->data[addr] & ~0x03) | (v & 0x03));
  if (v & kTxc) {
    avr_clear_interrupt(avr, &c->uart_->txc);
    avr_regbit_clear(avr, c->uart_->txc.raised);
  }
}

void AvrChip::write_ucsrb(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  uint8_t old = avr->data[addr];
  avr->data[addr] = static_cast<uint8_t>((v & ~kRxb8) | (old & kRxb8));
  // Disabling the receiver flushes its buffer (datasheet 19.7.4).
  if ((old & kRxen) && !(v & kRxen)) c->flush_receiver();
  c->update_interrupts();
}

void AvrChip::write_ubrrl(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  avr->data[addr] = v;
  c->baud_origin_cycle_ = avr->cycle + 1;  // "writing UBRRL ... immediate update of the baud rate prescaler"
}

// ATmega8: UBRRH and UCSRC share an address; URSEL (bit 7) picks UCSRC.
void AvrChip::write_ubrrh_ucsrc(avr_t* avr, uint16_t addr, uint8_t v, void* param) {
  AvrChip* c = static_cast<AvrChip*>(param);
  bool shared = c->uart_->r_ucsrc == c->uart_->ubrrh.reg;
  if (addr == c->uart_->ubrrh.reg && !(shared && (v & kUrsel))) avr->data[addr] = v & 0x0F;
  else c->ucsrc_ = v;
}

void AvrChip::frame_received(uint8_t byte, bool ok) {
  Time now = scheduler_.now();
  advance_to(now);
  if (local_time() > now + 4 * kCycle) ++late_inputs_;
  if (!receiving()) return;
  ++frames_received_;
  if (rx_fifo_.size() >= 2) {
    // Two bytes unread and a third complete: data overrun (datasheet 19.7.4).
    data_overrun_ = true;
    ++overruns_;
    return;
  }
  rx_fifo_.push_back(RxEntry{byte, !ok});
  avr_raise_interrupt(avr_, &uart_->rxc);  // RXC set now, at the end of the stop bit
}

std::unique_ptr<mcu::host::Chip> make_avr_chip(Scheduler& scheduler, const std::string& elf_path, std::string name,
                                               Time tick_phase) {
  return std::make_unique<AvrChip>(scheduler, elf_path, std::move(name), tick_phase);
}

}  // namespace simavr
}  // namespace host
