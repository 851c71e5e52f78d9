// The real cm5_os image (build/avr/cm5_os.elf) in simavr: the terminal and
// the team station on its USART1 (simavr's UART), the panel on its pins,
// while it masters the bus of tests/support/cm5_bus_rig.hpp; the script
// of tests/support/cm5_console_script.hpp, as the host tier runs it. Then
// every thread's stack high-water mark.
#include <gtest/gtest.h>

#include <cstdio>

#include "cm5_os/image/robot.hpp"
#include "cm5_os/os/config.hpp"
#include "tests/support/cm5_console_script.hpp"

namespace {

TEST(Cm5ConsoleSimavr, TerminalStationAndPanelOnUsart1AndThePins) {
  test::Cm5BusRig rig(test::Cm5BusRig::Backend::kSimavr);
  test::expect_console_script(rig);
  Cm5Report r = rig.report();
  const uint16_t area[6] = {os::kIdleStackBytes, 448, 416, image::kConsoleStackBytes, image::kPanelStackBytes,
                            image::kPlannerStackBytes};
  const char* names[6] = {"idle", "control", "sensors", "console", "panel", "planner"};
  for (int t = 0; t < 6; ++t) {
    std::printf("RESULT cm5_os.stack_used_%s %u of %u bytes\n", names[t], r.stack_used[t], area[t]);
    EXPECT_GT(r.stack_used[t], 0) << names[t];
    EXPECT_LE(r.stack_used[t] + os::kPreemptionReserveBytes, area[t]) << names[t] << " within its area less the reserve";
  }
  auto* avr = static_cast<host::simavr::AvrChip*>(rig.cm5);
  std::printf("RESULT cm5_os.main_stack %u bytes, static RAM %u of %u\n", avr->stack_high_water(), avr->static_ram(),
              avr->ram_size());
}

}  // namespace
