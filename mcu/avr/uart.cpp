// Half-duplex UART on the AVR. The board header names the direction pin
// (board::BusDirection) that turns the bus driver around.
//
// transmit(): raise the direction pin, switch the receiver off (no echo),
// write the first byte; the data-register-empty interrupt feeds the rest as
// they become final (transmit_ready) and the transmit-complete interrupt
// hands the line back. With a return delay, the delay timer (2 us a count)
// starts the transmission instead; with transmit_on_byte(), the receive
// interrupt's top half does, when the armed trigger byte comes in.
#include "../hal/system.hpp"
#include "../hal/uart.hpp"
#include "board.hpp"
#include "chip.hpp"
#include "firmware_port.hpp"

// The receive ring (mcu/avr/firmware_port.hpp): filled by the receive
// interrupt's top half, emptied by its bottom half.
extern "C" {
volatile uint8_t mcu_rx_ring[kMcuRxRingSize];
volatile uint8_t mcu_rx_head;
volatile uint8_t mcu_rx_tail;
volatile uint8_t mcu_rx_bottom_running;
volatile uint8_t mcu_tx_arm_ticks;
volatile uint8_t mcu_rx_cut_burst;  // 0: bursts kept (in .bss: no .data to copy)
#if MCU_UART_SKIP
volatile uint8_t mcu_rx_skip;
volatile uint8_t mcu_rx_skip_ticks;
volatile uint8_t mcu_rx_skip_sum;  // the skipped bytes' sum (skipped_sum)
volatile uint8_t mcu_rx_hunt;      // 0: every byte queued; hunt(): 1 nothing, 2 FF, 3 FF FF, 4 FF FF and another's ID; 5 skip_blocks()'s next ID
volatile uint8_t mcu_rx_own_id;    // hunt()'s ID, skip_blocks()'s
volatile uint8_t mcu_rx_left;      // skip_blocks(): the SYNC_WRITE's parameters left
volatile uint8_t mcu_rx_block;     // skip_blocks(): its data bytes a block
#endif
}

namespace {
const uint8_t* volatile g_tx_data;     // the next byte to send
volatile uint8_t g_tx_remaining;       // bytes not yet written to UDR
volatile bool g_tx_busy;
#if MCU_UART_ARMED
// An image without armed answers sends every transmission whole (transmit's
// `ready` is its length; no transmit_ready): none of this.
volatile uint8_t g_tx_unready;         // of those, bytes not yet final
volatile uint8_t g_tx_length;
volatile bool g_tx_started;  // past the return delay
#endif
// transmit_on_byte(): the top half compares each byte with g_tx_trigger while
// mcu_tx_arm_ticks is non-zero and then writes g_tx_first itself.
#if MCU_UART_ARMED
volatile uint8_t g_tx_trigger;
volatile uint8_t g_tx_first;
#endif

#if MCU_UART_ARMED
// Writes the next byte if it is final; switches the interrupts to what comes
// next: more bytes, waiting for transmit_ready(), or the end of the frame.
// (Without armed answers: the UDRE interrupt's assembly below, every byte
// final.)
inline void feed_udr() {
  if (g_tx_remaining > g_tx_unready) {
    MCU_UDR = *g_tx_data;
    g_tx_data = g_tx_data + 1;
    g_tx_remaining = static_cast<uint8_t>(g_tx_remaining - 1);
  }
  if (g_tx_remaining == 0) {
    MCU_UCSRA = (1 << MCU_U2X) | (1 << MCU_TXC);  // clears a stale TXC
    MCU_UCSRB = (1 << MCU_TXEN) | (1 << MCU_TXCIE);
  } else if (g_tx_remaining > g_tx_unready) {
    MCU_UCSRB = (1 << MCU_TXEN) | (1 << MCU_UDRIE);
  } else {
    MCU_UCSRB = (1 << MCU_TXEN);  // wait for transmit_ready()
  }
}
#endif

// The receiver off (no echo) and the bus driven. With armed answers the
// first byte goes into UDR at once (the armed turnaround counts its
// cycles); an image without them (MCU_UART_ARMED 0) leaves it to the
// data-register-empty interrupt, which UDRIE raises at once with UDR empty
// (once interrupts are on: a few cycles later): its interrupt alone feeds
// UDR, and neither the delay timer's interrupt nor transmit() calls
// feed_udr (their interrupts saved every call-clobbered register for the
// call: some 100 B of flash).
inline void start_transmission() {
  board::BusDirection::set();
#if MCU_UART_ARMED
  g_tx_started = true;
  MCU_UCSRB = (1 << MCU_TXEN);  // receiver off: no echo
  feed_udr();
#else
  MCU_UCSRB = (1 << MCU_TXEN) | (1 << MCU_UDRIE);  // receiver off: no echo
#endif
}
}  // namespace

