#include "stream.hpp"

namespace comm {

void stream_reset(StreamParser& parser) { parser = StreamParser{}; }

namespace {

// The length the header announces, or 0 if no packet type has it.
uint8_t announced_length(const uint8_t* header) {
  const uint8_t payload = header[6];
  const bool status = header[3] == static_cast<uint8_t>(PacketType::kStatus) && payload == kStatusPayloadBytes;
  const bool server = header[3] == static_cast<uint8_t>(PacketType::kServer) && payload == kServerPayloadBytes;
  return status || server ? static_cast<uint8_t>(kHeaderBytes + payload + kCrcBytes) : 0;
}

void saturating_increment(uint8_t& count) {
  if (count < 0xFF) ++count;
}

void drop_front(StreamParser& parser, uint8_t bytes) {
  for (uint8_t i = bytes; i < parser.count; ++i) parser.buffer[i - bytes] = parser.buffer[i];
  parser.count = static_cast<uint8_t>(parser.count - bytes);
}

// Drops the buffer's first byte and starts again at the next magic byte
// in what is left.
void resync(StreamParser& parser) {
  uint8_t start = 1;
  while (start < parser.count && parser.buffer[start] != kMagic0) ++start;
  saturating_increment(parser.dropped);
  drop_front(parser, start);
}

bool crc_ok(const uint8_t* packet, uint8_t length) {
  const uint16_t crc = static_cast<uint16_t>(packet[length - 2] | packet[length - 1] << 8);
  return crc == crc16(packet + 2, static_cast<uint8_t>(length - 4));
}

// Whether the bytes held so far can begin a packet.
bool plausible(const StreamParser& parser) {
  if (parser.count >= 1 && parser.buffer[0] != kMagic0) return false;
  if (parser.count >= 2 && parser.buffer[1] != kMagic1) return false;
  if (parser.count >= kHeaderBytes && announced_length(parser.buffer) == 0) return false;
  return true;
}

}  // namespace

// The buffer never overflows: what it holds is at most one packet's start
// (shorter than kMaxPacketBytes) or, after a hand-on, the packet and fewer
// bytes than a packet beyond it.
uint8_t stream_feed(StreamParser& parser, uint8_t byte) {
  if (parser.handed) {
    drop_front(parser, parser.handed);
    parser.handed = 0;
  }
  parser.buffer[parser.count++] = byte;
  for (;;) {
    while (parser.count > 0 && !plausible(parser)) resync(parser);
    if (parser.count < kHeaderBytes) return 0;
    const uint8_t length = announced_length(parser.buffer);
    if (parser.count < length) return 0;
    if (crc_ok(parser.buffer, length)) {
      parser.handed = length;
      return length;
    }
    saturating_increment(parser.bad_checksum);
    resync(parser);
  }
}

}  // namespace comm
