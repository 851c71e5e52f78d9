// The console UART on the ATmega128's USART1 (mcu/hal/console.hpp). Its own
// folder: only the images that use the port link it (its interrupts would
// otherwise sit in every ATmega128 image), and the ATmega8 has no USART1.
//
// The receive interrupt moves one byte into the ring (about 40 cycles with
// its frame); the data-register-empty interrupt feeds the transmitter from
// the transmit ring and turns itself off when the ring is empty. Neither
// touches the OS: a reader polls (cm5_os: the console thread every 5 ms).
#include <avr/interrupt.h>
#include <avr/io.h>

#include "mcu/hal/console.hpp"
#include "mcu/hal/system.hpp"

namespace {
volatile uint8_t g_rx[mcu::console::kRxRingBytes];
volatile uint8_t g_rx_head, g_rx_tail;
volatile uint8_t g_tx[mcu::console::kTxRingBytes];
volatile uint8_t g_tx_head, g_tx_tail;
volatile uint8_t g_lost;

constexpr uint8_t kRxMask = mcu::console::kRxRingBytes - 1;
constexpr uint8_t kTxMask = mcu::console::kTxRingBytes - 1;
constexpr uint8_t kRxOn = (1 << RXEN1) | (1 << TXEN1) | (1 << RXCIE1);

__attribute__((always_inline)) inline void count_lost() {  // a call would make the ISR save every register
  if (g_lost != 0xFF) g_lost = static_cast<uint8_t>(g_lost + 1);
}
}  // namespace

namespace mcu {
namespace console {

void init() {
  UBRR1H = static_cast<uint8_t>(kUbrr >> 8);
  UBRR1L = static_cast<uint8_t>(kUbrr);
  UCSR1A = (1 << U2X1);
  UCSR1C = (1 << UCSZ11) | (1 << UCSZ10);  // 8N1
  UCSR1B = kRxOn;
}

bool read(uint8_t& byte) {
  uint8_t tail = g_rx_tail;
  if (tail == g_rx_head) return false;
  byte = g_rx[tail];
  g_rx_tail = static_cast<uint8_t>((tail + 1) & kRxMask);
  return true;
}

uint8_t write(const uint8_t* data, uint8_t length) {
  uint8_t n = 0;
  uint8_t head = g_tx_head;
  while (n < length) {
    uint8_t next = static_cast<uint8_t>((head + 1) & kTxMask);
    if (next == g_tx_tail) break;
    g_tx[head] = data[n++];
    head = next;
  }
  g_tx_head = head;
  if (n) UCSR1B = kRxOn | (1 << UDRIE1);  // one store: the interrupt only ever clears UDRIE1 the same way
  return n;
}

uint8_t lost() { return g_lost; }

}  // namespace console
}  // namespace mcu

ISR(USART1_RX_vect) {
  uint8_t status = UCSR1A;  // before UDR1: FE and DOR belong to the byte in the buffer
  uint8_t byte = UDR1;
  if (status & ((1 << FE1) | (1 << DOR1))) count_lost();
  if (status & (1 << FE1)) return;
  uint8_t head = g_rx_head;
  uint8_t next = static_cast<uint8_t>((head + 1) & kRxMask);
  if (next == g_rx_tail) {
    count_lost();
    return;
  }
  g_rx[head] = byte;
  g_rx_head = next;
}

ISR(USART1_UDRE_vect) {
  uint8_t tail = g_tx_tail;
  if (tail == g_tx_head) {
    UCSR1B = kRxOn;
    return;
  }
  UDR1 = g_tx[tail];
  g_tx_tail = static_cast<uint8_t>((tail + 1) & kTxMask);
}
