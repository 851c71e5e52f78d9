// cm5_os's image as the bus master on the host backend: the same
// cm5_os/main.cpp and bus/ as on the ATmega128, against servo_fw and io_fw
// on the virtual bus (tests/support/cm5_bus_rig.hpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/support/cm5_bus_rig.hpp"

namespace {

TEST(Cm5OsBusHost, ScansSyncWritesEveryCycleReadsAndReportsErrorsAndTimeouts) {
  test::Cm5BusRig rig(test::Cm5BusRig::Backend::kHost);
  test::expect_bus_master_runs(rig, 1.5);
  std::printf("RESULT cm5_os.host_control_jitter_us %.1f us over %zu cycles\n", rig.jitter_us(),
              rig.sync_starts.size());
  EXPECT_LT(rig.jitter_us(), 500);
}

}  // namespace
