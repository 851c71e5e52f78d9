// dxl::Slave over a small test table, on a simulated MCU on the virtual bus:
// every instruction, every error bit the core raises, status return levels,
// broadcast, return delay, lock and the one write path's all-or-nothing rule.
#include <gtest/gtest.h>

#include "support/packets.hpp"

#include <array>
#include <map>
#include <vector>

#include "host/bus/bus.hpp"
#include "host/bus/bus_master.hpp"
#include "mcu/dxl/slave.hpp"
#include "mcu/hal/clock.hpp"
#include "mcu/hal/uart.hpp"
#include "mcu/host/mcu.hpp"

namespace {

using mcu::host::kMs;
using mcu::host::kUs;
using mcu::host::Time;
using test::Bytes;

// A table with every kind of register the core knows: read-only words,
// reserved gaps (8-15, 17-19, 24), a lock over 20-22 and a device rule on 27.
#define TINY_TABLE(X)                                          \
  X(0, model_number, 2, R, EEPROM, 0x0102, 0, 0xFFFF)          \
  X(2, version, 1, R, EEPROM, 7, 0, 0xFF)                      \
  X(3, id, 1, RW, EEPROM, 1, 0, 253)                           \
  X(4, baud_rate, 1, RW, EEPROM, 1, 0, 254)                    \
  X(5, return_delay, 1, RW, EEPROM, 0, 0, 254)                 \
  X(6, limit, 2, RW, EEPROM, 100, 0, 1023)                     \
  X(16, status_return_level, 1, RW, EEPROM, 2, 0, 2)           \
  X(20, enable, 1, RW, RAM, 0, 0, 1)                           \
  X(21, value, 2, RW, RAM, 500, 0, 1000)                       \
  X(23, present, 1, R, RAM, 0x33, 0, 0xFF)                     \
  X(25, registered, 1, R, RAM, 0, 0, 1)                        \
  X(26, lock, 1, RW, RAM, 0, 0, 1)                             \
  X(27, special, 1, RW, RAM, 0, 0, 200)

namespace addr {
enum : uint8_t {
#define ADDRESS(a, name, size, access, area, initial, min, max) name = a,
  TINY_TABLE(ADDRESS)
#undef ADDRESS
};
}  // namespace addr

constexpr uint8_t kSpecialRangeValue = 13;  // the device rule rejects it: range error
constexpr uint8_t kSpecialAlarmValue = 99;  // the device rule accepts it with an angle-limit bit

struct TinyTable {
  static constexpr uint8_t kSize = 28;
  static constexpr uint8_t kEepromSize = 18;
  static constexpr uint8_t kRegisteredAddress = addr::registered;
  static constexpr uint8_t kLockAddress = addr::lock;
  static constexpr uint8_t kLockedFirst = 20;
  static constexpr uint8_t kLockedLast = 22;
  static constexpr uint16_t kEepromBase = 0;
  static const dxl::Register* registers() {
    using namespace dxl::def;
    static constexpr dxl::Register kRegisters[] = {
#define ROW(a, name, size, access, area, initial, min, max) {a, size, static_cast<uint8_t>(access | area), initial, min, max},
        TINY_TABLE(ROW)
#undef ROW
    };
    static_assert(dxl::table_is_well_formed(kRegisters, kSize, kEepromSize), "tiny table");
    return kRegisters;
  }
  static constexpr uint8_t kRegisterCount = 13;
  static const uint8_t* byte_map() {
    static const dxl::ByteMap<kSize> map = [] {
      dxl::ByteMap<kSize> m{};
      for (uint8_t a = 0; a < kSize; ++a) m.index[a] = dxl::kNoRegister;
      for (uint8_t i = 0; i < kRegisterCount; ++i)
        for (uint8_t b = 0; b < registers()[i].size; ++b) m.index[registers()[i].address + b] = i;
      return m;
    }();
    return map.index;
  }
  // Alarm bits that follow from register values alone: none here.
  static uint8_t register_conditions(const uint8_t*) { return 0; }
  static uint8_t check_write(const uint8_t* regs, uint8_t address, const uint8_t* data, uint8_t count) {
    uint16_t special = dxl::value_after_write(regs, address, data, count, addr::special, 1);
    bool written = address <= addr::special && address + count > addr::special;
    if (!written) return 0;
    if (special == kSpecialRangeValue) return dxl::kRangeError;
    if (special == kSpecialAlarmValue) return dxl::kAngleLimitError;
    return 0;
  }
};

// The device: a Slave over TinyTable, its baud change applied after the answer.
struct DeviceState {
  dxl::Slave<TinyTable> slave;
  uint8_t events_seen;
};

std::map<const mcu::host::Mcu*, DeviceState*>& device_states() {
  static std::map<const mcu::host::Mcu*, DeviceState*> states;
  return states;
}

struct DeviceApp {
  static DeviceState& state() { return mcu::instance<DeviceState>(); }
  static void init() {
    DeviceState& s = state();
    s.slave.init();
    device_states()[&mcu::host::Mcu::current()] = &s;
    mcu::clock::init();
    mcu::uart::init(s.slave.byte(addr::baud_rate));
  }
  static void poll() {
    DeviceState& s = state();
    s.events_seen |= s.slave.service();
  }
  static void on_uart_receive(uint8_t byte) { state().slave.receive(byte, mcu::clock::ticks()); }
};

const mcu::host::Firmware kDeviceFirmware = {"tiny_device", &DeviceApp::init, &DeviceApp::poll,
                                             &DeviceApp::on_uart_receive};

using test::instruction;
using test::status;
using test::sync_write;

class SlaveOnBus : public ::testing::Test {
 protected:
  SlaveOnBus() : bus(scheduler), port(scheduler, bus) {
    bus.listen([this](const host::Bus::Frame& f) { frames.push_back(f); });
    device = add_device();
  }

