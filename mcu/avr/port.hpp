// The AVR port of the HAL (ATmega8, ATmega128), on avr-libc.
#pragma once
#include <avr/interrupt.h>
#include <avr/pgmspace.h>
#include <stdint.h>
#include <string.h>

#define MCU_FLASH PROGMEM
// The one flash object self-programming may rewrite (mcu/hal/self_program.hpp):
// the section .flash_block, placed at its fixed address by the image's link
// line (mk/avr.mk), outside .text.
// Code that may go in the boot section's room beside the SPM routine
// (mcu/avr/boot_spm.S): flash the application cannot have otherwise (its
// block ends where the writable block starts). Nothing timed goes there.
#define MCU_BOOT_SPARE __attribute__((section(".boot"), noinline))
#define MCU_FLASH_BLOCK __attribute__((section(".flash_block")))
// A flash literal: a lambda's static, not PSTR's statement expression,
// which avr-gcc 5.4's LTO crashes on (lto_output_varpool_node) once the
// function holding it is live.
#define MCU_FLASH_STRING(s) ([] { static const char text_[] PROGMEM = s; return ::mcu::FlashString{text_}; }())

namespace mcu {
namespace port {

// avr-gcc's 3-byte integer (mcu/hal/system.hpp).
using uint24 = __uint24;

class CriticalSection {
 public:
  // Always inline: -Os would otherwise call it, 10 cycles a byte in the receive path.
  __attribute__((always_inline)) CriticalSection() : sreg_(SREG) { cli(); }
  __attribute__((always_inline)) ~CriticalSection() { SREG = sreg_; }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  uint8_t sreg_;
};

// mcu::eeprom::read (mcu/hal/eeprom.hpp): avr-libc's eeprom_read_byte's
// steps (eerd_byte.S: wait for a write, address, read strobe), inline, so
// that a caller's loop keeps its variables in the call-clobbered registers.
__attribute__((always_inline)) inline uint8_t eeprom_read(uint16_t address) {
  while (EECR & (1 << EEWE)) {
  }
  EEAR = address;
  EECR |= (1 << EERE);
  return EEDR;
}

template <class T>
inline T flash_read(const T* object) {
  T copy;
  memcpy_P(&copy, object, sizeof(T));
  return copy;
}
template <>
inline uint8_t flash_read<uint8_t>(const uint8_t* object) { return pgm_read_byte(object); }
template <>
inline char flash_read<char>(const char* object) { return static_cast<char>(pgm_read_byte(object)); }
template <>
inline uint16_t flash_read<uint16_t>(const uint16_t* object) { return pgm_read_word(object); }

// One static object per state type: its members sit at fixed addresses
// (lds/sts), as if they were plain globals.
template <class T>
struct Instance {
  static T object;
};
template <class T>
T Instance<T>::object;

template <class T>
inline T& instance() {
  static_assert(__has_trivial_constructor(T), "firmware state starts zeroed: give it init(), not a constructor");
  return Instance<T>::object;
}

}  // namespace port
}  // namespace mcu
