#include "mutex.hpp"

#include "kernel.hpp"
#include "scheduler.hpp"
#include "mcu/hal/system.hpp"

namespace os {
namespace kernel {
namespace {

void take(Mutex& m, Thread* t) {
  m.owner = t;
  m.next_held = t->held;
  t->held = &m;
}

// Effective priority: the base, or the highest waiter's on a held mutex.
void recompute(Thread* t) {
  uint8_t p = t->base_priority;
  for (Mutex* m = t->held; m != nullptr; m = m->next_held) {
    Thread* w = first_waiter(State::kWaitMutex, m);
    if (w != nullptr && w->priority > p) p = w->priority;
  }
  set_priority(t, p);
}

// Along the chain of owners (an owner blocked on another mutex passes the
// priority on), so nested locks cannot invert either.
void propagate(Thread* owner) {
  for (uint8_t hops = 0; owner != nullptr && hops < kMaxThreads; ++hops) {
    uint8_t before = owner->priority;
    recompute(owner);
    if (owner->priority == before || owner->state != State::kWaitMutex) return;
    owner = static_cast<Mutex*>(owner->waiting_on)->owner;
  }
}

// Gives m to its highest waiter, or frees it; m is off its owner's list.
void hand_over(Mutex& m) {
  Thread* next = first_waiter(State::kWaitMutex, &m);
  m.owner = nullptr;
  if (next == nullptr) return;
  unblock(next);
  take(m, next);
  recompute(next);  // the remaining waiters now push next
}

}  // namespace

void release_mutexes(Thread* t) {
  while (t->held != nullptr) {
    Mutex* m = t->held;
    t->held = m->next_held;
    hand_over(*m);
  }
  set_priority(t, t->base_priority);
}

void leave_mutex_wait(Thread* t) {
  if (t->state != State::kWaitMutex) return;
  Mutex* m = static_cast<Mutex*>(t->waiting_on);
  unblock(t);  // no longer a waiter: the owner's inherited priority falls
  propagate(m->owner);
}

}  // namespace kernel

void lock(Mutex& mutex) {
  mcu::CriticalSection cs;
  Thread* self = kernel::k().running;
  if (mutex.owner == nullptr) {
    kernel::take(mutex, self);
    return;
  }
  kernel::set_state(self, State::kWaitMutex);  // a waiter before the owner's priority is recomputed
  self->waiting_on = &mutex;
  kernel::propagate(mutex.owner);
  kernel::block(State::kWaitMutex, &mutex, kForever);  // returns the owner: hand_over
}

bool try_lock(Mutex& mutex) {
  mcu::CriticalSection cs;
  if (mutex.owner != nullptr) return false;
  kernel::take(mutex, kernel::k().running);
  return true;
}

bool unlock(Mutex& mutex) {
  mcu::CriticalSection cs;
  Thread* self = kernel::k().running;
  if (mutex.owner != self) return false;
  Mutex** link = &self->held;
  while (*link != &mutex) link = &(*link)->next_held;
  *link = mutex.next_held;
  kernel::hand_over(mutex);
  kernel::recompute(self);
  kernel::reschedule(false);
  return true;
}

}  // namespace os
