// The slave side of Protocol 1.0 over a device's control table.
//
// receive() runs in the UART receive interrupt: it parses, and at a packet's
// last byte executes the instruction and starts the answer, so the answer can
// leave within microseconds (thesis 3.2.4; e-manual: return delay 0). What
// takes longer (EEPROM writes, a baud change after the answer has gone out)
// is left as events for the main loop (service(), or take_events()).
//
// Table is the device's control-table type (see servo_fw/control_table.hpp):
//   kSize, kEepromSize, kRegisteredAddress, kLockAddress, kLockedFirst,
//   kLockedLast, registers() and byte_map() in flash,
//   check_write(regs, address, data, count) -> extra error bits for the
//   device's own rules (a write answered with kRangeError is not applied),
//   optionally register_conditions(regs) -> alarm bits that follow from register values
//   alone (the servo's goal outside its angle limits): kept current from the
//   moment a write changes them, so the answer to that write reports them.
//   The sizes and the answer path are the table's too, with the family's
//   defaults when it names none (a small slave, the vision module, sets them):
//   kMaxParams (parameters one packet may store: the RX buffer),
//   kMaxReadLength (data bytes one answer holds: the TX buffer),
//   kArmedAnswers (false: no zero-delay answers armed before the checksum,
//   the answer starts once the packet is in), kSkipForeign (true: the rest
//   of a packet for another ID is dropped in the UART's receive interrupt,
//   mcu::uart::skip, not parsed; the AVR image builds with MCU_UART_SKIP), and
//   read_into(regs, address, count, out): copies a READ's bytes to `out`
//   itself (default: from regs), so a device can show memory of its own
//   through a window (a read-only block register) without a copy in the
//   table; kStorageSize (default kSize) is then the bytes of regs kept, the
//   registers below the window.
#pragma once
#include <stdint.h>
#include <string.h>
#include "../hal/system.hpp"
#include "../hal/uart.hpp"
#include "parser.hpp"
#include "protocol.hpp"
#include "table.hpp"

