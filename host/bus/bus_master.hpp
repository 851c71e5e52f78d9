// A master on the virtual bus, for host-side scripts, tools and tests: a
// UART like a USB2Dynamixel's, and the transport dxl::Master needs. Waiting
// for a byte runs simulated time forward.
#pragma once
#include <cstdint>
#include <deque>
#include "bus.hpp"
#include "master_clock.hpp"
#include "mcu/dxl/master.hpp"

namespace host {

class BusMaster final : public SerialEndpoint {
 public:
  BusMaster(Scheduler& scheduler, SerialLine& line, uint8_t baud_register = 1);
  ~BusMaster() override;

  void set_baud(uint8_t baud_register) { bit_time_ = mcu::host::bit_time_of_register(baud_register); }
  // Waits through `clock` instead of running the scheduler itself (several
  // masters on one scheduler, master_clock.hpp); nullptr: alone again.
  void set_clock(MasterClock* clock) { clock_ = clock; }

  // Transport
  void send(const uint8_t* bytes, uint8_t length);   // returns when the last stop bit is out
  bool receive(uint8_t& byte, uint32_t timeout_us);  // runs the simulation while it waits
  void discard_input() { received_.clear(); }

  // Queues bytes without waiting (for tests of timing and collisions).
  void send_async(const uint8_t* bytes, std::size_t length);

  // SerialEndpoint
  void frame_received(uint8_t byte, bool ok) override;
  Time receive_bit_time() const override { return bit_time_; }
  bool receiving() const override { return !transmitting_; }
  void frame_done(uint32_t /*token*/) override { send_next(); }

  std::size_t pending_input() const { return received_.size(); }
  uint64_t framing_errors() const { return framing_errors_; }

 private:
  void send_next();
  bool whole_packet() const;

  Scheduler& scheduler_;
  MasterClock* clock_ = nullptr;
  SerialLine& line_;
  Time bit_time_;
  std::deque<uint8_t> to_send_;
  bool transmitting_ = false;
  std::deque<uint8_t> received_;
  uint64_t framing_errors_ = 0;
};

using Master = dxl::Master<BusMaster>;

}  // namespace host
