#include "pty_bridge.hpp"
#include "serial_port.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "realtime.hpp"

namespace host {

namespace {

using mcu::host::kMs;
using mcu::host::kUs;

// A client that stops reading must not make us hoard its answers forever.
constexpr std::size_t kMaxPendingToClient = 64 * 1024;
// While we or the devices talk the loop wakes often, so an answer reaches
// the client within this; when the bus is quiet it wakes less.
constexpr Time kBusyQuantum = 100 * kUs;
constexpr Time kIdleQuantum = 1 * kMs;
// How long our traffic counts as "lately" for active().
constexpr Time kActiveWindow = 20 * kMs;
// The most simulated time run between two looks at the pty.
constexpr Time kSlice = 1 * kMs;

timespec to_timespec(std::chrono::nanoseconds t) {
  int64_t ns = std::max<int64_t>(0, t.count());
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  return ts;
}

void sleep_for(std::chrono::nanoseconds t) {
  timespec ts = to_timespec(t);
  ppoll(nullptr, 0, &ts, nullptr);  // like nanosleep, but a signal ends it
}

}  // namespace

PtyBridge::PtyBridge(Scheduler& scheduler, SerialLine& line, uint8_t baud_register)
    : scheduler_(scheduler), line_(line), bit_time_(mcu::host::bit_time_of_register(baud_register)) {
  line_.attach(*this);
}

PtyBridge::~PtyBridge() {
  line_.detach(*this);
  if (fd_ >= 0) ::close(fd_);
}

bool PtyBridge::open(std::string* error) {
  auto fail = [&](const char* what) {
    if (error) *error = std::string(what) + ": " + strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return false;
  };
  if (fd_ >= 0) return true;
  fd_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (fd_ < 0) return fail("posix_openpt");
  if (grantpt(fd_) != 0) return fail("grantpt");
  if (unlockpt(fd_) != 0) return fail("unlockpt");
  char name[128];
  if (ptsname_r(fd_, name, sizeof name) != 0) return fail("ptsname");
  int flags = fcntl(fd_, F_GETFL);
  if (flags < 0 || fcntl(fd_, F_SETFL, flags | O_NONBLOCK) != 0) return fail("fcntl O_NONBLOCK");
  if (fcntl(fd_, F_SETFD, FD_CLOEXEC) != 0) return fail("fcntl FD_CLOEXEC");
  // On Linux the master's termios calls set the slave's: raw bytes, no echo,
  // no line discipline, as a serial adapter's port after a client's cfmakeraw.
  termios t;
  if (tcgetattr(fd_, &t) != 0) return fail("tcgetattr");
  cfmakeraw(&t);
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (tcsetattr(fd_, TCSANOW, &t) != 0) return fail("tcsetattr");
  client_speed_ = static_cast<unsigned>(cfgetospeed(&t));
  path_ = name;
  connected_ = false;
  return true;
}

void PtyBridge::announce(std::FILE* out) const {
  std::fprintf(out, "pty: %s\n", path_.c_str());
  std::fflush(out);
}

bool PtyBridge::check_hangup() {
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, 0) < 0) return !connected_;
  bool hung_up = (p.revents & (POLLHUP | POLLERR)) != 0;
  if (hung_up && connected_) {
    // The client went away: what it did not read is lost with it.
    bytes_dropped_ += to_client_.size();
    to_client_.clear();
  }
  connected_ = !hung_up;
  return hung_up;
}

bool PtyBridge::wait_for_client(std::chrono::nanoseconds timeout) {
  if (fd_ < 0 || (!connected_ && check_hangup())) {
    // Nobody there: the master reports POLLHUP at once and for as long as
    // no client has the slave open, so poll() cannot be our sleep.
    sleep_for(timeout);
    return false;
  }
  pollfd p{fd_, POLLIN, 0};
  timespec ts = to_timespec(timeout);
  int r = ppoll(&p, 1, &ts, nullptr);
  if (r <= 0) return false;  // the timeout, or a signal
  if (p.revents & (POLLHUP | POLLERR)) {
    check_hangup();
    sleep_for(timeout);
    return false;
  }
  return (p.revents & POLLIN) != 0;
}

void PtyBridge::pump_input() {
  if (fd_ < 0) return;
  uint8_t buffer[512];
  bool got = false;
  for (;;) {
    ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      to_send_.insert(to_send_.end(), buffer, buffer + n);
      bytes_to_bus_ += static_cast<uint64_t>(n);
      got = true;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || errno == EIO) check_hangup();
    break;  // EAGAIN: all read
  }
  if (got) last_activity_ = scheduler_.now();
  if (got) follow_client_speed();
  if (got && !transmitting_) send_next();
}

