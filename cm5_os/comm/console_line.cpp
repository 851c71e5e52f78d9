#include "console_line.hpp"

namespace comm {

void console_line_init(ConsoleLine& console) {
  console = ConsoleLine{};
  console.last_reject = Reject::kNone;
}

void console_line_idle(ConsoleLine& console, Station& station, uint32_t now_ms) {
  if (console.in_stream && now_ms - console.last_byte_ms >= kStreamIdleMs) {
    console.in_stream = false;
    stream_reset(station.parser);
  }
}

ConsoleEvent console_line_feed(ConsoleLine& console, Station& station, world::WorldModel& world, uint8_t byte,
                               uint32_t now_ms) {
  console_line_idle(console, station, now_ms);
  console.last_byte_ms = now_ms;
  if (!console.in_stream && console.length == 0 && !console.bad && byte == kMagic0) {
    console.in_stream = true;
    stream_reset(station.parser);
  }
  if (console.in_stream) {
    const uint8_t length = stream_feed(station.parser, byte);
    if (length == 0) return ConsoleEvent::kNone;
    console.last_reject = station_apply(station, world, station.parser.buffer, length, now_ms);
    console.in_stream = false;
    console.packets = static_cast<uint16_t>(console.packets + 1);
    return ConsoleEvent::kPacket;
  }
  if (byte == '\r' || byte == '\n') {
    if (console.length == 0 && !console.bad) return ConsoleEvent::kNone;  // the last line stays readable
    const bool bad = console.bad;
    const uint8_t length = console.length;
    console.line[length] = 0;
    console.length = 0;
    console.bad = false;
    if (bad) {
      console.bad_lines = static_cast<uint16_t>(console.bad_lines + 1);
      return ConsoleEvent::kBadLine;
    }
    return length ? ConsoleEvent::kLine : ConsoleEvent::kNone;
  }
  if ((byte == '\b' || byte == 0x7F) && !console.bad) {  // backspace, as a terminal sends it
    if (console.length) --console.length;
    return ConsoleEvent::kNone;
  }
  if (byte < ' ' && byte != '\t') console.bad = true;
  if (byte > '~') console.bad = true;
  if (console.length + 1 >= kConsoleLineBytes) console.bad = true;
  if (!console.bad) console.line[console.length++] = static_cast<char>(byte);
  else if (console.length == 0) console.length = 1;  // a bad first byte still starts a line: no magic after it
  return ConsoleEvent::kNone;
}

}  // namespace comm
