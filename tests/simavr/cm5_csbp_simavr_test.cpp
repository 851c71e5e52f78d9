// The world model, the team station and the four CSBP engines on cm5_os's
// threads on the ATmega128 in simavr (build/avr/cm5_csbp.elf,
// tests/avr/cm5_csbp/main.cpp): the call costs in cycles, the fall
// interrupting a kick and the Role standing the robot up with the engines
// preempting each other, and every thread's stack high-water mark.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "host/simavr/avr_chip.hpp"
#include "host/simavr/probe.hpp"
#include "tests/avr/cm5_csbp/report.hpp"

namespace {

using host::simavr::AvrChip;
using mcu::host::kMs;

class Cm5CsbpSimavr : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string elf = host::simavr::avr_image_dir() + "/cm5_csbp.elf";
    symbols = host::simavr::data_symbols(elf);
    ASSERT_TRUE(symbols.count("cm5_csbp")) << "no cm5_csbp in " << elf;
    chip = std::make_unique<AvrChip>(scheduler, elf, "cm5");
    chip->power_on();
  }
  uint16_t at(size_t offset) const { return static_cast<uint16_t>(symbols.at("cm5_csbp") + offset); }
  uint8_t u8(size_t offset) const { return chip->data(at(offset)); }
  uint16_t u16(size_t offset) const { return static_cast<uint16_t>(u8(offset) | u8(offset + 1) << 8); }
  uint32_t u32(size_t offset) const { return u16(offset) | static_cast<uint32_t>(u16(offset + 2)) << 16; }
#define FIELD8(name) u8(offsetof(Cm5CsbpReport, name))
#define FIELD16(name) u16(offsetof(Cm5CsbpReport, name))
#define FIELD32(name) u32(offsetof(Cm5CsbpReport, name))

  mcu::host::Scheduler scheduler;
  std::unique_ptr<AvrChip> chip;
  std::map<std::string, uint16_t> symbols;
};

TEST_F(Cm5CsbpSimavr, AFallInterruptsTheKickOnRealThreadsAndTheRoleStandsTheRobotUp) {
  bool done = false;
  for (int s = 0; s < 200 && !done; ++s) {  // up to 20 s
    scheduler.run_until(scheduler.now() + 100 * kMs);
    done = FIELD8(kicked_after);
  }
  EXPECT_TRUE(FIELD8(threads_ok));
  std::printf("role %u behaviour %u motion %u (outcome %u), pose x %d mm, ball %d mm ahead (known %u), posture %u\n",
              FIELD8(role), FIELD8(behaviour), FIELD8(motion), FIELD8(motion_outcome), int16_t(FIELD16(pose_x_mm)),
              int16_t(FIELD16(ball_x_mm)), FIELD8(ball_known), FIELD8(posture));
  EXPECT_TRUE(FIELD8(kick_started));
  EXPECT_GT(FIELD16(kick_progress_at_fall), 30);
  EXPECT_TRUE(FIELD8(kick_failed_fell));
  EXPECT_TRUE(FIELD8(stand_up_started));
  EXPECT_TRUE(FIELD8(recovered));
  EXPECT_TRUE(FIELD8(kicked_after)) << "after standing up the attacker kicked again; at " << FIELD16(now_ms_low) << " ms";
  EXPECT_EQ(FIELD8(overflows), 0);
  const char* names[kStackCount] = {"motion", "behaviour", "role", "strategy", "feeder"};
  for (int i = 0; i < kStackCount; ++i) {
    const uint16_t used = u16(offsetof(Cm5CsbpReport, stack_used) + 2 * i);
    const uint16_t size = u16(offsetof(Cm5CsbpReport, stack_size) + 2 * i);
    std::printf("RESULT cm5_csbp.%s_stack_bytes %u bytes %u\n", names[i], used, size);
    EXPECT_GT(used, 40) << names[i];
    EXPECT_LE(used + 48, size) << names[i] << ": the preemption reserve must stay free";
  }
}

TEST_F(Cm5CsbpSimavr, TheWorldModelsCallsInCycles) {
  scheduler.run_until(scheduler.now() + 20 * kMs);
  const uint32_t predict = FIELD32(ekf_predict_cycles), bearing = FIELD32(ekf_bearing_cycles),
                 line = FIELD32(ekf_line_cycles), objects = FIELD32(find_objects_cycles),
                 status = FIELD32(status_packet_cycles);
  std::printf("RESULT cm5_csbp.ekf_predict_cycles %u cycles null\n", predict);
  std::printf("RESULT cm5_csbp.ekf_bearing_cycles %u cycles null\n", bearing);
  std::printf("RESULT cm5_csbp.ekf_line_cycles %u cycles null\n", line);
  std::printf("RESULT cm5_csbp.find_objects_cycles %u cycles null\n", objects);
  std::printf("RESULT cm5_csbp.status_packet_cycles %u cycles null\n", status);
  EXPECT_TRUE(FIELD8(percept_pole_seen));
  // Soft float, hundreds of cycles an operation. The bounds at 16 MHz: a
  // step's prediction and a bearing update under 2 ms, a line's under 5 ms,
  // a frame's post-processing under 3 ms (a frame every 50 ms).
  EXPECT_GT(predict, 1000u);
  EXPECT_LT(predict, 32000u);
  EXPECT_GT(bearing, 1000u);
  EXPECT_LT(bearing, 32000u);
  EXPECT_GT(line, 5000u);
  EXPECT_LT(line, 80000u);
  EXPECT_LT(objects, 48000u);
  EXPECT_LT(status, 16000u);
}

}  // namespace
