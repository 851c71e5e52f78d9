// The CM5's serial port carries two things (thesis 4.2.2: the 2007 robot's
// serial terminal, the 2008/2009 robots' serial-to-WLAN bridge on the same
// port): typed command lines for the terminal and the team station's binary
// packets. This splits the byte stream between them:
//
//   - a line is the bytes up to '\r' or '\n'; empty lines are skipped (a
//     terminal sends "\r\n"); a line longer than kConsoleLineBytes - 1 or
//     with a byte outside printable ASCII (a corrupt line: noise, a wrong
//     baud rate) is reported bad as a whole and never reaches the terminal;
//   - a packet's first byte, the magic 'F' (0x46, docs/comm.md), at the
//     start of a line switches to the stream decoder (comm/stream): every
//     byte goes there until a packet completes (it is applied by the
//     station) or kStreamIdleMs pass without a byte. The commands are lower
//     case, so no command line begins with 'F'.
#pragma once
#include <stdint.h>
#include "station.hpp"

namespace comm {

constexpr uint8_t kConsoleLineBytes = 32;  // the longest command line is 15 characters
constexpr uint8_t kStreamIdleMs = 20;      // a packet's 26 bytes take 4.5 ms at 57600 baud

enum class ConsoleEvent : uint8_t {
  kNone,     // the byte was taken
  kLine,     // a command line is complete: ConsoleLine::line, 0-terminated
  kBadLine,  // a line too long or with a corrupt byte ended: nothing to run
  kPacket,   // a station packet completed: ConsoleLine::last_reject says how it went
};

struct ConsoleLine {
  char line[kConsoleLineBytes];
  uint8_t length;
  bool bad;        // the line so far is too long or corrupt
  bool in_stream;  // bytes go to the station's stream decoder
  uint32_t last_byte_ms;
  Reject last_reject;
  uint16_t bad_lines, packets;
};

void console_line_init(ConsoleLine& console);
// One received byte at now_ms; a packet it completes is applied to world.
ConsoleEvent console_line_feed(ConsoleLine& console, Station& station, world::WorldModel& world, uint8_t byte,
                               uint32_t now_ms);
// Called between bytes: ends the stream mode after kStreamIdleMs of silence.
void console_line_idle(ConsoleLine& console, Station& station, uint32_t now_ms);

}  // namespace comm