namespace dxl {

static_assert(mcu::uart::kArmLifetimeTicks < kInterByteTimeoutTicks,
              "an armed answer must lapse before the parser drops its packet");

// Addresses every Protocol 1.0 device shares.
enum CommonAddress : uint8_t {
  kIdAddress = 3,
  kBaudRateAddress = 4,
  kReturnDelayAddress = 5,
  kStatusReturnLevelAddress = 16,
};

enum SlaveEvent : uint8_t {
  kEepromChanged = 1 << 0,  // the EEPROM area changed: persist it
  kBaudChanged = 1 << 1,    // apply the new baud rate once the answer is out
  kFactoryReset = 1 << 2,   // RESET ran: every register is back to its default
  kWritten = 1 << 3,        // some register was written
};

// The value a register will have after a write of `count` bytes at `address`.
inline uint16_t value_after_write(const uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count,
                                  uint8_t reg_address, uint8_t reg_size) {
  uint8_t bytes[2] = {regs[reg_address], reg_size == 2 ? regs[reg_address + 1] : uint8_t(0)};
  for (uint8_t b = 0; b < reg_size && b < 2; ++b) {  // tables hold 1- or 2-byte registers
    uint8_t a = static_cast<uint8_t>(reg_address + b);
    if (a >= address && a < address + count) bytes[b] = data[a - address];
  }
  return static_cast<uint16_t>(bytes[0] | (bytes[1] << 8));
}

// Table::register_conditions is optional: tables without one report none.
template <class T>
auto conditions_of(const uint8_t* regs, int) -> decltype(T::register_conditions(regs)) {
  return T::register_conditions(regs);
}
template <class T>
uint8_t conditions_of(const uint8_t*, long) {
  return 0;
}

// The optional members above, or their defaults.
template <class T>
constexpr auto max_params_of(int) -> decltype(uint8_t(T::kMaxParams)) {
  return T::kMaxParams;
}
template <class T>
constexpr uint8_t max_params_of(long) {
  return kMaxParams;
}
template <class T>
constexpr auto max_read_of(int) -> decltype(uint8_t(T::kMaxReadLength)) {
  return T::kMaxReadLength;
}
template <class T>
constexpr uint8_t max_read_of(long) {
  return kMaxReadLength;
}
template <class T>
constexpr auto armed_answers_of(int) -> decltype(bool(T::kArmedAnswers)) {
  return T::kArmedAnswers;
}
template <class T>
constexpr bool armed_answers_of(long) {
  return true;
}
template <class T>
auto read_into_of(const uint8_t* regs, uint8_t address, uint8_t count, uint8_t* out, int)
    -> decltype(T::read_into(regs, address, count, out), bool()) {
  T::read_into(regs, address, count, out);
  return true;
}
template <class T>
constexpr bool read_into_of(const uint8_t*, uint8_t, uint8_t, uint8_t*, long) {
  return false;  // the answer copies from regs
}
template <class T>
constexpr auto has_read_into(int) -> decltype(T::read_into(nullptr, 0, 0, nullptr), bool()) {
  return true;
}
template <class T>
constexpr bool has_read_into(long) {
  return false;
}
template <class T>
constexpr auto skip_foreign_of(int) -> decltype(bool(T::kSkipForeign)) {
  return T::kSkipForeign;
}
template <class T>
constexpr bool skip_foreign_of(long) {
  return false;
}
template <class T>
constexpr auto storage_size_of(int) -> decltype(uint8_t(T::kStorageSize)) {
  return T::kStorageSize;
}
template <class T>
constexpr uint8_t storage_size_of(long) {
  return T::kSize;
}

// A small slave's option (table.hpp ByteRanges, DefaultImage): the table's
// byte_ranges() and default_image() in flash, so the write path checks a
// write byte by byte and the factory defaults come from an image, with no
// byte map and no kRegisters in the image (some 500 B of the vision
// module's flash). Other tables keep the register-by-register code below.
template <class T>
constexpr auto has_byte_ranges(int) -> decltype(T::byte_ranges(), T::default_image(), bool()) {
  return true;
}
template <class T>
constexpr bool has_byte_ranges(long) {
  return false;
}
// A write's values against byte_ranges(): kRangeError or 0.
template <class T>
auto check_byte_ranges(uint8_t address, const uint8_t* data, uint8_t count, int)
    -> decltype(T::byte_ranges(), uint8_t()) {
  const uint8_t* ranges = T::byte_ranges();
  for (uint8_t i = 0; i < count; ++i) {
    uint8_t a = static_cast<uint8_t>(address + i);
    if (a >= T::kByteRangesSize) return kRangeError;
    uint8_t v = data[i];
    if (v < mcu::flash_read(&ranges[2 * a]) || v > mcu::flash_read(&ranges[2 * a + 1])) return kRangeError;
  }
  return 0;
}
template <class T>
uint8_t check_byte_ranges(uint8_t, const uint8_t*, uint8_t, long) {
  return 0;  // not called: the table has no byte_ranges()
}
// The factory defaults from default_image(): each byte of the EEPROM area
// and each writable one (a non-empty range).
template <class T>
auto defaults_from_image(uint8_t* regs, int) -> decltype(T::default_image(), T::byte_ranges(), void()) {
  const uint8_t* image = T::default_image();
  const uint8_t* ranges = T::byte_ranges();
  for (uint8_t a = 0; a < T::kByteRangesSize; ++a, ranges += 2)
    if (a < T::kEepromSize || mcu::flash_read(&ranges[0]) <= mcu::flash_read(&ranges[1]))
      regs[a] = mcu::flash_read(&image[a]);
}
template <class T>
void defaults_from_image(uint8_t*, long) {}  // not called

// A slave whose table sets kSkipForeign has its parser skip the rest of a
// packet for another device in the UART's receive interrupt (a few cycles a
// byte, mcu::uart::skip: LEN bytes, or until the skip lapses).
struct UartSkip {
  static constexpr bool kSkips = true;
  static void skip(uint8_t count) { mcu::uart::skip(count); }
  static void skip_blocks(uint8_t count, uint8_t left, uint8_t own_id) { mcu::uart::skip_blocks(count, left, own_id); }
  static uint8_t skipped_sum() { return mcu::uart::skipped_sum(); }
  static uint8_t skipped_left() { return mcu::uart::skipped_left(); }
};

template <bool On>
struct SkipPolicy {
  using type = FollowForeign;
};
template <>
struct SkipPolicy<true> {
  using type = UartSkip;
};

template <class Table>
class Slave {
 public:
  static constexpr uint8_t kSize = Table::kSize;
  static constexpr uint8_t kMaxParams = max_params_of<Table>(0);
  static constexpr uint8_t kMaxReadLength = max_read_of<Table>(0);
  static constexpr bool kArmedAnswers = armed_answers_of<Table>(0);
  static_assert(kMaxParams >= 3 && kMaxParams <= ::dxl::kMaxParams, "a WRITE of one register must fit");
  static_assert(kMaxReadLength >= 2 && kMaxReadLength <= ::dxl::kMaxReadLength, "a READ of a word must fit");
  static constexpr uint8_t kStorageSize = storage_size_of<Table>(0);
  static_assert(kStorageSize <= kSize && kStorageSize > kStatusReturnLevelAddress, "the common part is stored");
  static_assert(kStorageSize == kSize || has_read_into<Table>(0), "what is not stored is read by read_into");
  static constexpr bool kSkipForeign = skip_foreign_of<Table>(0);
  using Parser = BasicParser<kMaxParams, typename SkipPolicy<kSkipForeign>::type>;
  using Packet = typename Parser::Packet;

