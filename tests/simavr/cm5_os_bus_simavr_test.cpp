// The real cm5_os image (build/avr/cm5_os.elf) as the bus master of the real
// servo_fw and io_fw images, all in simavr on one simulated bus
// (tests/support/cm5_bus_rig.hpp): the scan finds them, the SYNC_WRITE every
// 10 ms moves them, the reads come back, the missing vision module times
// out and is reported, a servo's error bit reaches the caller; the control
// cycle's jitter under that full bus traffic, and every thread's stack.
#include <gtest/gtest.h>

#include <cstdio>

#include "cm5_os/image/robot.hpp"
#include "cm5_os/os/config.hpp"
#include "tests/support/cm5_bus_rig.hpp"

namespace {

TEST(Cm5OsBusSimavr, TheRealImagesScanSyncWriteReadAndReportErrorsAndTimeouts) {
  test::Cm5BusRig rig(test::Cm5BusRig::Backend::kSimavr);
  test::expect_bus_master_runs(rig, 1.5);
  double jitter = rig.jitter_us();
  std::printf("RESULT cm5_os.control_jitter_us %.1f us over %zu cycles\n", jitter, rig.sync_starts.size());
  EXPECT_LT(jitter, 200) << "the 10 ms cycle under full bus traffic";
  Cm5Report r = rig.report();
  std::printf("RESULT cm5_os.bus_reads %u ok, %u failed, io %u; the CM5's USART lost %llu bytes\n", r.reads_ok, r.reads_failed,
              r.io_reads_ok, static_cast<unsigned long long>(static_cast<host::simavr::AvrChip*>(rig.cm5)->overruns()));
  // Every thread's stack high-water mark stays inside its area (and its
  // reserve): idle 128, control 448, sensors 416, then the user interface's
  // console, panel and planner (cm5_os/image/robot.hpp).
  const uint16_t area[6] = {os::kIdleStackBytes, 448, 416, image::kConsoleStackBytes, image::kPanelStackBytes,
                            image::kPlannerStackBytes};
  for (int t = 0; t < 6; ++t) {
    std::printf("RESULT cm5_os.stack_used_%d %u of %u bytes\n", t, r.stack_used[t], area[t]);
    EXPECT_GT(r.stack_used[t], 0) << "thread " << t;
    EXPECT_LE(r.stack_used[t] + 48, area[t] + 0) << "thread " << t << " within its area less the reserve";
  }
}

}  // namespace