  mcu::host::Mcu* add_device() {
    devices.push_back(std::make_unique<mcu::host::Mcu>(scheduler, kDeviceFirmware,
                                                       "dev" + std::to_string(devices.size()), 512,
                                                       static_cast<Time>(devices.size()) * 41 * kUs));
    mcu::host::Mcu* m = devices.back().get();
    m->attach(bus);
    m->power_on();
    return m;
  }

  void run_for(Time t) { scheduler.run_until(scheduler.now() + t); }

  Bytes exchange(const Bytes& bytes, Time wait = 3 * kMs) {
    port.discard_input();
    port.send(bytes.data(), static_cast<uint8_t>(bytes.size()));
    run_for(wait);
    Bytes got;
    uint8_t b;
    while (port.receive(b, 0)) got.push_back(b);
    return got;
  }

  DeviceState& state(mcu::host::Mcu* m = nullptr) { return *device_states().at(m ? m : device); }
  uint8_t* regs(mcu::host::Mcu* m = nullptr) { return state(m).slave.registers(); }
  std::array<uint8_t, TinyTable::kSize> snapshot(mcu::host::Mcu* m = nullptr) {
    std::array<uint8_t, TinyTable::kSize> a;
    std::copy(regs(m), regs(m) + TinyTable::kSize, a.begin());
    return a;
  }
  uint16_t word(uint8_t address) { return static_cast<uint16_t>(regs()[address] | regs()[address + 1] << 8); }

  // Sends `bytes`, expects exactly `answer` (nothing when empty) and no change at all.
  void expect_rejected(const Bytes& bytes, const Bytes& answer) {
    auto before = snapshot();
    EXPECT_EQ(exchange(bytes), answer);
    EXPECT_EQ(snapshot(), before) << "a rejected packet changed a register";
  }

  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster port;
  std::vector<host::Bus::Frame> frames;
  std::vector<std::unique_ptr<mcu::host::Mcu>> devices;
  mcu::host::Mcu* device;
};

// --- PING ---

TEST_F(SlaveOnBus, PingIsAnsweredWithAnEmptyStatus) {
  EXPECT_EQ(exchange({0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}), Bytes({0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}));
}

TEST_F(SlaveOnBus, PingWithParametersIsAnInstructionError) {
  // Choice: the e-manual gives PING no parameters; extra ones are malformed.
  EXPECT_EQ(exchange(instruction(1, dxl::kPing, {0})), status(1, dxl::kInstructionError));
}

TEST_F(SlaveOnBus, PacketsForAnotherIdAreNotAnswered) {
  EXPECT_TRUE(exchange(instruction(2, dxl::kPing)).empty());
  EXPECT_TRUE(exchange(instruction(0, dxl::kRead, {0, 2})).empty());
}

// --- READ ---

TEST_F(SlaveOnBus, ReadReturnsTheBytesLowByteFirst) {
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0, 3})), status(1, 0, {0x02, 0x01, 7}));
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {addr::value, 2})), status(1, 0, {0xF4, 0x01}));
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {addr::lock, 2})), status(1, 0, {0, 0}));
}

TEST_F(SlaveOnBus, ReadOfTheWholeTableReachesTheLastByte) {
  Bytes got = exchange(instruction(1, dxl::kRead, {0, TinyTable::kSize}));
  ASSERT_EQ(got.size(), TinyTable::kSize + 6u);
  EXPECT_EQ(got, status(1, 0, Bytes(regs(), regs() + TinyTable::kSize)));
}

TEST_F(SlaveOnBus, ReadOfReservedBytesReturnsZeros) {
  // Choice: reading is not checked against the map; reserved bytes read 0.
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {8, 3})), status(1, 0, {0, 0, 0}));
}