  // Every setting to its factory default. Read-only RAM registers are
  // measurements (present position, voltage...) and keep their values.
  void factory_defaults() {
    if (has_byte_ranges<Table>(0)) {
      defaults_from_image<Table>(regs_, 0);
      return;
    }
    factory_defaults_by_register();
  }
  // The same from the registers, whatever the table (the tests compare).
  void factory_defaults_by_register() {
    for (uint8_t i = 0; i < Table::kRegisterCount; ++i) {
      Register r = mcu::flash_read(&Table::registers()[i]);
      if (!(r.flags & (kWritable | kEeprom))) continue;
      regs_[r.address] = static_cast<uint8_t>(r.initial);
      if (r.size == 2) regs_[r.address + 1] = static_cast<uint8_t>(r.initial >> 8);
    }
  }

  void init() {
    memset(regs_, 0, sizeof regs_);
    factory_defaults();
    parser_.reset();
    events_ = 0;
    baud_pending_ = false;
    answer_armed_ = false;
    alarm_errors_ = 0;
    register_alarms_ = conditions_of<Table>(regs_, 0);
    tx_[0] = kHeader;
    tx_[1] = kHeader;
  }

  // From the UART receive entry point (interrupt context, interrupts on);
  // `now` is mcu::clock::ticks(). True when the byte completed a packet
  // that left events for the main loop.
  bool receive(uint8_t byte, uint16_t now) {
    if (!kArmedAnswers) {  // answered once the packet is in (transmit(), from its checksum's interrupt)
      typename Parser::Result got = parser_.feed(byte, now, regs_[kIdAddress]);
      if (got == Parser::kNothing) return false;
      // A function of its own, its fields off a pointer (ldd, std: flash);
      // the packet's cycles are not counted here (no armed answer).
      Slave* self = this;
#if defined(__AVR__)
      asm("" : "+r"(self));
#endif
      self->execute_apart(got == Parser::kBadChecksum);
      return events_ != 0;
    }
    bool armed = answer_armed_;
    answer_armed_ = false;
    typename Parser::Result result = parser_.feed(byte, now, regs_[kIdAddress]);
    if (result == Parser::kNothing) {
      if (!parser_.near_end()) {
        // Up to the instruction: off the answer's critical bytes. Others'
        // packets (a SYNC_WRITE of every joint) give way to a pending tick.
        mcu::uart::keep_burst(parser_.may_answer());
        return false;
      }
      if (parser_.awaiting_checksum()) {
        if (armed) complete_armed_header(parser_.packet());
        else arm_answer(parser_.packet());
      } else if (parser_.awaiting_last_parameter()) {
        arm_read(parser_.packet());
      }
      return false;
    }
    mcu::uart::keep_burst(true);  // the next packet's header: not known yet
    // Only this byte, matching the armed checksum, can have started the UART
    // since it was armed (idle then): busy() means the answer is on its way.
    execute(parser_.packet(), result == Parser::kBadChecksum, armed && mcu::uart::busy());
    return events_ != 0;
  }

  // The receive path's bottom half found nothing queued (interrupts off;
  // a table with kSkipForeign, MCU_FIRMWARE's App::on_uart_idle): with the
  // parser between packets the UART's receive interrupt finds the next
  // header itself (mcu::uart::hunt) and hands on the ID of a packet for
  // this device (or broadcast), the parser waiting for it (hunted); true
  // is returned.
  bool hunt() {
    if (!kSkipForeign || !parser_.between_packets()) return false;
    parser_.hunted();  // the UART hands on a packet from its ID
    mcu::uart::hunt(regs_[kIdAddress]);
    return true;
  }

