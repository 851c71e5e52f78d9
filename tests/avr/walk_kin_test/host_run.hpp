// Runs the kinematics' test image (tests/avr/walk_kin_test) in simavr and
// reads its report, on the host: shared by the simavr test and the bench.
#pragma once
#include "tests/avr/report_image.hpp"
#include "tests/avr/walk_kin_test/report.hpp"

namespace tests {

using WalkKinImage = ReportImage<walk_kin_test::Report>;

inline WalkKinImage run_walk_kin_image() { return run_report_image<walk_kin_test::Report>("walk_kin_test", 2000); }

struct WalkKinCycles {
  double figure[walk_kin_test::kFigures];
};

inline WalkKinCycles mean_cycles(const walk_kin_test::Report& report) {
  WalkKinCycles c{};
  for (int n = 0; n < walk_kin_test::kCases; ++n)
    for (int f = 0; f < walk_kin_test::kFigures; ++f) c.figure[f] += report.cycles[n][f] / double(walk_kin_test::kCases);
  return c;
}

}  // namespace tests