namespace mcu {
namespace uart {

void init(uint8_t baud_register) {
  board::BusDirection::clear();
  board::BusDirection::output();
  set_baud(baud_register);
  MCU_UCSRB = (1 << MCU_RXEN) | (1 << MCU_TXEN) | (1 << MCU_RXCIE);
}

// With U2X at 16 MHz, UBRR = 16 MHz / (8 x baud) - 1 = n for baud 2 Mbps / (n + 1):
// every Dynamixel rate is exact.
void set_baud(uint8_t baud_register) {
  MCU_UBRRH = 0;
  MCU_UBRRL = baud_register;
  MCU_UCSRA = (1 << MCU_U2X);
}

void transmit(const uint8_t* data, uint8_t length, uint8_t delay_2us, uint8_t ready) {
  // Atomic: the slave may call this with interrupts enabled, and enabling
  // UDRIE with UDR empty raises the data-register-empty interrupt at once.
  mcu::CriticalSection cs;
#if MCU_UART_ARMED
  mcu_tx_arm_ticks = 0;  // this transmission replaces an armed one
#endif
  if (g_tx_busy || length == 0) return;
  g_tx_busy = true;
  g_tx_data = data;
  g_tx_remaining = length;
#if MCU_UART_ARMED
  g_tx_length = length;
  g_tx_unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
#else
  (void)ready;  // whole: the caller has built it (dxl::Slave without armed answers)
#endif
  if (delay_2us == 0) {
    start_transmission();
    return;
  }
  MCU_DELAY_TCNT = 0;
  MCU_DELAY_OCR = static_cast<uint8_t>(delay_2us - 1);
  MCU_DELAY_CLEAR_FLAG();
  MCU_DELAY_IRQ_ON();
  MCU_DELAY_START();
}

#if MCU_UART_ARMED  // an image without armed answers (MCU_UART_ARMED 0) links neither
bool transmit_on_byte(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t trigger) {
  mcu::CriticalSection cs;
  if (g_tx_busy || length == 0) {
    mcu_tx_arm_ticks = 0;
    return false;
  }
  // Every path below replaces an armed transmission (the match and the
  // mismatch disarm, as the top half would; the arm overwrites it).
  g_tx_length = length;
  g_tx_unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  // The next byte is in the ring already (it came while the bottom half
  // handled this one): it decides now.
  uint8_t tail = mcu_rx_tail;
  if (tail != mcu_rx_head) {
    if (mcu_rx_ring[tail] != trigger) {
      mcu_tx_arm_ticks = 0;
      return false;
    }
    g_tx_busy = true;
    g_tx_data = data;
    g_tx_remaining = length;
    start_transmission();
    mcu_tx_arm_ticks = 0;  // after the first byte is in UDR
    return true;
  }
  g_tx_first = data[0];
  g_tx_data = data + 1;  // what the top half leaves to the UDRE interrupt
  g_tx_remaining = static_cast<uint8_t>(length - 1);
  g_tx_trigger = trigger;
  mcu_tx_arm_ticks = kArmLifetimeTicks;
  return true;
}

bool transmit_on_two(const uint8_t* data, uint8_t length, uint8_t ready, uint8_t sum) {
  mcu::CriticalSection cs;
  mcu_tx_arm_ticks = 0;
  if (g_tx_busy || length == 0) return false;
  g_tx_length = length;
  g_tx_unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  uint8_t trigger = static_cast<uint8_t>(0xFF - sum);
  uint8_t ticks = kArmFirstOfTwo | kArmLifetimeTicks;
  // Bytes in the ring already (they came while the bottom half handled
  // earlier ones) count now.
  uint8_t tail = mcu_rx_tail;
  if (tail != mcu_rx_head) {
    trigger = static_cast<uint8_t>(trigger - mcu_rx_ring[tail]);
    ticks = kArmLifetimeTicks;
    tail = static_cast<uint8_t>((tail + 1) & (kMcuRxRingSize - 1));
    if (tail != mcu_rx_head) {
      if (mcu_rx_ring[tail] != trigger) return false;
      g_tx_busy = true;
      g_tx_data = data;
      g_tx_remaining = length;
      start_transmission();
      return true;
    }
  }
  g_tx_first = data[0];
  g_tx_data = data + 1;
  g_tx_remaining = static_cast<uint8_t>(length - 1);
  g_tx_trigger = trigger;
  mcu_tx_arm_ticks = ticks;
  return true;
}

// Armed (not yet started), g_tx_remaining already leaves out g_tx_first: in
// both states, g_tx_length - g_tx_remaining bytes are taken.
void transmit_ready(uint8_t ready, uint8_t length) {
  mcu::CriticalSection cs;
  if (!g_tx_busy && mcu_tx_arm_ticks == 0) return;
  uint8_t taken = static_cast<uint8_t>(g_tx_length - g_tx_remaining);
  g_tx_length = length;
  g_tx_remaining = static_cast<uint8_t>(length - taken);
  g_tx_unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
  if (g_tx_started && g_tx_remaining > g_tx_unready) MCU_UCSRB = (1 << MCU_TXEN) | (1 << MCU_UDRIE);
}

void transmit_ready(uint8_t ready) {
  mcu::CriticalSection cs;
  if (!g_tx_busy) return;
  g_tx_unready = static_cast<uint8_t>(ready >= g_tx_length ? 0 : g_tx_length - ready);
  // Sending already (the direction pin is up) and waiting for these bytes:
  // resume. Before the return delay has passed, start_transmission() will.
  if (g_tx_started && g_tx_remaining > g_tx_unready) MCU_UCSRB = (1 << MCU_TXEN) | (1 << MCU_UDRIE);
}
#endif

bool busy() { return g_tx_busy; }

void keep_burst(bool on) { mcu_rx_cut_burst = on ? 0 : 1; }

// Bytes in the ring already (they came while the bottom half handled the
// length) are dropped here, the rest counted in the top half. The bottom
// half waits for no byte meanwhile (the top half wants it again when the
// count runs out). Called from the bottom half (interrupts on).
#if MCU_UART_SKIP  // an image without (MCU_UART_SKIP 0) does not link it
void skip(uint8_t count) {
  mcu::CriticalSection cs;
  uint8_t tail = mcu_rx_tail;
  uint8_t sum = 0;
  for (; count != 0 && tail != mcu_rx_head; --count) {
    sum = static_cast<uint8_t>(sum + mcu_rx_ring[tail]);
    tail = static_cast<uint8_t>((tail + 1) & (kMcuRxRingSize - 1));
  }
  mcu_rx_tail = tail;
  mcu_rx_skip_sum = sum;
  mcu_rx_skip = count;
  mcu_rx_skip_ticks = kSkipLifetimeTicks;
  mcu_rx_cut_burst = 1;
}

// The top half takes the next block's ID (hunt state 5) when nothing after
// the dropped data is queued; else the parser has that ID already, and the
// top half hands on what follows.
void skip_blocks(uint8_t count, uint8_t left, uint8_t own_id) {
  mcu::CriticalSection cs;
  skip(count);
  mcu_rx_left = left;
  mcu_rx_block = count;
  mcu_rx_own_id = own_id;
  if (left != 0 && mcu_rx_tail == mcu_rx_head) mcu_rx_hunt = 5;
}

uint8_t skipped_sum() { return mcu_rx_skip_sum; }
uint8_t skipped_left() { return mcu_rx_left; }

// From the bottom half's exit (MCU_FIRMWARE), interrupts off, the ring
// empty: the top half hunts from the next byte on.
void hunt(uint8_t own_id) {
  mcu_rx_own_id = own_id;
  mcu_rx_hunt = 1;
}
#endif

namespace {
// take_overrun()'s rare part, out of line: the test stays inlined where it
// is asked (the vision module: after every camera line).
__attribute__((noinline)) void drop_overrun() {
  (void)MCU_UDR;  // the bytes before the gap (a read of an empty UDR is harmless)
  (void)MCU_UDR;
#if MCU_UART_SKIP
  mcu_rx_skip = 0;  // bytes are missing: the count no longer ends where the packet does
  mcu_rx_hunt = 0;  // and the header under way: the parser (resync) takes the next byte
#endif
}
}  // namespace

bool take_overrun() {
  if (!(MCU_UCSRA & (1 << MCU_DOR))) return false;
  drop_overrun();
  return true;
}

}  // namespace uart
}  // namespace mcu