  // Bytes were lost on the way in (the receiver was not served in time):
  // the packet in progress, if any, is dropped, so a cut packet never
  // reaches execute() with other bytes in its place.
  void resync() {
    mcu::CriticalSection cs;
    parser_.reset();
  }

  // --- for the device's main loop ---
  uint8_t* registers() { return regs_; }
  const uint8_t* registers() const { return regs_; }
  uint8_t byte(uint8_t address) const { return regs_[address]; }
  // 16-bit registers are read and written whole, safe against the interrupt.
  uint16_t word(uint8_t address) const {
    mcu::CriticalSection cs;
    return static_cast<uint16_t>(regs_[address] | (regs_[address + 1] << 8));
  }
  void set_byte(uint8_t address, uint8_t value) { regs_[address] = value; }
  void set_word(uint8_t address, uint16_t value) {
    mcu::CriticalSection cs;
    regs_[address] = static_cast<uint8_t>(value);
    regs_[address + 1] = static_cast<uint8_t>(value >> 8);
  }
  // Conditions reported in every status packet (voltage, angle limit,
  // overheating, overload), kept current by the device.
  void set_alarm_errors(uint8_t bits) { alarm_errors_ = bits; }
  uint8_t take_events() {
    mcu::CriticalSection cs;
    uint8_t e = events_;
    events_ = 0;
    return e;
  }
  // The main loop's share of the protocol, once a pass: takes the events
  // and applies a new baud rate once the answer to the write that set it has
  // gone out (at the old rate). Returns the events for the device.
  uint8_t service() {
    uint8_t events = take_events();
    if (events & kBaudChanged) baud_pending_ = true;
    if (baud_pending_ && !mcu::uart::busy()) {
      mcu::uart::set_baud(regs_[kBaudRateAddress]);
      baud_pending_ = false;
    }
    return events;
  }

  // The one write path: checks access, lock, range and the device's rules
  // for every byte, then applies all of it or nothing (nothing at all when
  // !apply: REG_WRITE checks before it stores). Returns error bits.
  uint8_t write(uint8_t address, const uint8_t* data, uint8_t count, bool apply = true) {
    if (count == 0) return kInstructionError;
    if (address >= kSize || count > kSize - address) return kRangeError;
    uint8_t last = static_cast<uint8_t>(address + count - 1);
    if (Table::kLockAddress != kNoRegister && regs_[Table::kLockAddress] != 0 &&
        (address < Table::kLockedFirst || last > Table::kLockedLast)) {
      return kRangeError;
    }
    if (has_byte_ranges<Table>(0)) {
      if (check_byte_ranges<Table>(address, data, count, 0)) return kRangeError;
    } else if (check_by_register(address, data, count)) {
      return kRangeError;
    }
    uint8_t errors = Table::check_write(regs_, address, data, count);
    if ((errors & kRangeError) || !apply) return errors;
    memcpy(&regs_[address], data, count);
    register_alarms_ = conditions_of<Table>(regs_, 0);
    uint8_t events = kWritten;
    if (address < Table::kEepromSize) events |= kEepromChanged;
    if (address <= kBaudRateAddress && last >= kBaudRateAddress) events |= kBaudChanged;
    events_ |= events;
    return errors;
  }

 public:
  // The write path's check register by register through the byte map (any
  // table; the tests compare it with byte_ranges()'s): kRangeError or 0.
  uint8_t check_by_register(uint8_t address, const uint8_t* data, uint8_t count) const {
    uint8_t last = static_cast<uint8_t>(address + count - 1);
    const uint8_t* map = Table::byte_map();
    for (uint8_t a = address; a <= last;) {
      uint8_t index = mcu::flash_read(&map[a]);
      if (index == kNoRegister) return kRangeError;
      Register r = mcu::flash_read(&Table::registers()[index]);
      if (!(r.flags & kWritable)) return kRangeError;
      uint16_t v = value_after_write(regs_, address, data, count, r.address, r.size);
      if (v < r.min || v > r.max) return kRangeError;
      a = static_cast<uint8_t>(r.address + r.size);
      if (a == 0) break;  // the table ends at 255
    }
    return 0;
  }

