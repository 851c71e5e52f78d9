// What the bus tools (tools/dxl, tools/motion_edit) share: their exit
// codes, numbers on the command line, a transaction's outcome in words, and
// the port opened for the family's master core (host::PortMaster over a
// real serial port or robot_sim --pty's pseudo-terminal).
#pragma once
#include <cerrno>
#include <cstdlib>
#include <string>

#include "host/bus/serial_port.hpp"

namespace tool {

constexpr int kExitOk = 0;
constexpr int kExitDevice = 1;  // no answer, or an answer with an error
constexpr int kExitUsage = 2;   // bad arguments, a bad file, a port that would not open

// Parses a whole string as a number (decimal or 0x hex) in [min, max].
inline bool number(const char* text, long min, long max, long& out) {
  if (!text || !*text) return false;
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(text, &end, 0);
  if (errno != 0 || *end != '\0' || v < min || v > max) return false;
  out = v;
  return true;
}

// A failed transaction in words ("no answer (timeout)").
inline const char* result_text(dxl::Result r) {
  return r == dxl::Result::kTimeout       ? "no answer (timeout)"
         : r == dxl::Result::kBadChecksum ? "answer with a bad checksum"
         : r == dxl::Result::kWrongId     ? "answer from another ID"
         : r == dxl::Result::kTooLong     ? "answer of unexpected length"
                                          : dxl::result_name(r);
}

struct PortOptions {
  std::string port;
  long baud = 1000000;
  long timeout_ms = 20;  // per status byte
  long retries = 1;
};

// Opens the port and sets the master's timeout and retries; false with the reason.
inline bool open_port(const PortOptions& o, host::SerialPort& port, host::PortMaster& master, std::string& error) {
  if (!port.open(o.port, static_cast<uint32_t>(o.baud), &error)) return false;
  master.timeout_us = static_cast<uint32_t>(o.timeout_ms * 1000);
  master.retries = static_cast<uint8_t>(o.retries);
  return true;
}

}  // namespace tool
