// Several masters on one scheduler at once (robot_sim --match): each
// robot's master (its RobotScript, with blocking Dynamixel transactions)
// runs in a thread of its own, but only one thread runs at any time. The
// one that holds the turn and must wait (for a byte, a frame's end, the next
// control period) runs the scheduler's events itself until some master is
// ready (its condition holds, or its deadline has come), the lowest index
// first, and hands the turn to it. So every bus's packets go at the same
// simulated time as the others', the run is deterministic (one order of
// events for one seed), and nothing in the firmware or the masters changes.
//
//   Turns turns(scheduler, 4);
//   port.set_clock(&turns.clock(k));  script.set_clock(&turns.clock(k));  // each robot's
//   turns.run([&](std::size_t k) { scripts[k].run(...); });  // returns when every body has
#pragma once
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>
#include "host/bus/master_clock.hpp"

namespace host {

class Turns {
 public:
  Turns(mcu::host::Scheduler& scheduler, std::size_t masters);
  Turns(const Turns&) = delete;
  Turns& operator=(const Turns&) = delete;

  MasterClock& clock(std::size_t k) { return *clocks_[k]; }
  // body(k) for every k, each in its own thread, taking turns; returns when
  // all have returned. An exception in a body is rethrown here (the first).
  void run(const std::function<void(std::size_t)>& body);
  uint64_t handovers() const { return handovers_; }  // turns passed from one thread to another

 private:
  class Clock : public MasterClock {
   public:
    Clock(Turns& turns, std::size_t k) : turns_(turns), k_(k) {}
    void wait(mcu::host::Time deadline, const std::function<bool()>& ready) override { turns_.wait(k_, deadline, ready); }

   private:
    Turns& turns_;
    std::size_t k_;
  };
  struct Slot {
    bool waiting = false, done = false;
    mcu::host::Time deadline = 0;
    const std::function<bool()>* ready = nullptr;
  };
  static constexpr std::size_t kNobody = static_cast<std::size_t>(-1);

  void wait(std::size_t k, mcu::host::Time deadline, const std::function<bool()>& ready);
  // Runs events until a master is ready and gives it the turn; `self`
  // (kNobody for the starter) returns at once if it is the one, else
  // blocks until the turn comes back to it (never, once it is done).
  void pass(std::size_t self);
  void block_until_turn(std::size_t self);

  mcu::host::Scheduler& scheduler_;
  std::vector<Slot> slots_;
  std::vector<std::unique_ptr<Clock>> clocks_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t turn_ = kNobody;
  bool all_done_ = false;
  std::exception_ptr error_;
  uint64_t handovers_ = 0;
};

}  // namespace host