 private:
  // Whether `p` is answered, with the settings the instruction found (a
  // checksum error is answered as its instruction would be).
  bool answered(const Packet& p) const {
    uint8_t needed_level = p.instruction == kPing ? kReturnPingOnly
                           : p.instruction == kRead ? kReturnPingAndRead
                                                     : kReturnAll;
    return p.id != kBroadcastId && p.instruction != kSyncWrite &&
           regs_[kStatusReturnLevelAddress] >= needed_level;
  }

  // Data bytes in the answer to `p`, a READ's count when it is valid; else
  // 0 with its error bits in `errors`.
  uint8_t answer_length(const Packet& p, uint8_t& errors) const {
    if (p.instruction != kRead) return 0;
    if (p.param_count != 2 || p.overflow) errors = kInstructionError;
    else if (p.params[1] == 0 || p.params[1] > kMaxReadLength || p.params[0] >= kSize ||
             p.params[1] > kSize - p.params[0])
      errors = kRangeError;
    else return p.params[1];
    return 0;
  }

  // tx_[2..3] (ID, LEN) for an answer of `length` data bytes; tx_ not in use.
  void set_answer_header(uint8_t length) {
    tx_[2] = regs_[kIdAddress];
    tx_[3] = static_cast<uint8_t>(length + 2);
  }

  // All of `p` but its checksum is in, and at return delay 0 the answer's
  // header can leave the moment that checksum does: the UART's receive
  // interrupt starts it (a bad checksum starts nothing), and execute() builds
  // the rest. Runs while the checksum byte is on the wire.
  void arm_answer(const Packet& p) {
    if (regs_[kReturnDelayAddress] != 0 || !answered(p) || mcu::uart::busy()) return;
    uint8_t errors = 0;
    uint8_t length = answer_length(p, errors);
    set_answer_header(length);
    answer_armed_ = mcu::uart::transmit_on_byte(tx_, static_cast<uint8_t>(length + 6), 4, parser_.expected_checksum());
  }

  // A READ (a count still to come) is armed one byte earlier than
  // arm_answer() would, so the arm is in place before its checksum comes:
  // FF FF ID may leave, LEN follows from the count (complete_armed_header);
  // a READ that turns out invalid is answered with LEN 2.
  __attribute__((noinline)) void arm_read(const Packet& p) {
    // answered(p) for a READ, written out: answered() stays inlined where it was.
    if (p.instruction != kRead || p.param_count != 1 || regs_[kReturnDelayAddress] != 0 || p.id == kBroadcastId ||
        regs_[kStatusReturnLevelAddress] < kReturnPingAndRead || mcu::uart::busy())
      return;
    tx_[2] = regs_[kIdAddress];
    answer_armed_ = mcu::uart::transmit_on_two(tx_, 6, 3, parser_.sum());
  }

  // Armed by arm_read(), all of `p` but its checksum is in now: LEN is final
  // (the UART may be sending FF FF ID already, or holding at LEN).
  __attribute__((noinline)) void complete_armed_header(const Packet& p) {
    answer_armed_ = true;  // still armed, or started
    // answer_length(p) of this READ, written out (as for answered() above).
    uint8_t length = p.params[1];
    if (p.param_count != 2 || p.overflow || length == 0 || length > kMaxReadLength || p.params[0] >= kSize ||
        length > kSize - p.params[0])
      length = 0;
    tx_[3] = static_cast<uint8_t>(length + 2);
    mcu::uart::transmit_ready(4, static_cast<uint8_t>(length + 6));
  }

  __attribute__((noinline)) void execute_apart(bool bad_checksum) { execute(parser_.packet(), bad_checksum, false); }

