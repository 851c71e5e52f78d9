// Dynamixel Protocol 1.0: the constants every part of the family shares.
//
//   instruction  FF FF ID LEN INSTR P1..Pn CHK     LEN = n + 2
//   status       FF FF ID LEN ERROR P1..Pn CHK
//   CHK = ~(ID + LEN + INSTR/ERROR + P1 + ... + Pn) & 0xFF
#pragma once
#include <stdint.h>
#include "../hal/clock.hpp"

namespace dxl {

constexpr uint8_t kHeader = 0xFF;
constexpr uint8_t kBroadcastId = 254;
constexpr uint8_t kMaxId = 253;

enum Instruction : uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kReset = 0x06,
  kSyncWrite = 0x83,
  kBulkRead = 0x92,
};

// Status error bits (ROBOTIS e-manual, Protocol 1.0 status packet).
enum Error : uint8_t {
  kInputVoltageError = 1 << 0,
  kAngleLimitError = 1 << 1,
  kOverheatingError = 1 << 2,
  kRangeError = 1 << 3,
  kChecksumError = 1 << 4,
  kOverloadError = 1 << 5,
  kInstructionError = 1 << 6,
};

// Status return level (register 16).
enum StatusReturnLevel : uint8_t { kReturnPingOnly = 0, kReturnPingAndRead = 1, kReturnAll = 2 };

// Parameter bytes one packet may carry to a slave that stores it. Longer
// packets are still followed to their checksum, so the parser stays in step,
// but a slave answers them with an error. A SYNC_WRITE only stores the
// block of its own ID, so any number of servos fits.
constexpr uint8_t kMaxParams = 64;

// A device answers at most this many data bytes in one status packet.
constexpr uint8_t kMaxReadLength = 64;
constexpr uint8_t kMaxStatusLength = kMaxReadLength + 6;

// Bytes further apart than this belong to different packets (200 ticks at 2 kHz).
constexpr uint16_t kInterByteTimeoutTicks = mcu::clock::ticks_of_ms(100);

inline uint8_t checksum_add(uint8_t sum, uint8_t byte) { return static_cast<uint8_t>(sum + byte); }
inline uint8_t checksum_final(uint8_t sum) { return static_cast<uint8_t>(~sum); }

// Checksum of a whole packet buffer `FF FF ID LEN ... ` of `length` bytes
// (without the checksum byte itself).
inline uint8_t packet_checksum(const uint8_t* packet, uint8_t length) {
  uint8_t sum = 0;
  for (uint8_t i = 2; i < length; ++i) sum = checksum_add(sum, packet[i]);
  return checksum_final(sum);
}

}  // namespace dxl