TEST_F(SlaveOnBus, ReadOutsideTheTableIsARangeError) {
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {27, 2})), status(1, dxl::kRangeError));  // past the end
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {28, 1})), status(1, dxl::kRangeError));  // beyond the table
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0, 0})), status(1, dxl::kRangeError));   // nothing to read
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0, 255})), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, ReadWithTheWrongParameterCountIsAnInstructionError) {
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0})), status(1, dxl::kInstructionError));
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0, 1, 1})), status(1, dxl::kInstructionError));
  EXPECT_EQ(exchange(instruction(1, dxl::kRead)), status(1, dxl::kInstructionError));
}

// --- WRITE and the one write path ---

TEST_F(SlaveOnBus, WriteStoresAndAnswers) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::value, 0xE8, 0x03})), status(1, 0));
  EXPECT_EQ(word(addr::value), 1000);
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::enable, 1, 0x10, 0x00})), status(1, 0));  // two registers
  EXPECT_EQ(regs()[addr::enable], 1);
  EXPECT_EQ(word(addr::value), 16);
  EXPECT_TRUE(state().events_seen & dxl::kWritten);
  EXPECT_FALSE(state().events_seen & dxl::kEepromChanged) << "a RAM write is no EEPROM change";
}

TEST_F(SlaveOnBus, WriteOfOneByteOfAWordKeepsTheOtherAndChecksTheWholeWord) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::value + 1, 0x02})), status(1, 0));
  EXPECT_EQ(word(addr::value), 0x02F4);
  // 0x03F4 = 1012 is over the max although the byte alone looks harmless.
  expect_rejected(instruction(1, dxl::kWrite, {addr::value + 1, 0x03}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WriteToEepromAreaRaisesTheEepromEvent) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::limit, 0x20, 0x03})), status(1, 0));
  EXPECT_EQ(word(addr::limit), 800);
  EXPECT_TRUE(state().events_seen & dxl::kEepromChanged);
}

