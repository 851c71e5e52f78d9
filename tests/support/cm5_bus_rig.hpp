// The bench of host/sim/cm5_rig.hpp, and what both tiers assert of it.
#pragma once
#include <gtest/gtest.h>

#include "host/sim/cm5_rig.hpp"
#include "mcu/dxl/master.hpp"

namespace test {

using Cm5BusRig = host::Cm5Rig;

// What both tiers assert of a run of `seconds`: the scan, the cycle, the
// servos following the goals, the reads, the IO board, the missing vision
// module, the low-voltage servo's error bit.
inline void expect_bus_master_runs(Cm5BusRig& rig, double seconds) {
  using mcu::host::kMs;
  double low[Cm5BusRig::kServos], high[Cm5BusRig::kServos];
  for (int i = 0; i < Cm5BusRig::kServos; ++i) low[i] = high[i] = rig.bench.servo(i).position_counts();
  int steps = static_cast<int>(seconds * 1000 / 20);
  for (int s = 0; s < steps; ++s) {
    rig.run_for(20 * kMs);
    for (int i = 0; i < Cm5BusRig::kServos; ++i) {
      double p = rig.bench.servo(i).position_counts();
      if (p < low[i]) low[i] = p;
      if (p > high[i]) high[i] = p;
    }
  }
  Cm5Report r = rig.report();
  ASSERT_EQ(r.scan_done, 1);
  ASSERT_EQ(r.found, 4) << "three servos and the IO board; the vision module is not on the bus";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.ids[i], i + 1);
    EXPECT_EQ(r.models[i], 12);
  }
  EXPECT_EQ(r.ids[3], Cm5BusRig::kIoId);
  EXPECT_EQ(r.models[3], 0x5101);
  // A SYNC_WRITE every 10 ms from the first cycle on.
  double expected_cycles = seconds * 100;
  EXPECT_GT(r.cycles, expected_cycles * 0.9);
  EXPECT_LT(r.cycles, expected_cycles + 1);
  EXPECT_GE(rig.sync_starts.size() + 1, r.cycles);
  // The goals sweep 412-612 in 2 s: every servo follows most of it (the
  // one on 5 V more slowly).
  for (int i = 0; i < Cm5BusRig::kServos; ++i) {
    bool weak = i + 1 == Cm5BusRig::kLowVoltageServo;
    EXPECT_LT(low[i], weak ? 470 : 440) << "servo " << i + 1;
    EXPECT_GT(high[i], 560) << "servo " << i + 1;
  }
  EXPECT_GT(r.reads_ok, static_cast<uint32_t>(seconds * 1000));  // well over a read a millisecond
  EXPECT_EQ(r.reads_failed, 0u);
  EXPECT_GT(r.io_reads_ok, static_cast<uint32_t>(seconds * 200));
  EXPECT_GT(r.vision_timeouts, 2);
  EXPECT_EQ(r.vision_result, static_cast<uint8_t>(dxl::Result::kTimeout));
  for (int i = 0; i < Cm5BusRig::kServos; ++i) {
    if (i + 1 == Cm5BusRig::kLowVoltageServo) EXPECT_EQ(r.errors[i] & 1, 1) << "the input voltage bit came up";
    else EXPECT_EQ(r.errors[i], 0) << "servo " << i + 1;
    EXPECT_GT(r.position[i], 380);
    EXPECT_LT(r.position[i], 650);
  }
  EXPECT_EQ(rig.bus.collisions(), 0u);
}

}  // namespace test
