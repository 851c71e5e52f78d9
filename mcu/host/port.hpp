// The host port of the HAL: how it differs from the AVR.
//
// - Firmware code runs in zero simulated time; time advances only between
//   events (ticks, UART frames), which the Scheduler orders deterministically.
// - Interrupts never preempt: an "interrupt" is an event, so a critical
//   section has nothing to mask and is empty.
// - Flash is ordinary memory: MCU_FLASH is empty and flash_read copies.
// - Each simulated MCU owns its firmware's state: instance<T>() returns the
//   object of the MCU whose event is running (Mcu::current()).
#pragma once
#include <cstddef>
#include <type_traits>

#define MCU_FLASH
#define MCU_FLASH_BLOCK
#define MCU_BOOT_SPARE
#define MCU_FLASH_STRING(s) (::mcu::FlashString{s})

namespace mcu {
namespace host {
constexpr int kMaxStateTypes = 16;
int register_state_type(std::size_t size, std::size_t align);
// The state objects of the MCU whose event runs (null entries: not yet made).
extern void** g_state_slots;
void* allocate_state(int slot);
}  // namespace host

namespace port {

using uint24 = uint32_t;  // the host has no 3-byte integer (mcu/hal/system.hpp)

struct CriticalSection {
  CriticalSection() {}
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;
};

template <class T>
inline T flash_read(const T* object) { return *object; }

// mcu::eeprom::read (mcu/hal/eeprom.hpp): this MCU's EEPROM (mcu/host/hal.cpp).
uint8_t eeprom_read(uint16_t address);

// The index of state type T in every MCU's table of state objects.
template <class T>
inline int state_slot() {
  static_assert(std::is_trivially_default_constructible<T>::value,
                "firmware state starts zeroed: give it init(), not a constructor");
  static const int slot = host::register_state_type(sizeof(T), alignof(T));
  return slot;
}

template <class T>
inline T& instance() {
  int slot = state_slot<T>();
  void* object = host::g_state_slots[slot];
  if (object == nullptr) object = host::allocate_state(slot);
  return *static_cast<T*>(object);
}

}  // namespace port
}  // namespace mcu
