// boot_spm_test's report (tests/avr/boot_spm_test/main.cpp), read by
// tests/simavr/boot_spm_simavr_test.cpp: the same layout on both sides.
#pragma once
#include <stdint.h>

constexpr uint8_t kBootSpmTestPages = 128;  // the ATmega8's 8 KB in 64-byte pages

struct BootSpmTestReport {
  uint8_t programmed[kBootSpmTestPages / 8];  // bit p % 8 of byte p / 8: program() said page p was written
  uint16_t checksum_before, checksum_after;   // block_checksum() before and after
  uint8_t block_first;                        // the block object's first byte (keeps it in the image)
  uint8_t done;                               // set last
};

// The word written into every word of page p.
inline uint16_t boot_spm_test_word(uint8_t page, uint8_t word) { return static_cast<uint16_t>(0x5A00 + page * 2 + word); }
