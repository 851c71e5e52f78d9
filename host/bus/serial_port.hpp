// A real serial port (a USB2Dynamixel, or the pty bridge's /dev/pts/N) as
// the transport dxl::Master needs: raw 8N1 termios, reads with a timeout.
#pragma once
#include <cstdint>
#include <string>
#include "mcu/dxl/master.hpp"

namespace host {

// The termios speed constant of `baud` (B1000000 for 1000000), or false
// when the OS has none for it.
bool termios_speed(uint32_t baud, unsigned& speed);
// The rate of a termios speed constant, or false when it is none of ours.
bool termios_baud(unsigned speed, uint32_t& baud);
// The rates termios_speed() knows, for messages: "9600 19200 ...".
std::string termios_speeds_list();

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens `path` raw at `baud`; false with the reason in `error`.
  bool open(const std::string& path, uint32_t baud, std::string* error = nullptr);
  void close();
  bool is_open() const { return fd_ >= 0; }

  // Transport
  void send(const uint8_t* bytes, uint8_t length);   // returns once written
  bool receive(uint8_t& byte, uint32_t timeout_us);  // false on timeout
  void discard_input();

 private:
  int fd_ = -1;
  uint8_t buffer_[256];
  std::size_t buffered_ = 0;
  std::size_t next_ = 0;
};

using PortMaster = dxl::Master<SerialPort>;

}  // namespace host
