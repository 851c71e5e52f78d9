#include "master.hpp"

#include "link.hpp"
#include "mcu/hal/system.hpp"
#include "mcu/hal/uart.hpp"
#include "os/mutex.hpp"
#include "os/scheduler.hpp"

namespace bus {
namespace {

// Instructions of up to 32 bytes (a READ is 8, the writes here 24): the
// master's packet buffer lives on the calling thread's stack.
constexpr uint8_t kPacketBytes = 32;
using Master = dxl::Master<Transport, kPacketBytes>;

constexpr uint32_t kStatusByteTimeoutUs = 1000;
constexpr uint8_t kRetries = 1;
constexpr uint8_t kGoalAddress = 30;  // AX-12 goal position, 2 bytes
constexpr uint8_t kIoFirst = 26, kIoLast = 47;  // io_fw: foot_contact .. roll

struct MasterState {
  Device devices[kMaxDevices];
  uint8_t count;
};
MasterState& state() { return mcu::instance<MasterState>(); }

Device* find_mutable(uint8_t id) {
  MasterState& s = state();
  for (uint8_t i = 0; i < s.count; ++i)
    if (s.devices[i].id == id) return &s.devices[i];
  return nullptr;
}

// How long a transaction with `id` may hold the bus: its bytes and a
// return delay for a device that answers; every try's timeout for one the
// scan did not find or that timed out before.
uint32_t worst_us(uint8_t id, uint8_t bytes) {
  Device* d = find_mutable(id);
  if (d != nullptr && !d->failed_last) return static_cast<uint32_t>(bytes) * kByteUs + 600;
  return (kRetries + 1u) * ((kStatusByteTimeoutUs + 999) / 1000 + 1) * 1000u;
}

// Waits until a transaction of `worst` microseconds would end before the
// control cycle's next instant, or until that instant has passed.
void keep_clear_of_cycle(uint32_t worst) {
  for (;;) {
    uint16_t tick;
    {
      mcu::CriticalSection cs;
      LinkState& l = link();
      if (!l.cycle_set) return;
      tick = l.cycle_tick;
    }
    int16_t ticks_left = static_cast<int16_t>(tick - os::ticks());
    if (ticks_left <= 0) return;  // due: the control thread outranks us
    uint32_t us_left = static_cast<uint32_t>(ticks_left) * 1000u - os::us_into_tick();
    if (us_left > worst) return;
    os::sleep(static_cast<uint16_t>(ticks_left));  // wakes with the control thread, which goes first
  }
}

// Not inlined into the threads: a caller's frame would hold one Master for
// each call it makes, where one at a time is all a thread needs.
#define OS_NOINLINE __attribute__((noinline))

// One transaction under the bus mutex, its error bits kept for the device.
// The Master (146 bytes, most of them its status buffer) lives on the
// caller's stack for the transaction.
class Transaction {
 public:
  // `id` and `bytes` (the instruction's and the status's): to keep clear of the cycle.
  Transaction(uint8_t id, uint8_t bytes) : master_(transport_) {
    keep_clear_of_cycle(worst_us(id, bytes));
    master_.timeout_us = kStatusByteTimeoutUs;
    master_.retries = kRetries;
    os::lock(link().mutex);
    link().yielded = 0;
  }
  ~Transaction() { os::unlock(link().mutex); }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  Master& master() { return master_; }
  Reply finish(uint8_t id, dxl::Result r) {
    Reply reply{r, r == dxl::Result::kOk ? master_.last_error() : static_cast<uint8_t>(0)};
    Device* d = find_mutable(id);
    if (d != nullptr && !link().yielded) {  // a wait cut short by the cycle says nothing of the device
      if (r == dxl::Result::kOk) d->error = reply.error;
      d->failed_last = r == dxl::Result::kTimeout;
      if (d->failed_last && d->timeouts != 255) d->timeouts = static_cast<uint8_t>(d->timeouts + 1);
    }
    return reply;
  }