// The receive interrupt's top half (naked, about 25 cycles): in an image
// with MCU_UART_SKIP, while a skip runs (skip(): the rest of a packet for
// another device) it only counts the byte down, adds it to the skip's sum
// and drops it, 41 cycles from the interrupt to its reti (42 for the last:
// it asks the bottom half to wait for bytes again, keep_burst), framing
// errors counted as bytes; while it hunts (hunt(): the parser is between
// packets) it follows the header itself, some 50 cycles a byte: FF FF ID
// and another device's LEN start a skip of that many bytes, and the ID of
// this device's packet or a broadcast goes into the empty ring (the parser
// waits for an ID, dxl::BasicParser::hunted) and enters the bottom half as
// a byte queued would. Else it queues the byte
// and, unless the bottom half (MCU_FIRMWARE, firmware_port.hpp) is running
// already, jumps into it. When the byte is an armed trigger, it first starts
// the transmission as start_transmission() would: the first byte reaches UDR
// 16 cycles after the byte is read, so the start bit follows the received
// stop bit by about 2 us (plus up to a bit time for the transmit clock edge).
// The ATmega8 datasheet (USART, "Receive Complete Flag") has UCSRA read
// before UDR: FE belongs to the byte in the buffer.
ISR(MCU_UART_RX_VECTOR, ISR_NAKED) {
  asm volatile(
      "push r24\n\t"
      "in   r24, __SREG__\n\t"
      "push r24\n\t"
#if MCU_UART_SKIP
      "lds  r24, %[skip]\n\t"
      "tst  r24\n\t"
      "breq 16f\n\t" /* no skip running */
      "dec  r24\n\t"
      "sts  %[skip], r24\n\t"
      "brne 8f\n\t"
      "sts  %[cut], r24\n\t" /* the last of them (r24 0): the next header may be ours */
      "8:\n\t"
      "push r30\n\t"
      "in   r24, %[udr]\n\t" /* another device's byte: dropped, summed (skipped_sum) */
      "lds  r30, %[sum]\n\t"
      "add  r30, r24\n\t"
      "sts  %[sum], r30\n\t"
      "pop  r30\n\t"
      "rjmp 7f\n\t"
      "16:\n\t"
      "push r30\n\t"
      "push r31\n\t"
      "sbic %[ucsra], %[fe]\n\t"
      "rjmp 2f\n\t"
      "in   r24, %[udr]\n\t"
      "lds  r30, %[hunt]\n\t"
      "tst  r30\n\t"
      "brne 10f\n\t" /* hunting: the parser is between packets */
#else
      "push r30\n\t"
      "push r31\n\t"
      "in   r24, %[ucsra]\n\t"
      "sbrc r24, %[fe]\n\t"
      "rjmp 2f\n\t"
      "in   r24, %[udr]\n\t"
#endif /* framing error: read and drop (armed stays armed: the parser never sees it either) */
#if MCU_UART_ARMED
      "lds  r30, %[arm]\n\t"
      "tst  r30\n\t"
      "breq 1f\n\t" /* not armed */
      "brmi 5f\n\t" /* transmit_on_two(), its first byte */
      "lds  r31, %[trigger]\n\t"
      "cp   r24, r31\n\t"
      "brne 4f\n\t"
      "sbi  %[dir_port], %[dir_bit]\n\t" /* drive the bus */
      "ldi  r30, %[tx_only]\n\t"
      "out  %[ucsrb], r30\n\t" /* receiver off: no echo */
      "lds  r30, %[first]\n\t"
      "out  %[udr], r30\n\t"
      "ldi  r30, 1\n\t"
      "sts  %[busy], r30\n\t"
      "sts  %[started], r30\n\t"
      "4:\n\t"
      "ldi  r30, 0\n\t"
      "sts  %[arm], r30\n\t" /* any byte disarms */
#endif
      "1:\n\t"
      "lds  r30, %[head]\n\t"
      "ldi  r31, 0\n\t"
      "subi r30, lo8(-(%[ring]))\n\t"
      "sbci r31, hi8(-(%[ring]))\n\t"
      "st   Z, r24\n\t"
#if MCU_UART_SKIP  /* 2 cycles fewer */
      "subi r30, lo8((%[ring]) - 1)\n\t" /* head + 1 */
      "andi r30, %[mask]\n\t"
      "sts  %[head], r30\n\t"
#else
      "lds  r24, %[head]\n\t"
      "inc  r24\n\t"
      "andi r24, %[mask]\n\t"
      "sts  %[head], r24\n\t"
#endif
      "lds  r24, %[running]\n\t"
      "tst  r24\n\t"
      "brne 3f\n\t" /* it is running: it takes this byte too */
      "6:\n\t"
      "pop  r31\n\t"
      "pop  r30\n\t"
      "pop  r24\n\t"
      "out  __SREG__, r24\n\t"
      "pop  r24\n\t"
      "%~jmp " MCU_STR(MCU_UART_BOTTOM_VECTOR) "\n\t" /* its reti returns for us */
#if MCU_UART_ARMED
      "5:\n\t" /* the first of two armed bytes: the trigger follows from it */
      "lds  r31, %[trigger]\n\t"
      "sub  r31, r24\n\t"
      "sts  %[trigger], r31\n\t"
      "ldi  r30, %[lifetime]\n\t"
      "sts  %[arm], r30\n\t"
      "rjmp 1b\n\t"
#endif
#if MCU_UART_SKIP
      "10:\n\t" /* hunting, r30 the state: 1 nothing, 2 FF, 3 FF FF, 4 another's ID: this is its LEN */
      "cpi  r30, 4\n\t"
      "breq 13f\n\t"
      "brsh 17f\n\t" /* 5: a SYNC_WRITE's next block */
      "cpi  r24, 0xFF\n\t"
      "brne 11f\n\t"
      "cpi  r30, 3\n\t"
      "brsh 3f\n\t" /* FF FF FF: a spare FF (the parser's rule), still 3 */
      "inc  r30\n\t"
      "rjmp 12f\n\t"
      "11:\n\t"
      "cpi  r30, 3\n\t"
      "ldi  r30, 1\n\t" /* (the flags stay) */
      "brne 12f\n\t" /* no header: from the start */
      "lds  r31, %[own]\n\t" /* FF FF and this: the ID */
      "cp   r24, r31\n\t"
      "breq 14f\n\t"
      "cpi  r24, %[broadcast]\n\t"
      "breq 14f\n\t"
      "ldi  r30, 4\n\t" /* another device's: its LEN next */
      "12:\n\t"
      "sts  %[hunt], r30\n\t"
      "rjmp 3f\n\t"
      "13:\n\t" /* another device's LEN: the rest skipped (as skip() would), then the next header */
      "ldi  r30, 1\n\t"
      "sts  %[hunt], r30\n\t"
      "cpi  r24, 2\n\t"
      "brlo 3f\n\t" /* LEN 0 or 1: no packet (the parser's rule), hunting from the next byte */
      "sts  %[skip], r24\n\t"
      "ldi  r30, %[skip_life]\n\t"
      "sts  %[skip_ticks], r30\n\t"
      "rjmp 3f\n\t"
      "14:\n\t" /* this device's or broadcast: the ID into the ring (empty, the bottom half not running; the parser waits for it), the parser's from here */
      "sts  %[ring], r24\n\t"
      "ldi  r31, 1\n\t"
      "sts  %[head], r31\n\t"
      "ldi  r31, 0\n\t"
      "sts  %[tail], r31\n\t"
      "sts  %[hunt], r31\n\t"
      "rjmp 6b\n\t"
#endif
      "2:\n\t"
      "in   r24, %[udr]\n\t"
      "3:\n\t"
      "pop  r31\n\t"
      "pop  r30\n\t"
      "7:\n\t"
      "pop  r24\n\t"
      "out  __SREG__, r24\n\t"
      "pop  r24\n\t"
      "reti\n\t"
#if MCU_UART_SKIP
      "17:\n\t" /* skip_blocks(): this byte a block's ID, or the checksum (nothing left) */
      "lds  r30, %[left]\n\t"
      "lds  r31, %[own]\n\t"
      "cp   r24, r31\n\t"
      "breq 18f\n\t" /* this device's block */
      "lds  r31, %[block]\n\t"
      "cp   r31, r30\n\t"
      "brsh 18f\n\t" /* no whole block left: the checksum, or a packet for the parser to refuse */
      "sub  r30, r31\n\t"
      "dec  r30\n\t"
      "sts  %[left], r30\n\t"
      "sts  %[skip], r31\n\t" /* another device's: its data dropped, hunt state 5 after it */
      "ldi  r30, %[skip_life]\n\t"
      "sts  %[skip_ticks], r30\n\t"
      "lds  r30, %[sum]\n\t"
      "add  r30, r24\n\t"
      "sts  %[sum], r30\n\t"
      "rjmp 3b\n\t"
      "18:\n\t" /* handed on: the parser's from here (skipped_left) */
      "ldi  r30, 0\n\t"
      "sts  %[hunt], r30\n\t"
      "rjmp 1b\n\t"
#endif
      ::[ucsra] "I"(_SFR_IO_ADDR(MCU_UCSRA)),
      [ucsrb] "I"(_SFR_IO_ADDR(MCU_UCSRB)), [udr] "I"(_SFR_IO_ADDR(MCU_UDR)), [fe] "I"(MCU_FE),
      [mask] "M"(kMcuRxRingSize - 1),
#if MCU_UART_ARMED
      [lifetime] "M"(mcu::uart::kArmLifetimeTicks), [tx_only] "M"((1 << MCU_TXEN) | (1 << MCU_UDRIE)),
      [dir_port] "I"(_SFR_IO_ADDR(board::BusDirection::Port::port())), [dir_bit] "I"(board::BusDirection::kBit),
      [trigger] "i"(&g_tx_trigger), [first] "i"(&g_tx_first), [busy] "i"(&g_tx_busy),
      [started] "i"(&g_tx_started), [arm] "i"(&mcu_tx_arm_ticks),
#endif
      [head] "i"(&mcu_rx_head),
      [ring] "i"(mcu_rx_ring), [running] "i"(&mcu_rx_bottom_running)
#if MCU_UART_SKIP
      , [skip] "i"(&mcu_rx_skip), [cut] "i"(&mcu_rx_cut_burst), [sum] "i"(&mcu_rx_skip_sum),
      [hunt] "i"(&mcu_rx_hunt), [own] "i"(&mcu_rx_own_id), [tail] "i"(&mcu_rx_tail),
      [skip_ticks] "i"(&mcu_rx_skip_ticks), [skip_life] "M"(mcu::uart::kSkipLifetimeTicks),
      [broadcast] "M"(0xFE), [left] "i"(&mcu_rx_left), [block] "i"(&mcu_rx_block)
#endif
      );
}

