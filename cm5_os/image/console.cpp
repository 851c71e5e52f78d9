// The console thread: USART1's bytes (mcu/hal/console.hpp, polled every
// kConsolePollMs) split by comm::ConsoleLine into command lines for the
// terminal and packets for the team station; one answer a line; once the
// bridge has been heard, the station's status every kStatusPeriodMs.
// Answers end in "\r\n" for a terminal.
#include "cm5_os/comm/terminal.hpp"
#include "cm5_os/os/scheduler.hpp"
#include "mcu/hal/console.hpp"
#include "robot.hpp"

namespace image {

namespace {

void send(const uint8_t* data, uint8_t length) {
  for (;;) {
    const uint8_t n = mcu::console::write(data, length);
    data += n;
    length = static_cast<uint8_t>(length - n);
    if (length == 0) return;
    os::sleep(1);  // the ring drains a byte every 174 us
  }
}

void send_text(const char* text) {
  for (const char* p = text; *p; ++p) {
    if (*p == '\n') send(reinterpret_cast<const uint8_t*>("\r"), 1);
    send(reinterpret_cast<const uint8_t*>(p), 1);
  }
}

void send_text(mcu::FlashString text) {
  for (const char* p = text.chars;; ++p) {
    const char c = mcu::flash_read(p);
    if (c == 0) return;
    send(reinterpret_cast<const uint8_t*>(&c), 1);
  }
}

const char kBadLine[] MCU_FLASH = "error: bad line (a corrupt byte or too long)\r\n";

comm::Decision decision(const csbp::Planner& p) {
  return comm::Decision{csbp::role_status(p.role).scenario, csbp::behaviour_status(p.behaviour).scenario,
                        csbp::motion_status(p.motion).scenario};
}

}  // namespace

void console_thread(void*) {
  Robot& r = robot();
  robot_init();
  mcu::console::init();
  // No `rec` here: a bus transaction's 250 bytes of stack on top of this
  // thread's do not fit the pool (docs/cm5_os.md); it answers an error.
  comm::Terminal terminal{&r.world, &r.planner, nullptr, nullptr};
  Clock clock{0, os::ticks()};
  char reply[comm::kTerminalReplyBytes];
  uint8_t packet[comm::kMaxPacketBytes];
  for (;;) {
    uint8_t byte;
    while (mcu::console::read(byte)) {
      const uint32_t now = clock_now(clock);
      os::lock(r.mutex);
      const comm::ConsoleEvent event = comm::console_line_feed(r.console, r.station, r.world, byte, now);
      if (event == comm::ConsoleEvent::kPacket && r.console.last_reject == comm::Reject::kNone) r.bridge_heard = true;
      if (event == comm::ConsoleEvent::kLine) comm::terminal_command(terminal, r.console.line, reply);
      os::unlock(r.mutex);
      if (event == comm::ConsoleEvent::kLine) send_text(reply);
      if (event == comm::ConsoleEvent::kBadLine) send_text(mcu::FlashString{kBadLine});
    }
    const uint32_t now = clock_now(clock);
    os::lock(r.mutex);
    comm::console_line_idle(r.console, r.station, now);
    const uint8_t length = r.bridge_heard ? comm::station_status_due(r.station, r.world, decision(r.planner), now, packet) : 0;
    os::unlock(r.mutex);
    if (length) send(packet, length);
    os::sleep(kConsolePollMs);
  }
}

}  // namespace image
