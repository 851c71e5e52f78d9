// os::yield() on the AVR: the rotation among the running thread's equals
// written whole in assembly (docs/cm5_os.md, Cycles). A voluntary switch
// needs neither the call-saved registers (the call site's clobbers,
// os::port::yield, leave the compiler to keep what it needs) nor the pick
// over every level: a thread runs only while it is the highest ready one
// (every kernel path that readies a higher thread switches to it at once,
// an interrupt's at its exit), so the next one is at its own level. What
// the short way cannot settle goes the long way (kernel::yield_slow): the
// stack pointer inside the reserve (the overflow check; the canary is
// checked at every tick and kernel call).
#include <stddef.h>

#include "os/kernel.hpp"

extern "C" {
__attribute__((used)) void os_yield_slow() { os::kernel::yield_slow(); }
void os_switch_raw(uint8_t**, uint8_t*);
}

namespace {
using os::Thread;
using os::kernel::Kernel;
constexpr uint8_t kReserve = os::kCanaryBytes + os::port::kReserveBytes;
static_assert(kReserve <= 63, "adiw takes up to 63");
static_assert(sizeof(Thread) < 256, "the index times the size fits mul");
}  // namespace

// in 1 + cli 1 + the running thread 5 + stack check 13 + its level 8 +
// rotation 13 + index 7 + the thread 7 + bookkeeping 8 + count 7 + push 2
// + sp 6 + call os_switch_raw 25 + pop 2 + out 1 + ret 4 = 110 cycles, and
// the caller's call 4.
extern "C" __attribute__((naked, used)) void os_yield() {
  asm volatile(
      "in r18, __SREG__\n\t"
      "cli\n\t"
      "lds r30, %[running]\n\t"
      "lds r31, %[running]+1\n\t"
      "movw r24, r30\n\t" /* from */
      /* the stack pointer must leave the reserve above the canary */
      "ldd r26, Z+%[bottom]\n\t"
      "ldd r27, Z+%[bottom]+1\n\t"
      "adiw r26, %[reserve]\n\t"
      "in r22, __SP_L__\n\t"
      "in r23, __SP_H__\n\t"
      "cp r22, r26\n\t"
      "cpc r23, r27\n\t"
      "brsh 3f\n\t"
      "rjmp 9f\n\t"
      "3:\n\t"
      /* the running thread's level */
      "ldd r19, Z+%[priority]\n\t"
      "mov r26, r19\n\t"
      "ldi r27, 0\n\t"
      "subi r26, lo8(-(%[ready_at]))\n\t"
      "sbci r27, hi8(-(%[ready_at]))\n\t"
      "ld r21, X\n\t"
      /* the next at this level after the running one, cyclically */
      "lds r20, %[running_bit]\n\t"
      "mov r22, r20\n\t"
      "lsl r22\n\t"
      "neg r22\n\t"
      "and r22, r21\n\t"
      "brne 1f\n\t"
      "mov r22, r21\n\t"
      "1:\n\t"
      "mov r23, r22\n\t"
      "neg r23\n\t"
      "and r23, r22\n\t"
      "cp r23, r20\n\t"
      "breq 8f\n\t" /* alone at its level: it keeps the CPU */
      "mov r30, r22\n\t"
      "ldi r31, 0\n\t"
      "subi r30, lo8(-(%[lowest]))\n\t"
      "sbci r31, hi8(-(%[lowest]))\n\t"
      "lpm r19, Z\n\t"
      "ldi r26, %[size]\n\t"
      "mul r19, r26\n\t"
      "movw r30, r0\n\t"
      "clr r1\n\t"
      "subi r30, lo8(-(%[threads]))\n\t"
      "sbci r31, hi8(-(%[threads]))\n\t"
      "sts %[running]+1, r31\n\t"
      "sts %[running], r30\n\t"
      "sts %[running_id], r19\n\t"
      "sts %[running_bit], r23\n\t"
      /* os_switches + 1 */
      "lds r0, os_switches\n\t"
      "inc r0\n\t"
      "sts os_switches, r0\n\t"
      "brne 2f\n\t"
      "lds r0, os_switches+1\n\t"
      "inc r0\n\t"
      "sts os_switches+1, r0\n\t"
      "brne 2f\n\t"
      "lds r0, os_switches+2\n\t"
      "inc r0\n\t"
      "sts os_switches+2, r0\n\t"
      "brne 2f\n\t"
      "lds r0, os_switches+3\n\t"
      "inc r0\n\t"
      "sts os_switches+3, r0\n\t"
      "2:\n\t"
      "push r18\n\t" /* this thread's SREG, for its return */
      "adiw r24, %[sp]\n\t"
      "ldd r22, Z+%[sp]\n\t"
      "ldd r23, Z+%[sp]+1\n\t"
      "call os_switch_raw\n\t"
      "pop r18\n\t" /* resumed: another thread switched back to us */
      "8:\n\t"
      "out __SREG__, r18\n\t"
      "ret\n\t"
      "9:\n\t"
      "out __SREG__, r18\n\t"
      "jmp os_yield_slow\n\t" ::[running] "i"(&os::kernel::k().running),
      [running_id] "i"(&os::kernel::k().running_id), [running_bit] "i"(&os::kernel::k().running_bit),
      [ready_at] "i"(&os::kernel::k().ready_at[0]), [threads] "i"(&mcu::instance<os::kernel::ThreadTable>().entry[0]), [lowest] "i"(&os::kernel::kLowestBit[0]),
      [size] "M"(sizeof(Thread)), [priority] "I"(offsetof(Thread, priority)),
      [sp] "I"(offsetof(Thread, sp)), [bottom] "I"(offsetof(Thread, stack_bottom)), [reserve] "I"(kReserve));
}
