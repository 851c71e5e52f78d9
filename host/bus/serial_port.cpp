#include "serial_port.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <chrono>

namespace host {

namespace {

struct Speed {
  uint32_t baud;
  speed_t constant;
};

const Speed kSpeeds[] = {
    {9600, B9600},     {19200, B19200},   {38400, B38400},   {57600, B57600},   {115200, B115200},
    {230400, B230400},
#ifdef B460800
    {460800, B460800},
#endif
#ifdef B500000
    {500000, B500000},
#endif
#ifdef B576000
    {576000, B576000},
#endif
#ifdef B921600
    {921600, B921600},
#endif
#ifdef B1000000
    {1000000, B1000000},
#endif
#ifdef B1152000
    {1152000, B1152000},
#endif
#ifdef B1500000
    {1500000, B1500000},
#endif
#ifdef B2000000
    {2000000, B2000000},
#endif
#ifdef B2500000
    {2500000, B2500000},
#endif
#ifdef B3000000
    {3000000, B3000000},
#endif
#ifdef B3500000
    {3500000, B3500000},
#endif
#ifdef B4000000
    {4000000, B4000000},
#endif
};

}  // namespace

bool termios_speed(uint32_t baud, unsigned& speed) {
  for (const Speed& s : kSpeeds) {
    if (s.baud == baud) {
      speed = static_cast<unsigned>(s.constant);
      return true;
    }
  }
  return false;
}

bool termios_baud(unsigned speed, uint32_t& baud) {
  for (const Speed& s : kSpeeds) {
    if (static_cast<unsigned>(s.constant) == speed) {
      baud = s.baud;
      return true;
    }
  }
  return false;
}

std::string termios_speeds_list() {
  std::string s;
  for (const Speed& sp : kSpeeds) {
    if (!s.empty()) s += ' ';
    s += std::to_string(sp.baud);
  }
  return s;
}

SerialPort::~SerialPort() { close(); }

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffered_ = next_ = 0;
}

bool SerialPort::open(const std::string& path, uint32_t baud, std::string* error) {
  close();
  unsigned speed = 0;
  if (!termios_speed(baud, speed)) {
    if (error) *error = "baud " + std::to_string(baud) + " has no termios speed here (known: " + termios_speeds_list() + ")";
    return false;
  }
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    if (error) *error = path + ": " + strerror(errno);
    return false;
  }
  termios t;
  if (tcgetattr(fd_, &t) != 0) {
    if (error) *error = path + ": not a serial port (" + strerror(errno) + ")";
    close();
    return false;
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, static_cast<speed_t>(speed)) != 0 || cfsetospeed(&t, static_cast<speed_t>(speed)) != 0 ||
      tcsetattr(fd_, TCSANOW, &t) != 0) {
    if (error) *error = path + ": cannot set " + std::to_string(baud) + " baud (" + strerror(errno) + ")";
    close();
    return false;
  }
  tcflush(fd_, TCIOFLUSH);
  return true;
}

void SerialPort::send(const uint8_t* bytes, uint8_t length) {
  std::size_t done = 0;
  while (fd_ >= 0 && done < length) {
    ssize_t n = ::write(fd_, bytes + done, length - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      poll(&p, 1, 10);
    } else {
      return;  // the port is gone; the answer's timeout will say so
    }
  }
}

bool SerialPort::receive(uint8_t& byte, uint32_t timeout_us) {
  if (next_ < buffered_) {
    byte = buffer_[next_++];
    return true;
  }
  if (fd_ < 0) return false;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::microseconds(timeout_us);
  for (;;) {
    ssize_t n = ::read(fd_, buffer_, sizeof buffer_);
    if (n > 0) {
      buffered_ = static_cast<std::size_t>(n);
      next_ = 1;
      byte = buffer_[0];
      return true;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    timespec ts{static_cast<time_t>(left / 1000000000), static_cast<long>(left % 1000000000)};
    if (ppoll(&p, 1, &ts, nullptr) == 0) return false;
    if ((p.revents & (POLLHUP | POLLERR)) && !(p.revents & POLLIN)) return false;
  }
}

void SerialPort::discard_input() {
  buffered_ = next_ = 0;
  if (fd_ < 0) return;
  tcflush(fd_, TCIFLUSH);
  uint8_t scratch[256];
  while (::read(fd_, scratch, sizeof scratch) > 0) {
  }
}

}  // namespace host
