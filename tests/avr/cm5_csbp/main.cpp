// The CSBP image for simavr (tests/simavr/cm5_csbp_simavr_test.cpp): the
// world model, the team station and the four CSBP engines on cm5_os
// threads on the ATmega128, as the CM5 will run them; make size counts it
// all. main() first measures the world model's calls in cycles, then runs
// the fall scenario (fall_scenario.hpp). Results in cm5_csbp (report.hpp).
#include <avr/io.h>
#include <stdint.h>

#include "cm5_os/comm/station.hpp"
#include "fall_scenario.hpp"
#include "report.hpp"
#include "vision_fw/colour_lut.hpp"

extern "C" {
__attribute__((used)) volatile Cm5CsbpReport cm5_csbp;
}

namespace {

volatile Cm5CsbpReport& report = cm5_csbp;
FallScenario scenario;
comm::Station station;

uint32_t cycles_since(uint16_t start) { return 8ul * static_cast<uint16_t>(TCNT1 - start); }

vision_fw::RegionResult region(uint8_t object, uint8_t x0, uint8_t x1, uint8_t y0, uint8_t y1) {
  vision_fw::RegionResult r{};
  r.object = object;
  r.x_min = x0, r.x_max = x1, r.y_min = y0, r.y_max = y1;
  r.pixels = static_cast<uint16_t>((x1 - x0 + 1) * (y1 - y0 + 1));
  r.centroid_x = static_cast<uint8_t>((x0 + x1) / 2);
  r.centroid_y = static_cast<uint8_t>((y0 + y1) / 2);
  return r;
}

void measure() {
  TCCR1A = 0;
  TCCR1B = 2;  // clk/8: up to 0.5 M cycles
  world::PoseEkf ekf;
  world::ekf_reset(ekf, world::Pose2{1.0f, 0.5f, 0.3f}, 0.3f, 0.3f);
  const world::EkfNoise noise = world::default_ekf_noise();
  uint16_t t = TCNT1;
  world::ekf_predict(ekf, world::Odometry{0.05f, 0.01f, 0.05f}, noise);
  report.ekf_predict_cycles = cycles_since(t);
  t = TCNT1;
  world::ekf_update_bearing(ekf, world::landmark_position(world::kYellowGoalLeftPost), 0.1f, noise);
  report.ekf_bearing_cycles = cycles_since(t);
  t = TCNT1;
  world::ekf_update_line(ekf, world::Point2{0.1f, 1.45f}, noise);
  report.ekf_line_cycles = cycles_since(t);
  const vision_fw::RegionResult regions[] = {
      region(vision_fw::kYellow, 30, 37, 60, 69), region(vision_fw::kBlue, 30, 37, 50, 59),
      region(vision_fw::kYellow, 31, 37, 40, 49), region(vision_fw::kBlue, 60, 90, 30, 70),
      region(vision_fw::kBlue, 110, 140, 31, 70), region(vision_fw::kOrange, 95, 99, 90, 94),
  };
  world::Percept percept;
  t = TCNT1;
  world::find_objects(regions, 6, world::default_camera_geometry(), world::default_percept_settings(), percept);
  report.find_objects_cycles = cycles_since(t);
  report.percept_pole_seen = percept.pole[world::kPoleYellowBottom].seen;
  uint8_t packet[comm::kMaxPacketBytes];
  world::WorldModel& w = scenario.world;
  world::world_init(w, 3, world::Pose2{1.6f, 0.0f, 0.0f});
  t = TCNT1;
  comm::station_status(station, w, comm::Decision{1, 2, 3}, 0, packet);
  report.status_packet_cycles = cycles_since(t);
}

}  // namespace

int main() {
  comm::station_init(station, 3, 500, comm::FieldLimits{csbp::kRoleCount, csbp::kBehaviourCount, csbp::kMotionCount,
                                                        csbp::kStrategyCount});
  measure();
  os::init();
  fall_scenario_start(scenario, report);
  os::start();
}
