// The cm5_os image's terminal, station and panel on the host backend: the
// script of tests/support/cm5_console_script.hpp, as the simavr tier runs
// it with the real image.
#include <gtest/gtest.h>

#include "tests/support/cm5_console_script.hpp"

namespace {

TEST(Cm5ConsoleHost, TerminalStationAndPanelOnUsart1AndThePins) {
  test::Cm5BusRig rig(test::Cm5BusRig::Backend::kHost);
  test::expect_console_script(rig);
}

}  // namespace