#if MCU_UART_ARMED
ISR(MCU_DELAY_VECTOR) {
  MCU_DELAY_STOP();
  MCU_DELAY_IRQ_OFF();
  start_transmission();
}

ISR(MCU_UART_UDRE_VECTOR) { feed_udr(); }

ISR(MCU_UART_TX_VECTOR) {
  board::BusDirection::clear();
  MCU_UCSRB = (1 << MCU_RXEN) | (1 << MCU_TXEN) | (1 << MCU_RXCIE);
  g_tx_busy = false;
  g_tx_started = false;
  mcu::wake();
}
#else
// Without armed answers (whole transmissions): the three interrupts in
// assembly, as the C above would be (feed_udr with nothing unready,
// start_transmission), less the compiler's r0/r1 prologue (flash: the
// vision module's image). extern "C" mcu_woken is mcu::wake()'s flag.
extern "C" volatile bool mcu_woken;

ISR(MCU_DELAY_VECTOR, ISR_NAKED) {  // the return delay is over: start_transmission()
  asm volatile(
      "push r24\n\t"
      "in   r24, __SREG__\n\t"
      "push r24\n\t"
      "ldi  r24, 0\n\t"
      "out  %[tccr], r24\n\t" /* MCU_DELAY_STOP */
      "in   r24, %[timsk]\n\t"
      "andi r24, %[not_ocie]\n\t"
      "out  %[timsk], r24\n\t" /* MCU_DELAY_IRQ_OFF */
      "sbi  %[dir_port], %[dir_bit]\n\t"
      "ldi  r24, %[tx_udrie]\n\t"
      "out  %[ucsrb], r24\n\t" /* receiver off, the bytes to the UDRE interrupt */
      "pop  r24\n\t"
      "out  __SREG__, r24\n\t"
      "pop  r24\n\t"
      "reti\n\t" ::[tccr] "I"(_SFR_IO_ADDR(MCU_DELAY_TCCR)),
      [timsk] "I"(_SFR_IO_ADDR(TIMSK)), [not_ocie] "M"(0xFF & ~(1 << MCU_DELAY_OCIE)),
      [dir_port] "I"(_SFR_IO_ADDR(board::BusDirection::Port::port())), [dir_bit] "I"(board::BusDirection::kBit),
      [tx_udrie] "M"((1 << MCU_TXEN) | (1 << MCU_UDRIE)), [ucsrb] "I"(_SFR_IO_ADDR(MCU_UCSRB)));
}

