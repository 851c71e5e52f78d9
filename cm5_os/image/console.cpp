// The console thread: USART1's bytes (mcu/hal/console.hpp, polled every
// kConsolePollMs) split by comm::ConsoleLine into command lines for the
// terminal and packets for the team station; one answer a line; once the
// bridge has been heard, the station's status every kStatusPeriodMs.
// Answers end in "\r\n" for a terminal.
#include "cm5_os/bus/master.hpp"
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

// The terminal's `rec`: torque off, then every joint's present position
// (ids 1..kMotionJoints), 0xFFFF for one that did not answer.
bool read_positions(void*, uint16_t* positions) {
  for (uint8_t i = 0; i < csbp::kMotionJoints; ++i) {
    const uint8_t id = static_cast<uint8_t>(i + 1);
    positions[i] = 0xFFFF;
    if (!bus::find(id)) continue;
    bus::write_word(id, 24, 0);
    uint16_t position = 0;
    if (bus::read_word(id, 36, position).result == dxl::Result::kOk) positions[i] = position;
  }
  return true;
}

const char kBadLine[] MCU_FLASH = "error: bad line (a corrupt byte or too long)\r\n";

comm::Decision decision(const csbp::Planner& p) {
  return comm::Decision{csbp::role_status(p.role).scenario, csbp::behaviour_status(p.behaviour).scenario,
                        csbp::motion_status(p.motion).scenario};
}

}  // namespace

void console_thread(void*) {
  Robot& r = robot();
  mcu::console::init();
  comm::Terminal terminal{&r.world, &r.planner, read_positions, nullptr};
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