// A USB2Dynamixel talks at the rate its host program sets: so does the
// bridge, once a client sets a termios speed (the pty's termios are the
// slave's). Until then, and for speeds that are no Dynamixel rate (within
// 3 %), the bridge keeps its own.
void PtyBridge::follow_client_speed() {
  termios t;
  if (tcgetattr(fd_, &t) != 0) return;
  unsigned speed = static_cast<unsigned>(cfgetospeed(&t));
  if (speed == client_speed_) return;
  client_speed_ = speed;
  uint32_t baud = 0;
  if (!termios_baud(speed, baud)) return;
  long n = std::lround(2000000.0 / baud) - 1;
  if (n < 0 || n > 254 || std::fabs(2000000.0 / (n + 1) - baud) > 0.03 * baud) return;
  set_baud(static_cast<uint8_t>(n));
}

void PtyBridge::send_next() {
  if (to_send_.empty()) {
    transmitting_ = false;
    return;
  }
  transmitting_ = true;
  uint8_t byte = to_send_.front();
  to_send_.pop_front();
  line_.begin_frame(*this, byte, bit_time_);
  last_activity_ = scheduler_.now();
  // The adapter's UART puts the next start bit right after this stop bit.
  scheduler_.after(mcu::host::kBitsPerFrame * bit_time_, [this] { send_next(); });
}

void PtyBridge::frame_received(uint8_t byte, bool ok) {
  last_activity_ = scheduler_.now();
  if (!ok) {
    ++framing_errors_;
    return;
  }
  if (to_client_.size() >= kMaxPendingToClient) {
    ++bytes_dropped_;
    return;
  }
  to_client_.push_back(byte);
}

void PtyBridge::pump_output() {
  if (to_client_.empty()) return;
  if (fd_ < 0 || (!connected_ && check_hangup())) {
    bytes_dropped_ += to_client_.size();
    to_client_.clear();
    return;
  }
  std::size_t done = 0;
  while (done < to_client_.size()) {
    ssize_t n = ::write(fd_, to_client_.data() + done, to_client_.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      // EIO: the client is gone.
      check_hangup();
      bytes_dropped_ += to_client_.size() - done;
      done = to_client_.size();
    }
    break;  // EAGAIN: the client reads slowly; the rest goes next time
  }
  bytes_to_client_ += done;
  to_client_.erase(to_client_.begin(), to_client_.begin() + static_cast<std::ptrdiff_t>(done));
}

bool PtyBridge::active() const { return transmitting_ || scheduler_.now() - last_activity_ < kActiveWindow; }

PtyRunStats run_pty_bridge(Scheduler& scheduler, PtyBridge& bridge, const PtyRunOptions& options) {
  std::unique_ptr<StopOnSignals> signals;
  if (options.stop_on_signals) signals = std::make_unique<StopOnSignals>();
  auto stopped = [&] {
    return (options.stop && options.stop->load()) || (signals && StopOnSignals::flag().load());
  };
  const Time start = scheduler.now();
  const Time end = options.duration > 0 ? start + options.duration : Scheduler::kNever;
  const auto wall_start = RealtimePacer::Clock::now();
  RealtimePacer pacer(start, options.speed);

  // Runs the simulation up to the wall clock, handing the devices' bytes to
  // the client after every slice.
  auto catch_up = [&] {
    Time target = std::min(pacer.target(scheduler.now()), end);
    while (scheduler.now() < target && !stopped()) {
      scheduler.run_until(std::min(target, scheduler.now() + kSlice));
      bridge.pump_output();
    }
    bridge.pump_output();
  };

  while (!stopped() && scheduler.now() < end) {
    catch_up();
    if (scheduler.now() >= end) break;
    Time wake = std::min(scheduler.now() + (bridge.active() ? kBusyQuantum : kIdleQuantum), end);
    if (bridge.wait_for_client(pacer.wall_until(wake))) {
      // The client's bytes go on the wire at the simulated "now".
      catch_up();
      bridge.pump_input();
    }
  }

  PtyRunStats stats;
  stats.sim_time = scheduler.now() - start;
  stats.wall_time_s = std::chrono::duration<double>(RealtimePacer::Clock::now() - wall_start).count();
  stats.slips = pacer.slips();
  stats.max_lag = pacer.max_lag_seen();
  stats.signal = signals ? StopOnSignals::last_signal() : 0;
  return stats;
}

}  // namespace host
