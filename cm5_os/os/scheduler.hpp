// cm5_os's scheduler (thesis 4.1.2): a static, limited number of threads,
// each with its own stack, switched by a 1 kHz timer interrupt; fixed
// priorities, round robin among equals at each tick; sleep, wake by another
// thread, assign a task to a thread, kill; an idle thread that sleeps the
// CPU. Call from threads (interrupts on), except init/create/start from
// main(). docs/cm5_os.md has the design and the figures.
#pragma once
#include <stdint.h>
#include "thread.hpp"

namespace os {

using ThreadId = uint8_t;
constexpr ThreadId kNoThread = 0xFF;
constexpr uint16_t kForever = 0;  // a timeout of 0 ticks: wait without one
// Sleeps and timeouts are counted on the 16-bit tick: longer ones are cut
// to this (32.7 s).
constexpr uint16_t kMaxTimeout = 32767;

using Entry = void (*)(void* arg);

// Clears the table and creates the idle thread (id 0, priority 0).
void init();
// A thread with its own stack_bytes from the pool, running entry(arg) at
// priority (1..kMaxPriority, os/config.hpp; higher runs first). kNoThread
// if the priority is out of range or the table or the pool is full. Returning
// from entry ends the thread (it becomes dormant).
ThreadId create(Entry entry, void* arg, uint8_t priority, uint16_t stack_bytes);
// Gives a dormant or stopped thread a new task on its own stack area.
bool assign(ThreadId id, Entry entry, void* arg);
// Starts the tick and the highest thread. On the AVR it never returns
// (main()'s stack is left for good); on the host it returns to the
// simulator, which runs the threads from then on (os/host/os_port.hpp).
void start();

// Inline: on the AVR a call to the assembly fast path that tells the
// compiler every register but r1, r28 and r29 is clobbered, so the switch
// saves only what the caller keeps live (os/avr/os_port.hpp).
inline void yield() { port::yield(); }
// Returns at the n-th tick from now (between n-1 and n ms later); 0 yields.
// At most kMaxTimeout.
void sleep(uint16_t ticks);
// Ends a sleep early. True if the thread was sleeping.
bool wake(ThreadId id);
// Makes the thread dormant, handing over the mutexes it owns. Killing the
// calling thread does not return.
void kill(ThreadId id);

ThreadId current();
uint16_t ticks();
// Microseconds since the current tick began (0-999): time finer than the
// tick, for a thread that plans around an instant (bus/master.cpp).
uint16_t us_into_tick();
State state(ThreadId id);
Error error(ThreadId id);
uint8_t priority(ThreadId id);
// Bytes of the thread's area written since its task started (the paint
// overwritten), in target bytes on either backend.
uint16_t stack_used(ThreadId id);
// Stack overflows caught since reset; context switches done.
uint8_t stack_overflows();
uint32_t switches();
// Times the idle thread woke from its sleep.
uint32_t idle_sleeps();

// Spends `us` microseconds of CPU time in the calling thread: a delay loop
// on the AVR; on the host, where code takes no simulated time, the way a
// thread's work takes time, and the only place besides the kernel calls
// where the tick and the interrupts can preempt it (docs/cm5_os.md, The
// host backend). A host thread that loops must call it or a kernel call.
void busy(uint16_t us);

}  // namespace os
