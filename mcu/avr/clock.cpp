// The 2 kHz tick: an 8-bit timer at 4 us a count, reloaded for 125 counts;
// at MCU_TICK_HZ 250 (mcu/hal/clock.hpp) 16 us a count, 250 counts.
#include "../hal/clock.hpp"
#include "../hal/system.hpp"
#include "chip.hpp"
#include "firmware_port.hpp"

namespace {
#if MCU_TICK_HZ == 2000
constexpr uint16_t kPrescaler = 64;
constexpr uint8_t kCountsPerTick = 125;  // 500 us / 4 us
#elif MCU_TICK_HZ == 250
constexpr uint16_t kPrescaler = 256;
constexpr uint8_t kCountsPerTick = 250;  // 4 ms / 16 us
#else
#error "MCU_TICK_HZ: 2000 or 250"
#endif
static_assert(16000000UL / kPrescaler / kCountsPerTick == mcu::clock::kTickHz, "tick timer settings");
volatile uint16_t g_ticks;
}  // namespace

volatile uint8_t mcu_tick_pending;

namespace mcu {
namespace clock {

void init() {
  MCU_TICK_TCNT = static_cast<uint8_t>(256 - kCountsPerTick);
  MCU_TICK_START(kPrescaler);
  MCU_TICK_IRQ_ON();
}

uint16_t ticks() {
  CriticalSection cs;
  return g_ticks;
}

uint8_t take_ticks() {
  CriticalSection cs;
  uint8_t n = mcu_tick_pending;
  mcu_tick_pending = 0;
  return n;
}

}  // namespace clock
}  // namespace mcu

ISR(MCU_TICK_VECTOR) {
  // Adding keeps the period exact however late the interrupt ran.
  MCU_TICK_TCNT = static_cast<uint8_t>(MCU_TICK_TCNT + (256 - kCountsPerTick));
  g_ticks = g_ticks + 1;
  if (mcu_tick_pending != 255) mcu_tick_pending = mcu_tick_pending + 1;
#if MCU_UART_ARMED
  // An armed transmission lapses (mcu::uart::kArmLifetimeTicks).
  uint8_t arm = mcu_tx_arm_ticks;
  if (arm != 0) {
    arm = static_cast<uint8_t>(arm - 1);
    mcu_tx_arm_ticks = arm == kArmFirstOfTwo ? 0 : arm;  // transmit_on_two() lapses too
  }
#endif
#if MCU_UART_SKIP
  // So does a skip of another device's packet (mcu::uart::kSkipLifetimeTicks).
  uint8_t skip = mcu_rx_skip_ticks;
  if (skip != 0) {
    skip = static_cast<uint8_t>(skip - 1);
    if (skip == 0) {
      mcu_rx_skip = 0;
      if (mcu_rx_hunt == 5) mcu_rx_hunt = 0;  // skip_blocks()'s next ID: the parser's (its timeout)
    }
    mcu_rx_skip_ticks = skip;
  }
#endif
  mcu::wake();
}
