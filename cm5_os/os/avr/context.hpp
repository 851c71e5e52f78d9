// The context switch (os/context.cpp), avr-gcc inline assembly.
//
// A thread is switched out only inside os_context_switch(), called with
// interrupts off from the scheduler: it pushes the 18 registers the avr-gcc
// ABI makes a callee preserve (r2-r17, r28, r29), stores SP, loads the
// other thread's SP, pops its 18 and returns into that thread's scheduler
// call. The caller-saved rest (r0, r1, SREG, RAMPZ, r18-r27, r30, r31) is
// already on the stack when the switch was preempted: the tick interrupt
// saved it (os/tick.cpp); a voluntary switch is a function call, and the
// compiler keeps nothing live in them across it.
#pragma once
#include <stdint.h>

extern "C" {
// Saves the running context on its stack and *save_sp, resumes load_sp's.
void os_context_switch(uint8_t** save_sp, uint8_t* load_sp);
// Resumes load_sp's context without saving the running one (a thread that
// ended, was killed or overflowed its stack: its stack is not written again).
[[noreturn]] void os_context_load(uint8_t* load_sp);
// Where a new thread starts: entry(arg) from r2:r3 and r4:r5, interrupts on,
// then os_thread_exit().
void os_thread_trampoline();
[[noreturn]] void os_thread_exit();
}

namespace os {
namespace context {
// Builds the first frame of a thread on the stack area [bottom, bottom+bytes):
// os_context_switch's 18 registers (entry and arg in r2-r5) and the
// trampoline's address. Returns the stack pointer to resume.
uint8_t* initial_frame(uint8_t* bottom, uint16_t bytes, void (*entry)(void*), void* arg);
}  // namespace context
}  // namespace os
