// Stack overflow detection: a canary at the bottom of each thread's area,
// checked at every switch together with the stack pointer; a thread that
// overflowed is stopped and reported (os::error, os_stack_overflows).
#include "kernel.hpp"
#include "scheduler.hpp"

namespace os {
namespace kernel {

constexpr uint8_t kPaint = 0xA5;

void paint(Thread* t) {
  for (port::StackBytes i = 0; i < t->stack_bytes; ++i) t->stack_bottom[i] = kPaint;
}

void arm_canary(Thread* t) {
  t->stack_bottom[0] = kCanaryLow;
  t->stack_bottom[1] = kCanaryHigh;
}

// t is the running thread. Its stack pointer must leave a preemption's
// room above the canary: then an overflow caught here has written nothing
// below this thread's area, as long as the thread went no deeper between
// two switches than that room less an interrupt's frames (the AVR has no
// MPU; a deeper plunge is still caught, by the canary, after the fact).
bool stack_ok(const Thread* t) {
  if (t->stack_bottom[0] != kCanaryLow || t->stack_bottom[1] != kCanaryHigh) return false;
  return port::stack_pointer() >= t->stack_bottom + kCanaryBytes + port::kReserveBytes;
}

}  // namespace kernel

uint16_t stack_used(ThreadId id) {
  if (id >= kernel::k().thread_count) return 0;
  const Thread& t = kernel::thread_table()[id];
  port::StackBytes i = kCanaryBytes;
  while (i < t.stack_bytes && t.stack_bottom[i] == kernel::kPaint) ++i;
  return static_cast<uint16_t>((t.stack_bytes - i) / port::kStackScale);
}

}  // namespace os
