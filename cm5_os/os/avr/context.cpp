// The context switch in avr-gcc inline assembly (thesis 4.1.2: threads
// "switched ... using a timer interrupt"; the interrupt's half is in
// os/avr/tick.cpp, the yield's fast path in os/avr/yield.cpp). Cycle counts
// per instruction from the AVR instruction set manual; docs/cm5_os.md sums
// them. Interrupts are off throughout (the callers' critical sections), so
// the two-byte SP writes cannot be interrupted.
#include "context.hpp"

#include <avr/io.h>

extern "C" void os_context_switch_resume();

// r24:r25 = save_sp, r22:r23 = load_sp: the three bytes every switched-out
// stack ends in (context.hpp). call 4 + push 4 + save SP 7 + load SP 2 +
// pop 4 + ret 4 = 25 cycles.
extern "C" __attribute__((naked, used)) void os_switch_raw(uint8_t**, uint8_t*) {
  asm volatile(
      "push r28\n\t push r29\n\t"
      "movw r26, r24\n\t"
      "in r0, __SP_L__\n\t"
      "st X+, r0\n\t"
      "in r0, __SP_H__\n\t"
      "st X, r0\n\t"
      "out __SP_L__, r22\n\t"
      "out __SP_H__, r23\n\t"
      "pop r29\n\t pop r28\n\t"
      "ret\n\t" ::);
}

// From C: the 16 other call-saved registers around the raw switch; a thread
// that left here resumes at os_context_switch_resume.
// call 4 + 16 push 32 + call 25 + 16 pop 32 + ret 4 = 97 cycles.
extern "C" __attribute__((naked, used)) void os_context_switch(uint8_t**, uint8_t*) {
  asm volatile(
      "push r2\n\t push r3\n\t push r4\n\t push r5\n\t push r6\n\t push r7\n\t"
      "push r8\n\t push r9\n\t push r10\n\t push r11\n\t push r12\n\t push r13\n\t"
      "push r14\n\t push r15\n\t push r16\n\t push r17\n\t"
      "call os_switch_raw\n\t"
      ".global os_context_switch_resume\n"
      "os_context_switch_resume:\n\t"
      "pop r17\n\t pop r16\n\t pop r15\n\t pop r14\n\t"
      "pop r13\n\t pop r12\n\t pop r11\n\t pop r10\n\t pop r9\n\t pop r8\n\t"
      "pop r7\n\t pop r6\n\t pop r5\n\t pop r4\n\t pop r3\n\t pop r2\n\t"
      "ret\n\t" ::);
}

// r24:r25 = load_sp.
extern "C" __attribute__((naked, used)) void os_context_load(uint8_t*) {
  asm volatile(
      "out __SP_L__, r24\n\t"
      "out __SP_H__, r25\n\t"
      "pop r29\n\t pop r28\n\t"
      "ret\n\t" ::);
}

// The first return of a new thread's frame lands here, interrupts off.
extern "C" __attribute__((naked, used)) void os_thread_trampoline() {
  asm volatile(
      "movw r24, r4\n\t"
      "movw r30, r2\n\t"
      "clr r1\n\t"
      "sei\n\t"
      "icall\n\t"
      "jmp os_thread_exit\n\t" ::);
}

namespace os {
namespace context {

namespace {
uint8_t* push_address(uint8_t* p, void (*f)()) {
  uint16_t a = reinterpret_cast<uint16_t>(f);  // a word address
  *p-- = static_cast<uint8_t>(a);  // ret pops the high byte first
  *p-- = static_cast<uint8_t>(a >> 8);
  return p;
}
}  // namespace

// From the top: the trampoline's address, r2-r17 in push order (entry in
// r2:r3, arg in r4:r5), os_context_switch_resume, r28, r29.
uint8_t* initial_frame(uint8_t* bottom, uint16_t bytes, void (*entry)(void*), void* arg) {
  uint8_t* p = bottom + bytes - 1;  // the top: SP points at the next free byte
  p = push_address(p, &os_thread_trampoline);
  uint16_t e = reinterpret_cast<uint16_t>(entry);
  uint16_t a = reinterpret_cast<uint16_t>(arg);
  const uint8_t first[4] = {static_cast<uint8_t>(e), static_cast<uint8_t>(e >> 8), static_cast<uint8_t>(a),
                            static_cast<uint8_t>(a >> 8)};
  for (uint8_t i = 0; i < 16; ++i) *p-- = i < 4 ? first[i] : 0;
  p = push_address(p, &os_context_switch_resume);
  *p-- = 0;  // r28
  *p-- = 0;  // r29
  return p;
}

}  // namespace context
}  // namespace os
