#include "bus_master.hpp"

namespace host {

BusMaster::BusMaster(Scheduler& scheduler, SerialLine& line, uint8_t baud_register)
    : scheduler_(scheduler), line_(line), bit_time_(mcu::host::bit_time_of_register(baud_register)) {
  line_.attach(*this);
}

BusMaster::~BusMaster() { line_.detach(*this); }

void BusMaster::send_async(const uint8_t* bytes, std::size_t length) {
  to_send_.insert(to_send_.end(), bytes, bytes + length);
  if (!transmitting_) send_next();
}

void BusMaster::send_next() {
  if (to_send_.empty()) {
    transmitting_ = false;
    return;
  }
  transmitting_ = true;
  uint8_t byte = to_send_.front();
  to_send_.pop_front();
  // The frame's end: by the line right after its delivery, or an event of our own.
  if (line_.begin_frame_then_notify(*this, byte, bit_time_, 0)) return;
  scheduler_.after(mcu::host::kBitsPerFrame * bit_time_, [this] { send_next(); });
}

void BusMaster::send(const uint8_t* bytes, uint8_t length) {
  send_async(bytes, length);
  if (clock_ != nullptr) {
    clock_->wait(Scheduler::kNever, [this] { return !transmitting_; });
    return;
  }
  while (transmitting_ && scheduler_.run_next()) {
  }
}

bool BusMaster::receive(uint8_t& byte, uint32_t timeout_us) {
  Time deadline = scheduler_.now() + static_cast<Time>(timeout_us) * mcu::host::kUs;
  // Through a shared clock a wait is a hand-over between threads: it waits
  // for a whole status packet at once (the master asks for its bytes one
  // by one, but sends nothing before the last).
  if (clock_ != nullptr && received_.empty()) clock_->wait(deadline, [this] { return whole_packet(); });
  while (clock_ == nullptr && received_.empty()) {
    if (scheduler_.next_time() > deadline) {
      scheduler_.run_until(deadline);
      break;
    }
    scheduler_.run_next();
  }
  if (received_.empty()) return false;
  byte = received_.front();
  received_.pop_front();
  return true;
}

// Protocol 1.0's status packet FF FF ID LEN ... (LEN + 4 bytes in all) is
// in, or what came is no packet's start (the master judges it).
bool BusMaster::whole_packet() const {
  const std::size_t n = received_.size();
  if (n == 0) return false;
  if (received_[0] != 0xFF || (n >= 2 && received_[1] != 0xFF)) return true;
  return n >= 4 && n >= static_cast<std::size_t>(received_[3]) + 4;
}

void BusMaster::frame_received(uint8_t byte, bool ok) {
  if (!ok) {
    ++framing_errors_;
    return;
  }
  received_.push_back(byte);
}

}  // namespace host
