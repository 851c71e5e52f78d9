// Team packets over the serial line to the serial-to-WLAN bridge (thesis
// 4.2.2; on the CM5 its second USART): the bridge sends each packet it gets
// as one UDP datagram and writes each datagram it receives down the line,
// so the robot sees a byte stream of packets. This parser frames them: it
// hunts for the magic, bounds the length by the header, checks the CRC and
// hands a whole packet on; after a bad header or CRC it looks for the next
// magic in the bytes it already holds, so a packet cut short costs only
// itself. 31 bytes.
#pragma once
#include <stdint.h>
#include "packet.hpp"

namespace comm {

struct StreamParser {
  uint8_t buffer[kMaxPacketBytes];
  uint8_t count;
  uint8_t handed;        // the packet handed on last, dropped at the next byte
  uint8_t dropped;       // bytes skipped while hunting, saturating
  uint8_t bad_checksum;  // frames whose CRC failed, saturating
};

void stream_reset(StreamParser& parser);

// Feeds one byte. Returns the length of the packet completed by it (its
// bytes at parser.buffer until the next call), or 0. What cannot be a
// packet is line noise: skipped and counted, never handed on.
uint8_t stream_feed(StreamParser& parser, uint8_t byte);

}  // namespace comm
