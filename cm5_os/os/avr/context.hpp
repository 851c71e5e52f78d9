// The context switch (os/avr/context.cpp), avr-gcc inline assembly.
//
// A switched-out thread's stack ends in the same three bytes however it
// left: its resume address, r28, r29 (os_switch_raw pushes the two, its
// caller's call the address). What lies under them is the leaving path's
// own business, and its resume code, at that address, takes it back:
// - os_context_switch (the kernel's switches, called from C with
//   interrupts off, and so the tick's and an interrupt's exit): the 16
//   call-saved registers r2-r17; the interrupted or calling code's
//   call-clobbered ones are already safe (the interrupt's frame saved them;
//   a call keeps nothing live in them);
// - os_yield (os/avr/yield.cpp): SREG only, its caller having spilled what
//   it keeps live (os::port::yield's clobbers).
// A new thread's first frame is os_context_switch's, resuming into the
// trampoline with entry and arg in r2-r5.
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
// Builds the first frame of a thread on the stack area [bottom, bottom+bytes).
// Returns the stack pointer to resume.
uint8_t* initial_frame(uint8_t* bottom, uint16_t bytes, void (*entry)(void*), void* arg);
}  // namespace context
}  // namespace os
