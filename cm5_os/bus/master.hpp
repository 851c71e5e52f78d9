// The bus master for cm5_os's layers (thesis 4.2: the CM5 drives the servos
// and reads the IO board and the vision module over the one bus): the
// devices found by a scan at start-up, reads and writes with timeout and
// retries whose device error bits reach the caller, the joint goals sent in
// one SYNC_WRITE each control cycle. Every call takes the bus mutex for its
// transaction, so any thread may call; built on mcu/dxl's Master over the
// link (bus/link.hpp).
#pragma once
#include <stdint.h>
#include "mcu/dxl/master.hpp"

namespace bus {

enum class Kind : uint8_t { kServo, kIoBoard, kVision, kOther };

// Model numbers (control table address 0).
constexpr uint16_t kModelAx12 = 12, kModelRx28 = 28, kModelRx64 = 64;
constexpr uint16_t kModelIoBoard = 0x5101;  // io_fw/control_table.hpp
constexpr uint16_t kModelVision = 0x5102;   // vision_fw (vision_fw/control_table.hpp)
constexpr uint8_t kIoBoardFactoryId = 100;  // io_fw's default id
constexpr uint8_t kVisionFactoryId = 200;   // the vision module's, by the same rule
Kind kind_of(uint16_t model);

constexpr uint8_t kMaxDevices = 32;
struct Device {
  uint8_t id;
  Kind kind;
  uint16_t model;
  uint8_t error;      // the error byte of its last status (thesis table: bit 0 voltage ... 6 instruction)
  uint8_t timeouts;   // transactions it did not answer, after the retries (saturates)
  bool failed_last;   // its last transaction timed out: plan the next one by the timeouts
  uint16_t goal;      // servos: the goal position the next sync write sends
};

// What a transaction gives back: the link's result and the device's error
// bits (0 when it did not answer).
struct Reply {
  dxl::Result result;
  uint8_t error;
  bool ok() const { return result == dxl::Result::kOk && error == 0; }
};

// The link at 1 Mbps, an empty table. The master's timing: 1 ms for a
// status byte (the kernel's tick: a silent device costs 2-3 ms a try), one
// retry.
void init();
// Pings [first, last] (retries off), reads each answering device's model
// and adds it to the table (ids already in it are kept). Returns how many
// answered. Servos start with goal 512 until set_goal.
uint8_t scan(uint8_t first, uint8_t last);
uint8_t device_count();
const Device* device(uint8_t index);
// The device with this id, or nullptr if the scan did not find it.
const Device* find(uint8_t id);
// The first device of this kind, or nullptr.
const Device* first_of(Kind kind);

Reply ping(uint8_t id);
Reply read(uint8_t id, uint8_t address, uint8_t count, uint8_t* out);
Reply read_word(uint8_t id, uint8_t address, uint16_t& value);
Reply write(uint8_t id, uint8_t address, const uint8_t* data, uint8_t count);
Reply write_word(uint8_t id, uint8_t address, uint16_t value);

// The joint goals: set_goal keeps a servo's next goal (0-1023; false for an
// id that is not a servo found by the scan or a goal out of range, which
// changes nothing); sync_goals sends every servo's goal in one SYNC_WRITE
// at address 30 (nothing answers a broadcast). 22 servos: 74 bytes, 740 us.
bool set_goal(uint8_t id, uint16_t goal);
dxl::Result sync_goals();

// The control cycle's next instant: the tick at which its SYNC_WRITE is
// due. A transaction that might still hold the bus then (by the device's
// record: a few hundred microseconds for one that answers, the timeouts
// and retries for one that does not) waits until after it; one whose
// status is still missing then gives the line up (kTimeout, not counted
// against the device). So the cycle keeps its time under full bus traffic.
// 0: no cycle.
void set_cycle(uint16_t tick);

// The IO board (io_fw, thesis 3.2.6): foot contacts and the IMU's pitch and
// roll in one READ of addresses 26-47. The IO board and the vision module
// are the ones the scan found, else their factory ids (a read times out).
struct IoReading {
  uint8_t foot_contact;
  int16_t pitch;  // as io_fw's registers hold them
  int16_t roll;
};
Reply read_io(IoReading& out);
// The vision module (thesis 10): `count` bytes of its table at `address`.
Reply read_vision(uint8_t address, uint8_t count, uint8_t* out);

}  // namespace bus