TEST_F(SlaveOnBus, WriteOfAnOutOfRangeValueIsARangeErrorAndChangesNothing) {
  expect_rejected(instruction(1, dxl::kWrite, {addr::value, 0xE9, 0x03}), status(1, dxl::kRangeError));  // 1001
  expect_rejected(instruction(1, dxl::kWrite, {addr::enable, 2}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::id, 254}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::status_return_level, 3}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WriteThatBreaksTheLastOfSeveralRegistersChangesNone) {
  // enable ok, value ok, then the read-only `present`: all or nothing.
  expect_rejected(instruction(1, dxl::kWrite, {addr::enable, 1, 0x10, 0x00, 0x44}), status(1, dxl::kRangeError));
  // enable ok, value 1001.
  expect_rejected(instruction(1, dxl::kWrite, {addr::enable, 1, 0xE9, 0x03}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WriteToReadOnlyRegistersIsARangeError) {
  // Choice: the e-manual does not say; a read-only register is out of range for a write.
  expect_rejected(instruction(1, dxl::kWrite, {addr::model_number, 0x02, 0x01}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::version, 7}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::present, 0x33}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::registered, 1}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WriteToReservedAddressesIsARangeError) {
  // Choice, as for read-only registers.
  expect_rejected(instruction(1, dxl::kWrite, {8, 0}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {24, 0}), status(1, dxl::kRangeError));
  // A write across a gap: 16 is fine, 17 is reserved.
  expect_rejected(instruction(1, dxl::kWrite, {addr::status_return_level, 2, 0}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WritePastTheEndOfTheTableIsARangeError) {
  expect_rejected(instruction(1, dxl::kWrite, {addr::special, 1, 1}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {TinyTable::kSize, 0}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {255, 0}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, WriteWithoutDataIsAnInstructionError) {
  expect_rejected(instruction(1, dxl::kWrite, {addr::enable}), status(1, dxl::kInstructionError));
  expect_rejected(instruction(1, dxl::kWrite), status(1, dxl::kInstructionError));
}

TEST_F(SlaveOnBus, WriteLongerThanMaxParamsIsARangeErrorAndChangesNothing) {
  // Choice: more data than a slave stores cannot be checked, so it is refused whole.
  Bytes params(dxl::kMaxParams + 1, 0);
  params[0] = addr::enable;
  expect_rejected(instruction(1, dxl::kWrite, params), status(1, dxl::kRangeError));
  // The parser stayed in step: the next packet is answered.
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
}

TEST_F(SlaveOnBus, DeviceRuleRangeErrorRejectsTheWrite) {
  expect_rejected(instruction(1, dxl::kWrite, {addr::special, kSpecialRangeValue}), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, DeviceRuleOtherErrorsAreReportedAndTheWriteApplied) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::special, kSpecialAlarmValue})),
            status(1, dxl::kAngleLimitError));
  EXPECT_EQ(regs()[addr::special], kSpecialAlarmValue);
}

TEST_F(SlaveOnBus, WriteDirectlyThroughTheWritePath) {
  // The device's main loop uses the same path (no MCU needed: no UART involved).
  dxl::Slave<TinyTable> slave{};
  slave.init();
  uint8_t ok[] = {0x10, 0x02};
  EXPECT_EQ(slave.write(addr::value, ok, 2, false), 0) << "check only";
  EXPECT_EQ(slave.word(addr::value), 500);
  EXPECT_EQ(slave.write(addr::value, ok, 2), 0);
  EXPECT_EQ(slave.word(addr::value), 0x0210);
  EXPECT_EQ(slave.write(addr::value, ok, 0), dxl::kInstructionError);
  EXPECT_EQ(slave.take_events(), dxl::kWritten);
  EXPECT_EQ(slave.take_events(), 0) << "events are taken once";
}

// --- checksum ---

TEST_F(SlaveOnBus, BadChecksumIsAnsweredWithTheChecksumBitAndChangesNothing) {
  Bytes bad = instruction(1, dxl::kWrite, {addr::enable, 1});
  bad.back() ^= 0x01;
  expect_rejected(bad, status(1, dxl::kChecksumError));
  Bytes bad_ping = instruction(1, dxl::kPing);
  bad_ping.back() ^= 0x80;
  EXPECT_EQ(exchange(bad_ping), status(1, dxl::kChecksumError));
}

TEST_F(SlaveOnBus, BadChecksumOfABroadcastIsNotAnswered) {
  Bytes bad = instruction(dxl::kBroadcastId, dxl::kWrite, {addr::enable, 1});
  bad.back() ^= 0x01;
  expect_rejected(bad, {});
}

TEST_F(SlaveOnBus, BadChecksumOfRegWriteActionResetAndSyncWriteChangesNothing) {
  for (Bytes packet : {instruction(1, dxl::kRegWrite, {addr::enable, 1}), instruction(1, dxl::kReset),
                       sync_write(addr::enable, 1, {{1, 1}})}) {
    packet.back() = static_cast<uint8_t>(packet.back() + 1);
    auto before = snapshot();
    exchange(packet);
    EXPECT_EQ(snapshot(), before);
  }
  EXPECT_EQ(exchange(instruction(1, dxl::kAction)), status(1, dxl::kInstructionError)) << "nothing registered";
}

// --- REG_WRITE and ACTION ---

TEST_F(SlaveOnBus, RegWriteWaitsForAction) {
  EXPECT_EQ(exchange(instruction(1, dxl::kRegWrite, {addr::value, 0x2C, 0x01})), status(1, 0));
  EXPECT_EQ(word(addr::value), 500) << "not applied before ACTION";
  EXPECT_EQ(regs()[addr::registered], 1);
  EXPECT_EQ(exchange(instruction(1, dxl::kAction)), status(1, 0));
  EXPECT_EQ(word(addr::value), 300);
  EXPECT_EQ(regs()[addr::registered], 0);
  EXPECT_EQ(exchange(instruction(1, dxl::kAction)), status(1, dxl::kInstructionError)) << "consumed";
}

TEST_F(SlaveOnBus, ActionWithoutRegWriteIsAnInstructionError) {
  expect_rejected(instruction(1, dxl::kAction), status(1, dxl::kInstructionError));
}

TEST_F(SlaveOnBus, ALaterRegWriteReplacesTheEarlierOne) {
  exchange(instruction(1, dxl::kRegWrite, {addr::value, 10, 0}));
  exchange(instruction(1, dxl::kRegWrite, {addr::enable, 1}));
  exchange(instruction(1, dxl::kAction));
  EXPECT_EQ(word(addr::value), 500);
  EXPECT_EQ(regs()[addr::enable], 1);
}

TEST_F(SlaveOnBus, RegWriteWithAnErrorRegistersNothing) {
  expect_rejected(instruction(1, dxl::kRegWrite, {addr::value, 0xFF, 0xFF}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kRegWrite, {addr::present, 0}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kRegWrite, {addr::enable}), status(1, dxl::kInstructionError));
  Bytes long_params(dxl::kMaxParams + 1, 0);
  long_params[0] = addr::enable;
  expect_rejected(instruction(1, dxl::kRegWrite, long_params), status(1, dxl::kRangeError));
  EXPECT_EQ(exchange(instruction(1, dxl::kAction)), status(1, dxl::kInstructionError));
}

TEST_F(SlaveOnBus, BroadcastActionStartsEveryDeviceAndNobodyAnswers) {
  mcu::host::Mcu* second = add_device();
  run_for(1 * kMs);
  regs()[addr::id] = 2;  // device has ID 2, `second` ID 1
  EXPECT_EQ(exchange(instruction(1, dxl::kRegWrite, {addr::enable, 1})), status(1, 0));
  EXPECT_EQ(exchange(instruction(2, dxl::kRegWrite, {addr::value, 7, 0})), status(2, 0));
  EXPECT_TRUE(exchange(instruction(dxl::kBroadcastId, dxl::kAction)).empty());
  EXPECT_EQ(regs(second)[addr::enable], 1);
  EXPECT_EQ(word(addr::value), 7);
}

// --- RESET ---

TEST_F(SlaveOnBus, ResetRestoresEveryDefaultAndAnswersWithTheOldId) {
  exchange(instruction(1, dxl::kWrite, {addr::limit, 0x10, 0x00}));
  exchange(instruction(1, dxl::kWrite, {addr::value, 0x10, 0x00}));
  exchange(instruction(1, dxl::kWrite, {addr::id, 9}));
  state().events_seen = 0;
  // Choice: the answer leaves with the settings the instruction found.
  EXPECT_EQ(exchange(instruction(9, dxl::kReset)), status(9, 0));
  dxl::Slave<TinyTable> fresh{};
  fresh.init();
  EXPECT_EQ(Bytes(regs(), regs() + TinyTable::kSize), Bytes(fresh.registers(), fresh.registers() + TinyTable::kSize));
  EXPECT_EQ(state().events_seen & (dxl::kFactoryReset | dxl::kEepromChanged | dxl::kBaudChanged),
            dxl::kFactoryReset | dxl::kEepromChanged | dxl::kBaudChanged);
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
}

TEST_F(SlaveOnBus, ResetWhileLockedIsAnInstructionError) {
  exchange(instruction(1, dxl::kWrite, {addr::value, 0x10, 0x00}));
  exchange(instruction(1, dxl::kWrite, {addr::lock, 1}));
  // Choice: the e-manual does not say; a locked device keeps its settings.
  expect_rejected(instruction(1, dxl::kReset), status(1, dxl::kInstructionError));
}

// --- SYNC_WRITE ---

TEST_F(SlaveOnBus, SyncWriteAppliesOurBlockWhereverItIsAndIsNeverAnswered) {
  const std::vector<std::vector<Bytes>> layouts = {
      {{1, 0x20, 0x00}, {2, 0x21, 0x00}, {3, 0x22, 0x00}},  // first
      {{2, 0x21, 0x00}, {1, 0x20, 0x00}, {3, 0x22, 0x00}},  // middle
      {{2, 0x21, 0x00}, {3, 0x22, 0x00}, {1, 0x20, 0x00}},  // last
      {{1, 0x20, 0x00}},                                    // alone
  };
  for (const auto& blocks : layouts) {
    regs()[addr::value] = 0;
    EXPECT_TRUE(exchange(sync_write(addr::value, 2, blocks)).empty());
    EXPECT_EQ(word(addr::value), 0x20);
  }
}

TEST_F(SlaveOnBus, SyncWriteWithoutOurIdChangesNothing) {
  expect_rejected(sync_write(addr::value, 2, {{2, 0x21, 0x00}, {3, 0x22, 0x00}}), {});
  // Data bytes equal to our ID are data, not IDs.
  expect_rejected(sync_write(addr::value, 2, {{2, 0x01, 0x01}, {3, 0x01, 0x00}}), {});
}

TEST_F(SlaveOnBus, SyncWriteOfSeveralRegistersAndManyServos) {
  std::vector<Bytes> blocks;
  for (uint8_t id = 10; id < 60; ++id) blocks.push_back({id, 0, 0x33, 0x00});
  blocks.push_back({1, 1, 0x34, 0x00});
  ASSERT_LE(2 + blocks.size() * 4, 253u);
  EXPECT_TRUE(exchange(sync_write(addr::enable, 3, blocks)).empty());
  EXPECT_EQ(regs()[addr::enable], 1);
  EXPECT_EQ(word(addr::value), 0x34);
}

TEST_F(SlaveOnBus, SyncWriteWithAnErrorChangesNothing) {
  expect_rejected(sync_write(addr::value, 2, {{1, 0xFF, 0x03}}), {});      // out of range
  expect_rejected(sync_write(addr::present, 1, {{1, 0}}), {});             // read-only
  expect_rejected(sync_write(addr::value, 2, {{2, 0x20, 0x00}, {1, 0x20}}), {});  // our block cut short
  expect_rejected(sync_write(addr::value, 0, {{1}}), {});                  // no data
}

TEST_F(SlaveOnBus, SyncWriteWithOurIdTwiceAppliesTheFirstBlock) {
  // Choice: the first block addressed to us counts.
  EXPECT_TRUE(exchange(sync_write(addr::value, 2, {{1, 0x20, 0x00}, {1, 0x30, 0x00}})).empty());
  EXPECT_EQ(word(addr::value), 0x20);
}

// --- unknown instructions ---

TEST_F(SlaveOnBus, UnknownInstructionsAreInstructionErrors) {
  for (uint8_t instr : {0x00, 0x07, 0x08, 0x55, 0x82, 0xFF}) {
    expect_rejected(instruction(1, instr, {addr::enable, 1}), status(1, dxl::kInstructionError));
  }
}

TEST_F(SlaveOnBus, BulkReadIsUnsupported) {
  // BULK_READ is an MX-series addition; this core answers it as unknown.
  expect_rejected(instruction(1, dxl::kBulkRead, {0x00, 2, 1, addr::value}), status(1, dxl::kInstructionError));
  expect_rejected(instruction(dxl::kBroadcastId, dxl::kBulkRead, {0x00, 2, 1, addr::value}), {});
}

// --- status return level ---

TEST_F(SlaveOnBus, StatusReturnLevelDecidesWhatIsAnswered) {
  struct Case {
    uint8_t level;
    bool ping, read, write;
  };
  for (Case c : {Case{0, true, false, false}, Case{1, true, true, false}, Case{2, true, true, true}}) {
    regs()[addr::status_return_level] = c.level;
    EXPECT_EQ(!exchange(instruction(1, dxl::kPing)).empty(), c.ping) << "level " << int(c.level);
    EXPECT_EQ(!exchange(instruction(1, dxl::kRead, {addr::value, 2})).empty(), c.read) << "level " << int(c.level);
    EXPECT_EQ(!exchange(instruction(1, dxl::kWrite, {addr::enable, 1})).empty(), c.write)
        << "level " << int(c.level);
    EXPECT_EQ(!exchange(instruction(1, dxl::kRegWrite, {addr::enable, 0})).empty(), c.write);
    EXPECT_EQ(!exchange(instruction(1, dxl::kAction)).empty(), c.write);
    EXPECT_EQ(regs()[addr::enable], 0) << "unanswered writes still apply";
  }
}

TEST_F(SlaveOnBus, ErrorsAreNotAnsweredBelowTheInstructionsLevel) {
  regs()[addr::status_return_level] = 1;
  expect_rejected(instruction(1, dxl::kWrite, {addr::enable, 5}), {});
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {0, 0})), status(1, dxl::kRangeError));
}

