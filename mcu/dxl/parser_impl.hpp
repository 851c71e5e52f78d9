// BasicParser's byte-wise state machine (parser.hpp).
#pragma once

namespace dxl {

template <uint8_t Capacity, class Skip>
typename BasicParser<Capacity, Skip>::Result BasicParser<Capacity, Skip>::step(uint8_t byte, uint16_t now, uint8_t own_id) {
  if (Skip::kSkips && sync_ours_ == kSkippedBlock) {  // a SYNC_WRITE's blocks skipped (store)
    sum_ = checksum_add(sum_, Skip::skipped_sum());
    remaining_ = Skip::skipped_left();  // this byte among them: an ID, or (0) the checksum
    state_ = remaining_ != 0 ? kParams : kWaitChecksum;
    sync_ours_ = false;
  }
  if (Skip::kSkips && state_ == kHuntedId) {
    state_ = kWaitId;  // FF FF came just before this byte (the UART's hunt): no timeout
  } else if (state_ != kWaitHeader1 && static_cast<uint16_t>(now - last_byte_at_) > kInterByteTimeoutTicks) {
    state_ = kWaitHeader1;  // the rest of that packet never came
  }
  last_byte_at_ = now;

  switch (state_) {
    case kWaitHeader1:
      if (byte == kHeader) state_ = kWaitHeader2;
      return kNothing;
    case kWaitHeader2:
      state_ = byte == kHeader ? kWaitId : kWaitHeader1;
      return kNothing;
    case kWaitId:
      if (byte == kHeader) return kNothing;  // FF FF FF: a spare header byte
      packet_.id = byte;
      keep_ = byte == own_id || byte == kBroadcastId;
      sum_ = byte;
      state_ = kWaitLength;
      return kNothing;
    case kWaitLength:
      if (byte < 2) {
        state_ = kWaitHeader1;  // no room for the instruction and checksum
        return kNothing;
      }
      if (Skip::kSkips && !keep_) {  // another device's packet: its LEN bytes skipped whole
        Skip::skip(byte);
        state_ = kWaitHeader1;
        return kNothing;
      }
      remaining_ = static_cast<uint8_t>(byte - 2);
      sum_ = checksum_add(sum_, byte);
      state_ = kWaitInstruction;
      return kNothing;
    case kWaitInstruction:
      packet_.instruction = byte;
      packet_.param_count = 0;
      packet_.overflow = false;
      packet_.sync_includes_us = false;
      received_ = 0;
      sync_block_ = 0;
      sync_ours_ = false;
      sum_ = checksum_add(sum_, byte);
      state_ = remaining_ != 0 ? kParams : kWaitChecksum;
      return kNothing;
    case kParams:
      sum_ = checksum_add(sum_, byte);
      if (keep_) store(byte, own_id);
      ++received_;
      if (--remaining_ == 0) state_ = kWaitChecksum;
      return kNothing;
    case kWaitChecksum:
    default:
      state_ = kWaitHeader1;
      if (!keep_) return kNothing;
      return checksum_final(sum_) == byte ? kPacket : kBadChecksum;
  }
}

template <uint8_t Capacity, class Skip>
void BasicParser<Capacity, Skip>::store(uint8_t byte, uint8_t own_id) {
  if (packet_.instruction != kSyncWrite || received_ < 2) {
    // SYNC_WRITE's first two parameters (address, data length) are stored
    // like any others.
    if (packet_.param_count < Capacity) packet_.params[packet_.param_count++] = byte;
    else packet_.overflow = true;
    return;
  }
  uint8_t block_data = packet_.params[1];
  if (sync_block_ == 0) {  // an ID starts the next block
    sync_ours_ = byte == own_id && !packet_.sync_includes_us;
    if (sync_ours_) {
      packet_.sync_includes_us = true;
    } else if (Skip::kSkips && block_data != 0 && block_data < remaining_) {
      // Another's block, inside the packet (remaining_ counts this ID):
      // its data and the blocks for others after it skipped; the next byte
      // sets remaining_ (feed), which kParams' decrement keeps off 0 here.
      Skip::skip_blocks(block_data, static_cast<uint8_t>(remaining_ - 1 - block_data), own_id);
      sync_ours_ = kSkippedBlock;
      remaining_ = 2;
      return;
    }
    sync_block_ = block_data;
    return;
  }
  --sync_block_;
  if (!sync_ours_) return;
  if (packet_.param_count < Capacity) packet_.params[packet_.param_count++] = byte;
  else packet_.overflow = true;
}

}  // namespace dxl
