// The master side of Protocol 1.0: building instructions, parsing status
// packets, and transactions with timeout and retries over any transport.
// Used by cm5_os on the bus, by the host tools and by the tests.
#pragma once
#include <stdint.h>
#include "protocol.hpp"

namespace dxl {

// Writes `FF FF id LEN instruction params CHK` to `out`; returns its length,
// 0 when it does not fit in `capacity` or has more than 253 parameters.
uint8_t build_instruction(uint8_t* out, uint8_t capacity, uint8_t id, uint8_t instruction, const uint8_t* params,
                          uint8_t param_count);

// SYNC_WRITE of `data_length` bytes at `address` to `count` servos: ids[i]
// gets data[i * data_length ...]. Returns the length, 0 when it does not fit.
uint8_t build_sync_write(uint8_t* out, uint16_t capacity, uint8_t address, uint8_t data_length, const uint8_t* ids,
                         const uint8_t* data, uint8_t count);

struct Status {
  uint8_t id;
  uint8_t error;
  uint8_t param_count;
  uint8_t params[kMaxReadLength];
};

// Byte-wise status parser, resynchronising like the slave's.
class StatusParser {
 public:
  enum Result : uint8_t { kNothing, kStatus, kBadChecksum, kTooLong };
  void reset() { state_ = 0; }
  Result feed(uint8_t byte);
  const Status& status() const { return status_; }

 private:
  uint8_t state_ = 0;
  uint8_t sum_ = 0;
  uint8_t remaining_ = 0;
  bool too_long_ = false;
  Status status_{};
};

enum class Result : uint8_t {
  kOk,             // answered; the status's error byte is in last_error()
  kTimeout,        // no status within the timeout, after every retry
  kBadChecksum,    // a status came with a wrong checksum, after every retry
  kWrongId,        // a status came from another ID
  kTooLong,        // the answer does not fit in Status
  kBadArgument,    // the request itself is malformed
};
const char* result_name(Result r);

// A transport supplies:
//   void send(const uint8_t* bytes, uint8_t length);  // returns once sent
//   bool receive(uint8_t& byte, uint32_t timeout_us);  // false on timeout
//   void discard_input();
// kPacketBytes bounds an instruction (the buffer transact() and write()
// build it in, on the caller's stack): 255 takes any, a small one suits a
// thread's stack on the CM5 (cm5_os/bus/master.cpp: 32).
template <class Transport, uint8_t kPacketBytes = 255>
class Master {
  static_assert(kPacketBytes >= 8, "an instruction with two parameters fits");
 public:
  explicit Master(Transport& transport) : transport_(transport) {}

  uint32_t timeout_us = 10000;   // per status byte
  uint8_t retries = 2;           // after the first try

  Result ping(uint8_t id) { return transact(id, kPing, nullptr, 0); }
  Result read(uint8_t id, uint8_t address, uint8_t count, uint8_t* out) {
    if (count == 0 || count > kMaxReadLength) return Result::kBadArgument;
    uint8_t params[2] = {address, count};
    Result r = transact(id, kRead, params, 2);
    if (r != Result::kOk) return r;
    if (status_.param_count != count && status_.error == 0) return Result::kTooLong;
    for (uint8_t i = 0; i < status_.param_count && i < count; ++i) out[i] = status_.params[i];
    return r;
  }
  Result read_word(uint8_t id, uint8_t address, uint16_t& value) {
    uint8_t b[2] = {0, 0};
    Result r = read(id, address, 2, b);
    value = static_cast<uint16_t>(b[0] | (b[1] << 8));
    return r;
  }
  Result write(uint8_t id, uint8_t address, const uint8_t* data, uint8_t count) {
    return write_like(kWrite, id, address, data, count);
  }
  Result write_byte(uint8_t id, uint8_t address, uint8_t value) { return write(id, address, &value, 1); }
  Result write_word(uint8_t id, uint8_t address, uint16_t value) {
    uint8_t b[2] = {static_cast<uint8_t>(value), static_cast<uint8_t>(value >> 8)};
    return write(id, address, b, 2);
  }
  Result reg_write(uint8_t id, uint8_t address, const uint8_t* data, uint8_t count) {
    return write_like(kRegWrite, id, address, data, count);
  }
  Result action(uint8_t id = kBroadcastId) { return transact(id, kAction, nullptr, 0); }
  Result factory_reset(uint8_t id) { return transact(id, kReset, nullptr, 0); }

  // SYNC_WRITE is broadcast: nothing answers, so there is nothing to wait for.
  Result sync_write(uint8_t address, uint8_t data_length, const uint8_t* ids, const uint8_t* data, uint8_t count) {
    uint8_t packet[kPacketBytes];
    uint8_t n = build_sync_write(packet, sizeof packet, address, data_length, ids, data, count);
    if (n == 0) return Result::kBadArgument;
    transport_.send(packet, n);
    return Result::kOk;
  }

  // Pings every ID in [first, last]; calls found(id, model_number) for each
  // that answers. Returns how many did.
  template <class Found>
  uint8_t scan(uint8_t first, uint8_t last, Found found) {
    uint8_t saved_retries = retries;
    retries = 0;
    uint8_t n = 0;
    for (uint16_t id = first; id <= last && id <= kMaxId; ++id) {
      if (ping(static_cast<uint8_t>(id)) != Result::kOk) continue;
      uint16_t model = 0;
      read_word(static_cast<uint8_t>(id), 0, model);
      found(static_cast<uint8_t>(id), model);
      ++n;
    }
    retries = saved_retries;
    return n;
  }

  // The error byte of the last status received.
  uint8_t last_error() const { return status_.error; }
  const Status& last_status() const { return status_; }

  // Sends one instruction and, unless broadcast, waits for its status.
  Result transact(uint8_t id, uint8_t instruction, const uint8_t* params, uint8_t count) {
    uint8_t packet[kPacketBytes];
    uint8_t n = build_instruction(packet, sizeof packet, id, instruction, params, count);
    if (n == 0) return Result::kBadArgument;
    Result r = Result::kTimeout;
    for (uint8_t attempt = 0; attempt <= retries; ++attempt) {
      transport_.discard_input();
      transport_.send(packet, n);
      if (id == kBroadcastId) return Result::kOk;
      r = await_status(id);
      if (r == Result::kOk || r == Result::kWrongId) return r;
    }
    return r;
  }

 private:
  Result write_like(uint8_t instruction, uint8_t id, uint8_t address, const uint8_t* data, uint8_t count) {
    if (count == 0 || count > kPacketBytes - 7) return Result::kBadArgument;
    uint8_t params[kPacketBytes - 6];
    params[0] = address;
    for (uint8_t i = 0; i < count; ++i) params[1 + i] = data[i];
    return transact(id, instruction, params, static_cast<uint8_t>(count + 1));
  }

  Result await_status(uint8_t id) {
    parser_.reset();
    uint8_t byte;
    while (transport_.receive(byte, timeout_us)) {
      StatusParser::Result r = parser_.feed(byte);
      if (r == StatusParser::kNothing) continue;
      if (r == StatusParser::kBadChecksum) return Result::kBadChecksum;
      if (r == StatusParser::kTooLong) return Result::kTooLong;
      status_ = parser_.status();
      return status_.id == id ? Result::kOk : Result::kWrongId;
    }
    return Result::kTimeout;
  }

  Transport& transport_;
  StatusParser parser_;
  Status status_{};
};

}  // namespace dxl