TEST_F(SlaveOnBus, TheWriteThatChangesTheLevelIsAnsweredAtTheOldLevel) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::status_return_level, 0})), status(1, 0));
  EXPECT_TRUE(exchange(instruction(1, dxl::kRead, {addr::value, 2})).empty());
  EXPECT_TRUE(exchange(instruction(1, dxl::kWrite, {addr::status_return_level, 2})).empty());
  EXPECT_EQ(regs()[addr::status_return_level], 2);
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::status_return_level, 1})), status(1, 0));
  EXPECT_TRUE(exchange(instruction(1, dxl::kWrite, {addr::status_return_level, 2})).empty());
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
}

// --- broadcast ---

TEST_F(SlaveOnBus, BroadcastIsNeverAnsweredButActedOn) {
  const uint8_t b = dxl::kBroadcastId;
  EXPECT_TRUE(exchange(instruction(b, dxl::kPing)).empty());
  EXPECT_TRUE(exchange(instruction(b, dxl::kRead, {0, 2})).empty());
  EXPECT_TRUE(exchange(instruction(b, dxl::kWrite, {addr::enable, 1})).empty());
  EXPECT_EQ(regs()[addr::enable], 1);
  EXPECT_TRUE(exchange(instruction(b, dxl::kWrite, {addr::enable, 7})).empty()) << "errors neither";
  EXPECT_TRUE(exchange(instruction(b, dxl::kRegWrite, {addr::enable, 0})).empty());
  EXPECT_TRUE(exchange(instruction(b, dxl::kAction)).empty());
  EXPECT_EQ(regs()[addr::enable], 0);
  EXPECT_TRUE(exchange(instruction(b, 0x07)).empty());
  exchange(instruction(1, dxl::kWrite, {addr::id, 5}));
  EXPECT_TRUE(exchange(instruction(b, dxl::kReset)).empty());
  EXPECT_EQ(regs()[addr::id], 1) << "a broadcast RESET resets";
}