  // The answer starts as soon as its length is known: header, ID and LEN
  // leave while the instruction executes; the error byte, data and checksum
  // follow once they are built (mcu::uart::transmit_ready). `started`: the
  // armed answer (arm_answer) is already going out.
  // Without armed answers the answer is built first and sent whole (the
  // UART then needs no transmit_ready: the vision module's image), with
  // the ID and return delay the instruction found, as here.
  void execute(const Packet& p, bool bad_checksum, bool started) {
    bool answer = started || (answered(p) && !mcu::uart::busy());  // still sending: tx_ is in use
    uint8_t errors = bad_checksum ? kChecksumError : 0;
    uint8_t length = bad_checksum ? 0 : answer_length(p, errors);  // data bytes in the answer
    uint8_t delay = kArmedAnswers ? 0 : regs_[kReturnDelayAddress];  // the one before the instruction
    if (answer && !started) {
      set_answer_header(length);
      if (kArmedAnswers) mcu::uart::transmit(tx_, static_cast<uint8_t>(length + 6), regs_[kReturnDelayAddress], 4);
    }
    if (!bad_checksum) errors |= run(p);
    if (answer) {
      const uint8_t* data = nullptr;
      if (length != 0) data = read_into_of<Table>(regs_, p.params[0], length, &tx_[5], 0) ? &tx_[5] : &regs_[p.params[0]];
      build_status(errors, data, length);
      if (kArmedAnswers) mcu::uart::transmit_ready(static_cast<uint8_t>(length + 6));
      else mcu::uart::transmit(tx_, static_cast<uint8_t>(length + 6), delay);
    }
  }

  // Executes everything but READ (whose data the answer copies); error bits.
  uint8_t run(const Packet& p) {
    switch (p.instruction) {
      case kPing:
        return p.param_count != 0 ? kInstructionError : 0;
      case kRead:
        return 0;
      case kWrite:
        if (p.overflow) return kRangeError;
        if (p.param_count < 2) return kInstructionError;
        return write(p.params[0], &p.params[1], static_cast<uint8_t>(p.param_count - 1));
      case kRegWrite:
        return register_write(p);
      case kAction:
        return action();
      case kReset:
        return factory_reset();
      case kSyncWrite:
        if (p.sync_includes_us && !p.overflow && p.param_count == 2 + p.params[1] && p.params[1] != 0)
          write(p.params[0], &p.params[2], p.params[1]);
        return 0;
      default:
        return kInstructionError;
    }
  }

  uint8_t register_write(const Packet& p) {
    if (Table::kRegisteredAddress == kNoRegister) return kInstructionError;
    if (p.overflow) return kRangeError;
    if (p.param_count < 2) return kInstructionError;
    uint8_t count = static_cast<uint8_t>(p.param_count - 1);
    uint8_t errors = write(p.params[0], &p.params[1], count, false);
    if (errors & (kRangeError | kInstructionError)) return errors;
    memcpy(registered_write_, p.params, p.param_count);
    registered_count_ = count;
    regs_[Table::kRegisteredAddress] = 1;
    return errors;
  }

  uint8_t action() {
    if (Table::kRegisteredAddress == kNoRegister || regs_[Table::kRegisteredAddress] == 0) return kInstructionError;
    regs_[Table::kRegisteredAddress] = 0;
    return write(registered_write_[0], &registered_write_[1], registered_count_);
  }

  uint8_t factory_reset() {
    if (Table::kLockAddress != kNoRegister && regs_[Table::kLockAddress] != 0) return kInstructionError;
    factory_defaults();
    register_alarms_ = conditions_of<Table>(regs_, 0);
    events_ |= kEepromChanged | kBaudChanged | kFactoryReset | kWritten;
    return 0;
  }

  // tx_[0..3] (header, ID, LEN) are final; the UART may be sending them.
  void build_status(uint8_t errors, const uint8_t* data, uint8_t length) {
    tx_[4] = static_cast<uint8_t>(errors | alarm_errors_ | register_alarms_);
    uint8_t sum = static_cast<uint8_t>(tx_[2] + tx_[3] + tx_[4]);
    for (uint8_t i = 0; i < length; ++i) {
      tx_[5 + i] = data[i];
      sum = static_cast<uint8_t>(sum + data[i]);
    }
    tx_[5 + length] = checksum_final(sum);
  }

  uint8_t regs_[kStorageSize];
  Parser parser_;
  static constexpr bool kHasRegWrite = Table::kRegisteredAddress != kNoRegister;
  uint8_t tx_[kMaxReadLength + 6];
  uint8_t registered_write_[kHasRegWrite ? kMaxParams : 1];  // REG_WRITE: address, data
  uint8_t registered_count_;
  uint8_t alarm_errors_;
  uint8_t register_alarms_;
  bool baud_pending_;
  bool answer_armed_;  // arm_answer() armed the UART for the next byte
  volatile uint8_t events_;
};

}  // namespace dxl