ISR(MCU_UART_UDRE_VECTOR, ISR_NAKED) {  // feed_udr()
  asm volatile(
      "push r24\n\t"
      "in   r24, __SREG__\n\t"
      "push r24\n\t"
      "push r25\n\t"
      "push r30\n\t"
      "push r31\n\t"
      "lds  r24, %[remaining]\n\t"
      "tst  r24\n\t"
      "breq 1f\n\t"
      "lds  r30, %[data]\n\t"
      "lds  r31, %[data] + 1\n\t"
      "ld   r25, Z+\n\t"
      "out  %[udr], r25\n\t"
      "sts  %[data], r30\n\t"
      "sts  %[data] + 1, r31\n\t"
      "ldi  r25, %[tx_udrie]\n\t" /* more to come (the flags are dec's) */
      "dec  r24\n\t"
      "sts  %[remaining], r24\n\t"
      "brne 2f\n\t"
      "1:\n\t" /* the last is in UDR: the transmit-complete interrupt hands the line back */
      "ldi  r25, %[u2x_txc]\n\t"
      "out  %[ucsra], r25\n\t" /* clears a stale TXC */
      "ldi  r25, %[tx_txcie]\n\t"
      "2:\n\t"
      "out  %[ucsrb], r25\n\t"
      "pop  r31\n\t"
      "pop  r30\n\t"
      "pop  r25\n\t"
      "pop  r24\n\t"
      "out  __SREG__, r24\n\t"
      "pop  r24\n\t"
      "reti\n\t" ::[remaining] "i"(&g_tx_remaining),
      [data] "i"(&g_tx_data), [udr] "I"(_SFR_IO_ADDR(MCU_UDR)), [ucsra] "I"(_SFR_IO_ADDR(MCU_UCSRA)),
      [ucsrb] "I"(_SFR_IO_ADDR(MCU_UCSRB)), [tx_udrie] "M"((1 << MCU_TXEN) | (1 << MCU_UDRIE)),
      [u2x_txc] "M"((1 << MCU_U2X) | (1 << MCU_TXC)), [tx_txcie] "M"((1 << MCU_TXEN) | (1 << MCU_TXCIE)));
}

ISR(MCU_UART_TX_VECTOR, ISR_NAKED) {  // the line handed back (no flag changes: SREG stays)
  asm volatile(
      "push r24\n\t"
      "cbi  %[dir_port], %[dir_bit]\n\t"
      "ldi  r24, %[rx_tx]\n\t"
      "out  %[ucsrb], r24\n\t"
      "ldi  r24, 0\n\t"
      "sts  %[busy], r24\n\t"
      "ldi  r24, 1\n\t"
      "sts  %[woken], r24\n\t" /* mcu::wake() */
      "pop  r24\n\t"
      "reti\n\t" ::[dir_port] "I"(_SFR_IO_ADDR(board::BusDirection::Port::port())),
      [dir_bit] "I"(board::BusDirection::kBit), [ucsrb] "I"(_SFR_IO_ADDR(MCU_UCSRB)),
      [rx_tx] "M"((1 << MCU_RXEN) | (1 << MCU_TXEN) | (1 << MCU_RXCIE)), [busy] "i"(&g_tx_busy),
      [woken] "i"(&mcu_woken));
}
#endif