// --- ID and baud rate changes ---

TEST_F(SlaveOnBus, IdChangeIsAnsweredWithTheOldIdThenTheNewOneAnswers) {
  // Choice: the answer leaves with the settings the instruction found.
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::id, 42})), status(1, 0));
  EXPECT_TRUE(exchange(instruction(1, dxl::kPing)).empty());
  EXPECT_EQ(exchange(instruction(42, dxl::kPing)), status(42, 0));
}

TEST_F(SlaveOnBus, BaudChangeIsAnsweredAtTheOldRateThenTheNewOne) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::baud_rate, 3})), status(1, 0));  // 500 kbps
  EXPECT_TRUE(exchange(instruction(1, dxl::kPing)).empty()) << "still 1 Mbps on our side";
  port.set_baud(3);
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
}

// --- return delay ---

TEST_F(SlaveOnBus, ReturnDelayIsTwoMicrosecondsAUnitFromTheLastStopBit) {
  for (uint8_t delay : {0, 1, 10, 100, 254}) {
    regs()[addr::return_delay] = delay;
    frames.clear();
    Bytes ping = instruction(1, dxl::kPing);
    EXPECT_EQ(exchange(ping), status(1, 0));
    ASSERT_EQ(frames.size(), ping.size() + 6);
    Time last_stop = frames[ping.size() - 1].end;
    Time first_start = frames[ping.size()].start;
    EXPECT_EQ(first_start - last_stop, static_cast<Time>(delay) * 2 * kUs) << "delay " << int(delay);
    // The status goes out back to back at 1 Mbps.
    EXPECT_EQ(frames.back().end - first_start, 6 * 10 * kUs);
  }
}

