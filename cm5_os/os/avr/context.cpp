// The context switch in avr-gcc inline assembly (thesis 4.1.2: threads
// "switched ... using a timer interrupt"; the interrupt's half is in
// os/tick.cpp). Cycle counts per instruction from the AVR instruction set
// manual; docs/cm5_os.md sums them.
#include "context.hpp"

#include <avr/io.h>

// r24:r25 = save_sp, r22:r23 = load_sp. Interrupts are off (the scheduler's
// critical section), so the two-byte SP writes cannot be interrupted.
// call 4 + 18 push 36 + save SP 7 + load SP 2 + 18 pop 36 + ret 4 = 89 cycles.
extern "C" __attribute__((naked, used)) void os_context_switch(uint8_t**, uint8_t*) {
  asm volatile(
      "push r2\n\t push r3\n\t push r4\n\t push r5\n\t push r6\n\t push r7\n\t"
      "push r8\n\t push r9\n\t push r10\n\t push r11\n\t push r12\n\t push r13\n\t"
      "push r14\n\t push r15\n\t push r16\n\t push r17\n\t push r28\n\t push r29\n\t"
      "movw r26, r24\n\t"
      "in r0, __SP_L__\n\t"
      "st X+, r0\n\t"
      "in r0, __SP_H__\n\t"
      "st X, r0\n\t"
      "out __SP_L__, r22\n\t"
      "out __SP_H__, r23\n\t"
      "pop r29\n\t pop r28\n\t pop r17\n\t pop r16\n\t pop r15\n\t pop r14\n\t"
      "pop r13\n\t pop r12\n\t pop r11\n\t pop r10\n\t pop r9\n\t pop r8\n\t"
      "pop r7\n\t pop r6\n\t pop r5\n\t pop r4\n\t pop r3\n\t pop r2\n\t"
      "ret\n\t" ::);
}

// r24:r25 = load_sp.
extern "C" __attribute__((naked, used)) void os_context_load(uint8_t*) {
  asm volatile(
      "out __SP_L__, r24\n\t"
      "out __SP_H__, r25\n\t"
      "pop r29\n\t pop r28\n\t pop r17\n\t pop r16\n\t pop r15\n\t pop r14\n\t"
      "pop r13\n\t pop r12\n\t pop r11\n\t pop r10\n\t pop r9\n\t pop r8\n\t"
      "pop r7\n\t pop r6\n\t pop r5\n\t pop r4\n\t pop r3\n\t pop r2\n\t"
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

uint8_t* initial_frame(uint8_t* bottom, uint16_t bytes, void (*entry)(void*), void* arg) {
  uint8_t* p = bottom + bytes - 1;  // the top: SP points at the next free byte
  uint16_t start = reinterpret_cast<uint16_t>(&os_thread_trampoline);  // a word address
  *p-- = static_cast<uint8_t>(start);       // ret pops the high byte first
  *p-- = static_cast<uint8_t>(start >> 8);
  uint16_t e = reinterpret_cast<uint16_t>(entry);
  uint16_t a = reinterpret_cast<uint16_t>(arg);
  // In push order: r2, r3, ... r17, r28, r29.
  const uint8_t first[4] = {static_cast<uint8_t>(e), static_cast<uint8_t>(e >> 8), static_cast<uint8_t>(a),
                            static_cast<uint8_t>(a >> 8)};
  for (uint8_t i = 0; i < 18; ++i) *p-- = i < 4 ? first[i] : 0;
  return p;
}

}  // namespace context
}  // namespace os
