#include "turns.hpp"

#include <thread>

namespace host {

using mcu::host::Scheduler;
using mcu::host::Time;

Turns::Turns(Scheduler& scheduler, std::size_t masters) : scheduler_(scheduler), slots_(masters) {
  for (std::size_t k = 0; k < masters; ++k) clocks_.push_back(std::make_unique<Clock>(*this, k));
}

void Turns::run(const std::function<void(std::size_t)>& body) {
  static const std::function<bool()> kAtOnce = [] { return true; };
  for (Slot& s : slots_) s = Slot{true, false, Scheduler::kNever, &kAtOnce};  // each starts when first picked
  all_done_ = slots_.empty();
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < slots_.size(); ++k)
    threads.emplace_back([this, k, &body] {
      block_until_turn(k);
      try {
        body(k);
      } catch (...) {
        if (!error_) error_ = std::current_exception();
      }
      slots_[k].done = true;
      pass(k);
    });
  if (!slots_.empty()) pass(kNobody);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return all_done_; });
  }
  for (std::thread& t : threads) t.join();
  if (error_) std::rethrow_exception(error_);
}

void Turns::wait(std::size_t k, Time deadline, const std::function<bool()>& ready) {
  if (ready()) return;
  Slot& s = slots_[k];
  s.waiting = true;
  s.deadline = deadline;
  s.ready = &ready;
  pass(k);
}

void Turns::pass(std::size_t self) {
  for (;;) {
    std::size_t next = kNobody;
    bool anyone = false;
    Time earliest = Scheduler::kNever;
    for (std::size_t j = 0; j < slots_.size(); ++j) {
      Slot& s = slots_[j];
      if (s.done) continue;
      anyone = true;
      if (!s.waiting) continue;
      if (scheduler_.now() >= s.deadline || (*s.ready)()) {
        next = j;
        break;
      }
      if (s.deadline < earliest) earliest = s.deadline;
    }
    if (!anyone) {
      std::lock_guard<std::mutex> lock(mutex_);
      all_done_ = true;
      turn_ = kNobody;
      changed_.notify_all();
      return;
    }
    if (next != kNobody) {
      slots_[next].waiting = false;
      if (next == self) return;
      ++handovers_;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        turn_ = next;
        changed_.notify_all();
      }
      if (self != kNobody && !slots_[self].done) block_until_turn(self);
      return;
    }
    // Nobody ready: the next event, or the earliest deadline if it comes first.
    if (scheduler_.next_time() > earliest) scheduler_.run_until(earliest);
    else if (!scheduler_.run_next() && earliest == Scheduler::kNever) {
      // No event and no deadline: nothing can ever become ready. Time the
      // waiters out (their transactions fail) rather than hang.
      for (Slot& s : slots_)
        if (s.waiting) s.deadline = scheduler_.now();
    }
  }
}

void Turns::block_until_turn(std::size_t self) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this, self] { return turn_ == self; });
}

}  // namespace host