TEST_F(SlaveOnBus, ReturnDelayChangeAppliesFromTheNextAnswer) {
  frames.clear();
  Bytes write = instruction(1, dxl::kWrite, {addr::return_delay, 50});
  EXPECT_EQ(exchange(write), status(1, 0));
  EXPECT_EQ(frames[write.size()].start - frames[write.size() - 1].end, 0) << "answered with the old delay";
}

// --- lock ---

TEST_F(SlaveOnBus, LockLeavesOnlyTheLockedRangeWritableForGood) {
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::lock, 1})), status(1, 0));
  EXPECT_EQ(exchange(instruction(1, dxl::kWrite, {addr::enable, 1, 0x20, 0x00})), status(1, 0));
  EXPECT_EQ(word(addr::value), 0x20);
  expect_rejected(instruction(1, dxl::kWrite, {addr::id, 2}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::limit, 0, 0}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::special, 1}), status(1, dxl::kRangeError));
  expect_rejected(instruction(1, dxl::kWrite, {addr::value, 1, 0, 0}), status(1, dxl::kRangeError));  // straddles the end
  expect_rejected(instruction(1, dxl::kWrite, {addr::lock, 0}), status(1, dxl::kRangeError));  // cannot unlock
  expect_rejected(instruction(1, dxl::kRegWrite, {addr::id, 2}), status(1, dxl::kRangeError));
  expect_rejected(sync_write(addr::id, 1, {{1, 2}}), {});
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {addr::lock, 1})), status(1, 0, {1})) << "reads still work";
  EXPECT_EQ(regs()[addr::lock], 1);
}

TEST_F(SlaveOnBus, ActionAfterLockRechecksTheRegisteredWrite) {
  // Choice: ACTION runs the write path again, so a lock set in between wins.
  exchange(instruction(1, dxl::kRegWrite, {addr::special, 5}));
  exchange(instruction(1, dxl::kWrite, {addr::lock, 1}));
  EXPECT_EQ(exchange(instruction(1, dxl::kAction)), status(1, dxl::kRangeError));
  EXPECT_EQ(regs()[addr::special], 0);
  EXPECT_EQ(regs()[addr::registered], 0) << "the registered write was consumed";
}

// --- timing ---

TEST_F(SlaveOnBus, APacketWithAGapOfMoreThan100msIsDropped) {
  Bytes write = instruction(1, dxl::kWrite, {addr::enable, 1});
  auto before = snapshot();
  port.send(write.data(), 4);
  run_for(101 * kMs);
  EXPECT_TRUE(exchange(Bytes(write.begin() + 4, write.end())).empty());
  EXPECT_EQ(snapshot(), before);
  // A gap below the timeout is fine.
  port.send(write.data(), 4);
  run_for(90 * kMs);
  EXPECT_EQ(exchange(Bytes(write.begin() + 4, write.end())), status(1, 0));
  EXPECT_EQ(regs()[addr::enable], 1);
}

// --- others' packets skipped (Table::kSkipForeign, mcu::uart::skip) ---

// TinyTable with the skip: at a packet for another ID, its LEN bytes are
// dropped by the UART (the host backend's count) and never parsed.
struct SkippingTable : TinyTable {
  static constexpr bool kSkipForeign = true;
};
struct SkippingState {
  dxl::Slave<SkippingTable> slave;
};
struct SkippingApp {
  static SkippingState& state() { return mcu::instance<SkippingState>(); }
  static void init() {
    state().slave.init();
    mcu::clock::init();
    mcu::uart::init(state().slave.byte(addr::baud_rate));
  }
  static void poll() { state().slave.service(); }
  static void on_uart_receive(uint8_t byte) { state().slave.receive(byte, mcu::clock::ticks()); }
};
const mcu::host::Firmware kSkippingFirmware = {"skipping_device", &SkippingApp::init, &SkippingApp::poll,
                                               &SkippingApp::on_uart_receive};

class SkippingSlaveOnBus : public ::testing::Test {
 protected:
  SkippingSlaveOnBus() : bus(scheduler), port(scheduler, bus) {
    skipping = std::make_unique<mcu::host::Mcu>(scheduler, kSkippingFirmware, "skipping", 512, 0);
    skipping->attach(bus);
    skipping->power_on();
    run_for(1 * kMs);
  }
  void run_for(Time t) { scheduler.run_until(scheduler.now() + t); }
  Bytes exchange(const Bytes& bytes, Time wait = 3 * kMs) {
    port.discard_input();
    port.send(bytes.data(), static_cast<uint8_t>(bytes.size()));
    run_for(wait);
    Bytes got;
    uint8_t b;
    while (port.receive(b, 0)) got.push_back(b);
    return got;
  }
  mcu::host::Scheduler scheduler;
  host::Bus bus;
  host::BusMaster port;
  std::unique_ptr<mcu::host::Mcu> skipping;
};

