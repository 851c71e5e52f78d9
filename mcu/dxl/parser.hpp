// The slave side's byte-wise instruction parser, fit for an RX interrupt:
// a few dozen cycles a byte, no buffering beyond what the packet needs.
//
// - Resynchronises on noise: anything but FF FF is skipped; FF FF FF is
//   taken as a header with a spare FF; a LEN below 2 starts the search anew.
// - Drops a partial packet whose next byte comes more than 100 ms later.
// - Follows a packet for another ID (not broadcast) by its LEN alone, no
//   checksum; with a Skip policy that can (the slave's: the UART drops
//   bytes in its interrupt, mcu::uart::skip), hands that rest to it at the
//   length and waits for the next header, and of a SYNC_WRITE the blocks
//   for other IDs from the first one's data on (Skip::skip_blocks), taking
//   the dropped bytes' sum and the parameters left at the next byte it is
//   given (this device's block's ID, or the checksum): the checksum is
//   checked as before.
// - Stores parameters only of packets addressed to this device (or
//   broadcast); of a SYNC_WRITE only the block for this device's ID, so a
//   SYNC_WRITE to any number of servos is followed in constant memory.
// - Stores at most Capacity parameters (the RX buffer): a device that takes
//   only short packets in (the vision module) sets a smaller one through
//   its table (dxl::max_params_of); Parser is the family's default.
#pragma once
#include <stdint.h>
#include "protocol.hpp"

namespace dxl {

template <uint8_t Capacity>
struct BasicPacket {
  static constexpr uint8_t kCapacity = Capacity;
  uint8_t id;
  uint8_t instruction;
  uint8_t param_count;          // stored parameters
  bool overflow;                // more parameters came than Capacity
  bool sync_includes_us;        // SYNC_WRITE: our block was in it, stored as addr, len, data
  uint8_t params[Capacity];
};

// The default Skip: bytes of others' packets are all fed and followed.
// A Skip that skips (kSkips) drops `count` bytes (skip) or a SYNC_WRITE's
// blocks for others (skip_blocks: mcu::uart's contract), and gives their
// sum and the parameters left (skipped_sum, skipped_left) once they have
// passed.
struct FollowForeign {
  static constexpr bool kSkips = false;
  static void skip(uint8_t) {}
  static void skip_blocks(uint8_t, uint8_t, uint8_t) {}
  static uint8_t skipped_sum() { return 0; }
  static uint8_t skipped_left() { return 0; }
};

template <uint8_t Capacity, class Skip = FollowForeign>
class BasicParser {
 public:
  using Packet = BasicPacket<Capacity>;
  enum Result : uint8_t {
    kNothing,        // keep feeding
    kPacket,         // a complete packet for this device or broadcast
    kBadChecksum,    // a complete packet for this device or broadcast, checksum wrong
  };

  void reset() { state_ = kWaitHeader1; }

  // Feeds one received byte; `now` is mcu::clock::ticks(). Packets for
  // other IDs are followed but never reported.
  Result feed(uint8_t byte, uint16_t now, uint8_t own_id) {
    // A parser that skips (the vision module's) is a function of its own:
    // its fields one ldd or std off `this`, not a 4-byte lds or sts each
    // where the slave is inlined (flash); the others stay inlined (the
    // servo's armed answers count the cycles).
    if (Skip::kSkips) {
      BasicParser* self = this;
#if defined(__AVR__)
      asm("" : "+r"(self));  // not a constant address: `this` stays a pointer
#endif
      return self->feed_apart(byte, now, own_id);
    }
    return step(byte, now, own_id);
  }

  // Valid after feed() returned kPacket or kBadChecksum, until the next feed()
  // (the slave executes a packet before it takes the next byte), and while
  // awaiting_checksum().
  const Packet& packet() const { return packet_; }

  // A packet for this device or broadcast is whole but for its checksum:
  // the slave can prepare the answer before the last byte (uart::transmit_on_byte).
  bool awaiting_checksum() const { return state_ == kWaitChecksum && keep_; }
  // In its parameters or at its checksum: awaiting_checksum() or
  // awaiting_last_parameter() may hold (one compare for every other byte).
  bool near_end() const { return state_ >= kParams; }
  // ... whole but for its last parameter and its checksum (packet() holds
  // every parameter but that one).
  bool awaiting_last_parameter() const { return state_ == kParams && remaining_ == 1 && keep_; }
  // Not known to be a packet this device will not answer: before its ID,
  // or addressed to this device alone (not a broadcast).
  bool may_answer() const { return state_ < kWaitLength || (keep_ && packet_.id != kBroadcastId); }
  // Waiting for a packet's first header byte, nothing of one under way.
  bool between_packets() const { return state_ == kWaitHeader1; }
  // Between packets, the receive path will find the next header itself
  // (mcu::uart::hunt): the next byte fed is a packet's ID, FF FF having
  // come just before it (no inter-byte timeout applies to it). A resync
  // (reset) undoes it.
  void hunted() { state_ = kHuntedId; }
  // The sum of the packet's bytes after FF FF so far: with the bytes still
  // to come, checksum included, it is 0xFF exactly when feed() will return
  // kPacket (the inter-byte timeout aside).
  uint8_t sum() const { return sum_; }
  // The byte that completes it as kPacket, unless the inter-byte timeout passes first.
  uint8_t expected_checksum() const { return checksum_final(sum_); }

 private:
  __attribute__((noinline)) Result feed_apart(uint8_t byte, uint16_t now, uint8_t own_id) {
    return step(byte, now, own_id);
  }
  __attribute__((always_inline)) inline Result step(uint8_t byte, uint16_t now, uint8_t own_id);
  // kHuntedId (hunted()) is a Skip parser's alone and turns into kWaitId at
  // the next byte, before any other member looks: last, so that the other
  // parsers' switch is theirs byte for byte (the servo's turnaround).
  enum State : uint8_t { kWaitHeader1, kWaitHeader2, kWaitId, kWaitLength, kWaitInstruction, kParams, kWaitChecksum, kHuntedId };
  void store(uint8_t byte, uint8_t own_id);

  State state_;
  uint8_t sum_;
  uint8_t remaining_;   // parameter bytes still to come
  uint8_t received_;    // parameter bytes received
  bool keep_;           // addressed to us or broadcast
  uint8_t sync_block_;  // SYNC_WRITE: bytes left in the current block, 0 = next is an ID
  uint8_t sync_ours_;   // SYNC_WRITE: the current block is ours (1), or was skipped (kSkippedBlock)
  static constexpr uint8_t kSkippedBlock = 2;  // its sum is added at the next byte
  uint16_t last_byte_at_;
  Packet packet_;
};

using Packet = BasicPacket<kMaxParams>;
using Parser = BasicParser<kMaxParams>;

}  // namespace dxl

#include "parser_impl.hpp"
