// The pty bridge: a pseudo-terminal that behaves like a USB2Dynamixel
// adapter plugged into the virtual bus, so DynamixelSDK, pypot, the dxl
// tool or a terminal program can talk to the simulated devices.
//
// Bytes a client writes to /dev/pts/N go out on the bus as frames at the
// adapter's baud: a parameter, until a client sets a termios speed on the
// pty, which the bridge then follows as an adapter follows its host program.
// Bytes devices send come back to the client. Like the adapter, the bridge turns its receiver off while it transmits: no echo. Frames
// garbled on the wire (collisions, wrong baud) are dropped and counted.
//
// The bridge knows nothing about what is on the bus. run_pty_bridge() is
// its main loop: it owns the Scheduler while it runs (the simulation is
// single-threaded), pacing simulated time to the wall clock.
//
// A client may close the pty and another open it later; while no client
// has it open the bridge sleeps (the master side reports a hang-up, which
// would otherwise wake poll() at once, forever) and drops what devices send.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>
#include "mcu/host/serial.hpp"

namespace host {

using mcu::host::Scheduler;
using mcu::host::SerialEndpoint;
using mcu::host::SerialLine;
using mcu::host::Time;

class PtyBridge final : public SerialEndpoint {
 public:
  // `baud_register` as in the Dynamixel table: 1 = 1 Mbps.
  PtyBridge(Scheduler& scheduler, SerialLine& line, uint8_t baud_register = 1);
  ~PtyBridge() override;
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  // Creates the pseudo-terminal (raw, no echo). False, with the reason in
  // `error`, when the system will not give one.
  bool open(std::string* error = nullptr);
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }  // "/dev/pts/N"
  // Prints "pty: /dev/pts/N" on its own line and flushes.
  void announce(std::FILE* out = stdout) const;

  void set_baud(uint8_t baud_register) { bit_time_ = mcu::host::bit_time_of_register(baud_register); }

  // --- what run_pty_bridge() does each turn; tests may call them too ---
  // Waits up to `timeout` for the client to write (returns true), sleeping
  // the whole time while no client has the pty open.
  bool wait_for_client(std::chrono::nanoseconds timeout);
  // Reads what the client wrote and starts sending it on the bus now.
  void pump_input();
  // Writes what devices sent to the client.
  void pump_output();
  // Whether the bus saw traffic of ours lately (the loop wakes more often then).
  bool active() const;

  bool client_connected() const { return connected_; }
  uint64_t bytes_to_bus() const { return bytes_to_bus_; }
  uint64_t bytes_to_client() const { return bytes_to_client_; }
  uint64_t bytes_dropped() const { return bytes_dropped_; }
  uint64_t framing_errors() const { return framing_errors_; }

  // SerialEndpoint
  void frame_received(uint8_t byte, bool ok) override;
  Time receive_bit_time() const override { return bit_time_; }
  bool receiving() const override { return !transmitting_; }

 private:
  void send_next();
  void follow_client_speed();
  bool check_hangup();  // true while no client has the slave side open

  Scheduler& scheduler_;
  SerialLine& line_;
  Time bit_time_;
  int fd_ = -1;
  unsigned client_speed_ = 0;  // the termios speed last seen on the pty
  std::string path_;
  bool connected_ = false;
  std::deque<uint8_t> to_send_;
  bool transmitting_ = false;
  std::vector<uint8_t> to_client_;
  Time last_activity_ = INT64_MIN / 2;
  uint64_t bytes_to_bus_ = 0;
  uint64_t bytes_to_client_ = 0;
  uint64_t bytes_dropped_ = 0;
  uint64_t framing_errors_ = 0;
};

struct PtyRunOptions {
  Time duration = 0;                        // simulated time to run; 0 = until stopped
  double speed = 1.0;                       // simulated seconds per wall second
  const std::atomic<bool>* stop = nullptr;  // set from another thread to end the run
  bool stop_on_signals = false;             // SIGINT and SIGTERM end the run
};

struct PtyRunStats {
  Time sim_time = 0;       // simulated time the run covered
  double wall_time_s = 0;
  uint64_t slips = 0;      // times the simulation fell too far behind the wall clock
  Time max_lag = 0;
  int signal = 0;          // the signal that ended the run, 0 if none
};

// Runs the simulation paced to the wall clock, serving the pty, until the
// duration is over, `stop` is set or a signal comes.
PtyRunStats run_pty_bridge(Scheduler& scheduler, PtyBridge& bridge, const PtyRunOptions& options);

}  // namespace host
