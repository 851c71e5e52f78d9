#include "link.hpp"

#include "mcu/hal/system.hpp"
#include "mcu/hal/uart.hpp"
#include "os/scheduler.hpp"

namespace bus {

LinkState& link() { return mcu::instance<LinkState>(); }

void init_link() { mcu::uart::init(kBaudRegister); }

namespace {

// FF FF ID LEN, then LEN bytes (error, parameters, checksum): true at the
// last. Resynchronises on FF FF as the status parser does.
bool packet_ends(LinkState& l, uint8_t byte) {
  switch (l.frame_state) {
    case 0:
      l.frame_state = byte == 0xFF ? 1 : 0;
      return false;
    case 1:
      l.frame_state = byte == 0xFF ? 2 : 0;
      return false;
    case 2:
      if (byte != 0xFF) l.frame_state = 3;  // the id
      return false;
    case 3:
      l.frame_left = byte;
      l.frame_state = byte < 2 ? 0 : 4;
      return false;
    default:
      l.frame_left = static_cast<uint8_t>(l.frame_left - 1);
      if (l.frame_left != 0) return false;
      l.frame_state = 0;
      return true;
  }
}

}  // namespace

void receive_from_isr(uint8_t byte) {
  LinkState& l = link();
  uint8_t next = static_cast<uint8_t>((l.rx_head + 1) & (kRxRingBytes - 1));
  if (next == l.rx_tail) {
    l.rx_overruns = static_cast<uint8_t>(l.rx_overruns + 1);
    return;
  }
  l.rx[l.rx_head] = byte;
  l.rx_head = next;
  if (packet_ends(l, byte) && l.rx_waiting) {
    l.rx_waiting = 0;
    os::signal_from_isr(l.rx_event);
  }
}
static_assert((kRxRingBytes & (kRxRingBytes - 1)) == 0, "the ring's index wraps by mask");

// Spins in byte times: the UART's transmit-complete interrupt belongs to
// the HAL, which tells nobody (docs/cm5_os.md, The bus master). Only a send
// right after a long packet waits here.
void wait_sent() {
  while (mcu::uart::busy()) os::busy(kByteUs);
}

void Transport::send(const uint8_t* bytes, uint8_t length) {
  LinkState& l = link();
  if (l.yielded) return;  // a retry after the wait gave way to the cycle
  wait_sent();
  for (uint8_t i = 0; i < length; ++i) l.tx[i] = bytes[i];
  mcu::uart::transmit(l.tx, length, 0);
}

namespace {

constexpr uint8_t kSpinTurns = 40;  // 200 us: an 8-byte status, or the IO board's pause after its header
constexpr uint16_t kSpinTurnUs = 5;

bool take(LinkState& l, uint8_t& byte) {
  mcu::CriticalSection cs;
  if (l.rx_tail == l.rx_head) {
    l.rx_waiting = 1;
    return false;
  }
  byte = l.rx[l.rx_tail];
  l.rx_tail = static_cast<uint8_t>((l.rx_tail + 1) & (kRxRingBytes - 1));
  return true;
}

}  // namespace

// A status's bytes come at once: the first call waits for the whole packet,
// the rest find their bytes in the ring (so the deadline, a 32-bit
// division, is worked out only for a wait: 600 cycles a byte otherwise).
bool Transport::receive(uint8_t& byte, uint32_t timeout_us) {
  LinkState& l = link();
  if (take(l, byte)) return true;
  // A status starts microseconds after our instruction and its bytes come
  // every 10 us: spin for them rather than block. Blocking as the status
  // begins would keep interrupts off (the kernel's switch, some 300
  // cycles) while its first bytes arrive, and the USART holds two: the
  // simavr run lost one status in three so. Only a late status blocks.
  for (uint8_t spin = 0; spin < kSpinTurns; ++spin) {
    os::busy(kSpinTurnUs);
    if (take(l, byte)) return true;
  }
  // A wait of n ticks ends n-1 to n ms later: one tick more than the timeout.
  uint32_t ticks = (timeout_us + 999) / 1000 + 1;
  uint16_t deadline = static_cast<uint16_t>(os::ticks() + (ticks > os::kMaxTimeout ? os::kMaxTimeout : ticks));
  for (;;) {
    uint16_t now = os::ticks();
    int16_t left = static_cast<int16_t>(deadline - now);
    if (l.yielded || left <= 0) break;
    if (l.cycle_set) {
      int16_t to_cycle = static_cast<int16_t>(l.cycle_tick - now);
      if (to_cycle <= 0) {  // the cycle is due and this status overdue: give way
        l.yielded = 1;
        break;
      }
      if (to_cycle < left) left = to_cycle;
    }
    os::wait(l.rx_event, static_cast<uint16_t>(left));
    if (take(l, byte)) return true;
  }
  mcu::CriticalSection cs;
  l.rx_waiting = 0;
  return false;
}

void Transport::discard_input() {
  LinkState& l = link();
  mcu::CriticalSection cs;
  l.rx_tail = l.rx_head;
  l.rx_event.pending = 0;
  l.frame_state = 0;
}

}  // namespace bus
