// What the walking engine's bench image (main.cpp) leaves in RAM for
// host/bench/bench_walk_avr.cpp and tests/simavr/walk_engine_simavr_test.cpp:
// the symbol walk_engine_bench_report. Laid out without padding on the AVR
// and on x86-64 alike (the 4-byte members first).
#pragma once
#include <stdint.h>

#include "cm5_os/walk/walk_probe.hpp"
#include "mcu/hal/system.hpp"

namespace walk_engine_bench {

constexpr uint16_t kSteps = 300;  // 3 s of control cycles at 10 ms

// Q15.16 products (mcu::multiply_q16, the engine's) the image takes of
// these raw pairs: the signs, the carries of every column, the extremes.
constexpr uint8_t kProducts = 10;
const int32_t kProductCases[kProducts][2] MCU_FLASH = {  // (flash_read on the AVR)
    {65536, 65536},           {-65536, 65536},       {-1, 32768},           {1, 32768},
    {0x7FFFFFFF, 0x7FFFFFFF}, {INT32_MIN, 65536},    {INT32_MIN, INT32_MIN}, {-123456789, 987654},
    {0x00FFFFFF, -0x00FFFFFF}, {-205887, -411774}};

struct Report {
  uint32_t max_cycles;    // the longest step
  uint32_t total_cycles;  // all kSteps steps
  uint32_t steps_taken;   // the engine's step count (legs exchanged) at the end
  uint32_t part_max_cycles[walk::kWalkParts];    // per part of the step (walk_probe.hpp), its longest
  uint32_t part_total_cycles[walk::kWalkParts];  // and all kSteps
  int32_t products[kProducts];                   // of kProductCases
  int16_t last_goal_mrad[2][7];  // the last goals, 1/1000 rad, [side][servo]
  uint8_t done;
  uint8_t pad[3];  // 124 bytes on both: no padding anywhere
};
static_assert(sizeof(Report) == 124, "the same layout on the AVR and the host");

}  // namespace walk_engine_bench