 private:
  Transport transport_;
  Master master_;
};

}  // namespace

Kind kind_of(uint16_t model) {
  switch (model) {
    case kModelAx12:
    case kModelRx28:
    case kModelRx64:
      return Kind::kServo;
    case kModelIoBoard:
      return Kind::kIoBoard;
    case kModelVision:
      return Kind::kVision;
    default:
      return Kind::kOther;
  }
}

void init() {
  state().count = 0;
  bus::init_link();
}

OS_NOINLINE uint8_t scan(uint8_t first, uint8_t last) {
  uint8_t found = 0;
  for (uint16_t id = first; id <= last && id <= dxl::kMaxId; ++id) {
    uint16_t model = 0;
    {
      Transaction t(static_cast<uint8_t>(id), 14);
      t.master().retries = 0;
      if (t.master().ping(static_cast<uint8_t>(id)) != dxl::Result::kOk) continue;
      if (t.master().read_word(static_cast<uint8_t>(id), 0, model) != dxl::Result::kOk) continue;
    }
    ++found;
    MasterState& s = state();
    if (find_mutable(static_cast<uint8_t>(id)) != nullptr || s.count == kMaxDevices) continue;
    Device& d = s.devices[s.count];
    d = Device();
    d.id = static_cast<uint8_t>(id);
    d.model = model;
    d.kind = kind_of(model);
    d.goal = 512;
    s.count = static_cast<uint8_t>(s.count + 1);
  }
  return found;
}

uint8_t device_count() { return state().count; }
const Device* device(uint8_t index) { return index < state().count ? &state().devices[index] : nullptr; }
const Device* find(uint8_t id) { return find_mutable(id); }

const Device* first_of(Kind kind) {
  MasterState& s = state();
  for (uint8_t i = 0; i < s.count; ++i)
    if (s.devices[i].kind == kind) return &s.devices[i];
  return nullptr;
}

OS_NOINLINE Reply ping(uint8_t id) {
  Transaction t(id, 12);
  return t.finish(id, t.master().ping(id));
}

OS_NOINLINE Reply read(uint8_t id, uint8_t address, uint8_t count, uint8_t* out) {
  Transaction t(id, static_cast<uint8_t>(14 + count));
  return t.finish(id, t.master().read(id, address, count, out));
}

OS_NOINLINE Reply read_word(uint8_t id, uint8_t address, uint16_t& value) {
  Transaction t(id, 16);
  return t.finish(id, t.master().read_word(id, address, value));
}

OS_NOINLINE Reply write(uint8_t id, uint8_t address, const uint8_t* data, uint8_t count) {
  constexpr uint8_t kMaxWrite = 16;  // and the address: 23 of the 32 bytes
  if (count == 0 || count > kMaxWrite) return Reply{dxl::Result::kBadArgument, 0};
  uint8_t params[kMaxWrite + 1];
  params[0] = address;
  for (uint8_t i = 0; i < count; ++i) params[1 + i] = data[i];
  Transaction t(id, static_cast<uint8_t>(13 + count));
  return t.finish(id, t.master().transact(id, dxl::kWrite, params, static_cast<uint8_t>(count + 1)));
}

Reply write_word(uint8_t id, uint8_t address, uint16_t value) {
  uint8_t b[2] = {static_cast<uint8_t>(value), static_cast<uint8_t>(value >> 8)};
  return write(id, address, b, 2);
}

bool set_goal(uint8_t id, uint16_t goal) {
  Device* d = find_mutable(id);
  if (d == nullptr || d->kind != Kind::kServo || goal > 1023) return false;
  mcu::CriticalSection cs;  // the control thread reads it whole
  d->goal = goal;
  return true;
}

void set_cycle(uint16_t tick) {
  LinkState& l = link();
  mcu::CriticalSection cs;
  l.cycle_tick = tick;
  l.cycle_set = tick != 0;
}

dxl::Result sync_goals() {
  MasterState& s = state();
  uint8_t ids[kMaxDevices];
  uint8_t data[2 * kMaxDevices];
  uint8_t n = 0;
  {
    mcu::CriticalSection cs;
    for (uint8_t i = 0; i < s.count; ++i) {
      const Device& d = s.devices[i];
      if (d.kind != Kind::kServo) continue;
      ids[n] = d.id;
      data[2 * n] = static_cast<uint8_t>(d.goal);
      data[2 * n + 1] = static_cast<uint8_t>(d.goal >> 8);
      ++n;
    }
  }
  if (n == 0) return dxl::Result::kOk;
  LinkState& l = link();
  os::lock(l.mutex);
  wait_sent();  // the link's buffer is free
  uint8_t length = dxl::build_sync_write(l.tx, sizeof l.tx, kGoalAddress, 2, ids, data, n);
  if (length != 0) mcu::uart::transmit(l.tx, length, 0);
  os::unlock(l.mutex);
  return length == 0 ? dxl::Result::kBadArgument : dxl::Result::kOk;
}

// The board the scan found, else the factory id (so the timeout is real).
Reply read_io(IoReading& out) {
  const Device* io = first_of(Kind::kIoBoard);
  uint8_t b[kIoLast - kIoFirst + 1];
  Reply r = read(io != nullptr ? io->id : kIoBoardFactoryId, kIoFirst, sizeof b, b);
  if (r.result != dxl::Result::kOk) return r;
  out.foot_contact = b[0];
  out.pitch = static_cast<int16_t>(b[44 - kIoFirst] | b[45 - kIoFirst] << 8);
  out.roll = static_cast<int16_t>(b[46 - kIoFirst] | b[47 - kIoFirst] << 8);
  return r;
}

Reply read_vision(uint8_t address, uint8_t count, uint8_t* out) {
  const Device* v = first_of(Kind::kVision);
  return read(v != nullptr ? v->id : kVisionFactoryId, address, count, out);
}

}  // namespace bus