TEST_F(SkippingSlaveOnBus, APacketForAnotherIdIsSkippedByItsLengthNotParsed) {
  // A WRITE to id 5 whose data holds a whole PING of id 1: skipped, so the
  // PING inside is never seen; the next PING is answered.
  Bytes inner = instruction(1, dxl::kPing);
  Bytes params = {addr::enable};
  params.insert(params.end(), inner.begin(), inner.end());
  EXPECT_TRUE(exchange(instruction(5, dxl::kWrite, params)).empty());
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
  // Back to back: another's READ and its status, then a PING of ours.
  Bytes burst = instruction(5, dxl::kRead, {36, 2});
  Bytes answer = status(5, 0, {0x10, 0x02});
  Bytes ping = instruction(1, dxl::kPing);
  burst.insert(burst.end(), answer.begin(), answer.end());
  burst.insert(burst.end(), ping.begin(), ping.end());
  EXPECT_EQ(exchange(burst), status(1, 0));
}

TEST_F(SkippingSlaveOnBus, ACorruptForeignLengthHidesOurPacketsOnlyUntilTheSkipLapses) {
  // LEN 0xF4 instead of 4: 244 bytes skipped that never come. A PING
  // within the lapse (host: 4 ms, the AVR's shortest) goes unanswered; one
  // after it is answered; with traffic, the count runs out first.
  Bytes cut = instruction(5, dxl::kRead, {36, 2});
  cut[3] = 0xF4;
  EXPECT_TRUE(exchange(cut, 100 * kUs).empty());
  EXPECT_TRUE(exchange(instruction(1, dxl::kPing), 1 * kMs).empty()) << "within the skip";
  run_for(3 * kMs);
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0)) << "after the lapse";
  Bytes burst = cut;
  for (int i = 0; i < 30; ++i) {  // 240 bytes: the skip ends 4 bytes before their end
    Bytes r = instruction(7, dxl::kRead, {36, 2});
    burst.insert(burst.end(), r.begin(), r.end());
  }
  port.send(burst.data(), static_cast<uint8_t>(burst.size() - 8));
  port.send(burst.data() + burst.size() - 8, 8);
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0)) << "once the skipped bytes passed";
}

TEST_F(SkippingSlaveOnBus, ASyncWritesBlocksForOthersAreSkippedAndItsChecksumStillChecked) {
  // The blocks for other IDs handed to the UART (mcu::uart::skip_blocks:
  // the host drops one block a call), their bytes' sum taken back: ours
  // applied wherever it lies, data equal to our ID taken as data, a byte
  // of a skipped block hit caught by the checksum.
  auto sync = [](int at, uint8_t value) {
    std::vector<Bytes> blocks;
    for (uint8_t id = 2; id <= 9; ++id) blocks.push_back({id, 1, 0x00});
    blocks.insert(blocks.begin() + at, Bytes{1, value, 0x00});
    return sync_write(addr::value, 2, blocks);
  };
  auto value = [&]() {
    Bytes got = exchange(instruction(1, dxl::kRead, {addr::value, 1}));
    return got.size() == 7 ? got[5] : -1;
  };
  for (int at : {0, 1, 4, 7, 8}) {
    const uint8_t v = static_cast<uint8_t>(0x20 + at);
    EXPECT_TRUE(exchange(sync(at, v)).empty());
    EXPECT_EQ(value(), v) << "our block at " << at;
  }
  Bytes hit = sync(4, 0x30);
  hit[7 + 3 * 6 + 1] ^= 0x01;  // block 6's data: skipped
  EXPECT_TRUE(exchange(hit).empty());
  EXPECT_EQ(value(), 0x28) << "a bad checksum changes nothing";
  EXPECT_TRUE(exchange(sync_write(addr::value, 2, {{2, 0x31, 0}, {3, 0x32, 0}})).empty());
  EXPECT_EQ(value(), 0x28) << "without our block";
  EXPECT_EQ(exchange(instruction(1, dxl::kPing)), status(1, 0));
}

TEST_F(SkippingSlaveOnBus, ACorruptPacketForUsNeverChangesARegister) {
  // A WRITE for id 2 hit in its ID byte (now ours, 1): parsed, its checksum
  // wrong: answered with the checksum bit, nothing written.
  Bytes w = instruction(2, dxl::kWrite, {addr::enable, 1});
  w[2] = 1;
  Bytes got = exchange(w);
  ASSERT_EQ(got.size(), 6u);
  EXPECT_EQ(got[4] & dxl::kChecksumError, dxl::kChecksumError);
  EXPECT_EQ(exchange(instruction(1, dxl::kRead, {addr::enable, 1})), status(1, 0, {0}));
}

}  // namespace

