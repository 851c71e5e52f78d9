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
#endif
}

namespace {
const uint8_t* volatile g_tx_data;     // the next byte to send
volatile uint8_t g_tx_remaining;       // bytes not yet written to UDR
volatile uint8_t g_tx_unready;         // of those, bytes not yet final
volatile uint8_t g_tx_length;
volatile bool g_tx_busy;
volatile bool g_tx_started;  // past the return delay
// transmit_on_byte(): the top half compares each byte with g_tx_trigger while
// mcu_tx_arm_ticks is non-zero and then writes g_tx_first itself.
#if MCU_UART_ARMED
volatile uint8_t g_tx_trigger;
volatile uint8_t g_tx_first;
#endif

// Writes the next byte if it is final; switches the interrupts to what comes
// next: more bytes, waiting for transmit_ready(), or the end of the frame.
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

inline void start_transmission() {
  g_tx_started = true;
  board::BusDirection::set();
  MCU_UCSRB = (1 << MCU_TXEN);  // receiver off: no echo
  feed_udr();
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
  mcu_tx_arm_ticks = 0;  // this transmission replaces an armed one
  if (g_tx_busy || length == 0) return;
  g_tx_busy = true;
  g_tx_data = data;
  g_tx_remaining = length;
  g_tx_length = length;
  g_tx_unready = static_cast<uint8_t>(ready >= length ? 0 : length - ready);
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

#endif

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
  uint8_t queued = static_cast<uint8_t>((mcu_rx_head - tail) & (kMcuRxRingSize - 1));
  if (queued > count) queued = count;
  mcu_rx_tail = static_cast<uint8_t>((tail + queued) & (kMcuRxRingSize - 1));
  mcu_rx_skip = static_cast<uint8_t>(count - queued);
  mcu_rx_skip_ticks = kSkipLifetimeTicks;
  mcu_rx_cut_burst = 1;
}
#endif

bool take_overrun() {
  if (!(MCU_UCSRA & (1 << MCU_DOR))) return false;
  (void)MCU_UDR;  // the bytes before the gap (a read of an empty UDR is harmless)
  (void)MCU_UDR;
#if MCU_UART_SKIP
  mcu_rx_skip = 0;  // bytes are missing: the count no longer ends where the packet does
#endif
  return true;
}

}  // namespace uart
}  // namespace mcu

// The receive interrupt's top half (naked, about 25 cycles): in an image
// with MCU_UART_SKIP, while a skip runs (skip(): the rest of a packet for
// another device) it only counts the byte down and drops it, 33 cycles from
// the interrupt to its reti (34 for the last: it asks the bottom half to wait
// for bytes again, keep_burst), framing errors counted as bytes; else it
// queues the byte and, unless the bottom half (MCU_FIRMWARE, firmware_port.hpp) is running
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
      "brne 9f\n\t" /* a skip running */
      "push r30\n\t"
      "push r31\n\t"
      "sbic %[ucsra], %[fe]\n\t"
      "rjmp 2f\n\t"
#else
      "push r30\n\t"
      "push r31\n\t"
      "in   r24, %[ucsra]\n\t"
      "sbrc r24, %[fe]\n\t"
      "rjmp 2f\n\t"
#endif /* framing error: read and drop (armed stays armed: the parser never sees it either) */
      "in   r24, %[udr]\n\t"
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
      "9:\n\t"
      "dec  r24\n\t"
      "sts  %[skip], r24\n\t"
      "brne 8f\n\t"
      "sts  %[cut], r24\n\t" /* the last of them (r24 0): the next header may be ours */
      "8:\n\t"
      "in   r24, %[udr]\n\t" /* another device's byte: dropped */
      "rjmp 7f\n\t"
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
      "reti\n\t" ::[ucsra] "I"(_SFR_IO_ADDR(MCU_UCSRA)),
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
      , [skip] "i"(&mcu_rx_skip), [cut] "i"(&mcu_rx_cut_burst)
#endif
      );
}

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
