// The CSBP image for simavr (tests/simavr/cm5_csbp_simavr_test.cpp): the
// world model, the team station and the four CSBP engines on cm5_os
// threads on the ATmega128, as the CM5 will run them; make size counts it
// all. main() first measures the world model's calls in cycles, then starts
// the engines with the robot an attacker at the ball, and a feeder thread
// plays the vision (the ball's bearing from the pose estimate) and the IMU:
// it makes the robot fall a third into its kick and stand up again at 80 %
// of the stand-up. Results in cm5_csbp (report.hpp).
#include <avr/io.h>
#include <math.h>
#include <stdint.h>

#include "cm5_os/comm/station.hpp"
#include "cm5_os/csbp/planner_threads.hpp"
#include "cm5_os/csbp/walk_standin.hpp"
#include "vision_fw/colour_lut.hpp"
#include "report.hpp"

extern "C" {
__attribute__((used)) volatile Cm5CsbpReport cm5_csbp;
}

namespace {

volatile Cm5CsbpReport& report = cm5_csbp;
world::WorldModel world_model;
comm::Station station;
csbp::WalkStandIn walk;
csbp::Planner planner;
csbp::PlannerThreads threads;
os::Mutex world_mutex;
uint16_t goals[csbp::kMotionJoints];
constexpr world::Point2 kBall{1.75f, -0.03f};

void write_goals(void*, const uint16_t*) {}  // the bus master's sync write, not in this image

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
  world::find_objects(regions, 6, world_model.camera, world_model.percept_settings, percept);
  report.find_objects_cycles = cycles_since(t);
  report.percept_pole_seen = percept.pole[world::kPoleYellowBottom].seen;
  uint8_t packet[comm::kMaxPacketBytes];
  t = TCNT1;
  comm::station_status(station, world_model, comm::Decision{1, 2, 3}, 0, packet);
  report.status_packet_cycles = cycles_since(t);
}

// The camera and the IMU: every 100 ms the ball's sighting from the pose
// estimate; every 10 ms a look at the layers' status for the scenario's
// milestones (a failure shows until the layer above reacts, 50 ms at most),
// the fall and the getting up.
void feeder(void*) {
  uint32_t now_ms = 0;
  uint8_t kick_ticket = 0;
  for (;;) {
    os::sleep(10);
    now_ms += 10;
    os::lock(world_mutex);
    if (now_ms % 100 == 0) {
      world::Percept p{};
      const world::Point2 r = world::to_robot_frame(world_model.pose.mean, kBall);
      p.ball = world::BallSighting{true, atan2f(r.y, r.x), sqrtf(r.x * r.x + r.y * r.y)};
      world::world_on_percept(world_model, p, now_ms);
      world::world_tick(world_model, now_ms);
    }
    const csbp::Status m = csbp::motion_status(planner.motion);
    const csbp::Status b = csbp::behaviour_status(planner.behaviour);
    const bool kick = m.scenario == csbp::kMotionKickLeft || m.scenario == csbp::kMotionKickRight;
    if (!report.kick_started && kick && b.scenario == csbp::kBehaviourKick && m.progress > 30) {
      report.kick_started = 1;
      report.kick_progress_at_fall = m.progress;
      world::world_on_attitude(world_model, 1.4f, 0.0f);
    }
    if (report.kick_started && b.scenario == csbp::kBehaviourKick && b.outcome == csbp::Outcome::kFailed &&
        b.reason == csbp::Reason::kFell)
      report.kick_failed_fell = 1;
    if (report.kick_failed_fell && m.scenario == csbp::kMotionStandUpFront) {
      report.stand_up_started = 1;
      if (m.progress > 80) world::world_on_attitude(world_model, 0.1f, 0.0f);
    }
    if (report.stand_up_started && !planner.role.recovering && planner.role.falls == 1) {
      if (!report.recovered) kick_ticket = m.ticket;
      report.recovered = 1;
    }
    if (report.recovered && kick && m.outcome == csbp::Outcome::kSucceeded && m.ticket != kick_ticket)
      report.kicked_after = 1;
    report.stack_used[kStackMotion] = os::stack_used(threads.motion);
    report.stack_used[kStackBehaviour] = os::stack_used(threads.behaviour);
    report.stack_used[kStackRole] = os::stack_used(threads.role);
    report.stack_used[kStackStrategy] = os::stack_used(threads.strategy);
    report.stack_used[kStackFeeder] = os::stack_used(os::current());
    report.overflows = os_stack_overflows;
    report.role = csbp::role_status(planner.role).scenario;
    report.behaviour = b.scenario;
    report.motion = m.scenario;
    report.motion_outcome = static_cast<uint8_t>(m.outcome);
    report.pose_x_mm = static_cast<int16_t>(world_model.pose.mean.x * 1000);
    report.ball_x_mm = static_cast<int16_t>(world_model.ball.relative.x * 1000);
    report.ball_known = world_model.ball.known;
    report.posture = static_cast<uint8_t>(world_model.posture);
    report.now_ms_low = static_cast<uint16_t>(now_ms);
    os::unlock(world_mutex);
  }
}

constexpr uint16_t kFeederStackBytes = 224;

}  // namespace

int main() {
  world::world_init(world_model, 3, world::Pose2{1.6f, 0.0f, 0.0f});
  world_model.game.phase = world::GamePhase::kPlaying;
  comm::station_init(station, 3, 500, comm::FieldLimits{csbp::kRoleCount, csbp::kBehaviourCount, csbp::kMotionCount,
                                                        csbp::kStrategyCount});
  measure();
  csbp::standin_init(walk);
  for (uint16_t& g : goals) g = 512;
  csbp::planner_init(planner, world_model, csbp::standin_interface(walk), csbp::JointSink{nullptr, write_goals}, goals, 3);
  csbp::switch_role(planner.role, csbp::kRoleAttacker);
  os::init();
  report.threads_ok = csbp::planner_start_threads(planner, world_mutex, threads) &&
                      os::create(feeder, nullptr, 5, kFeederStackBytes) != os::kNoThread;
  report.stack_size[kStackMotion] = csbp::kMotionStackBytes;
  report.stack_size[kStackBehaviour] = csbp::kBehaviourStackBytes;
  report.stack_size[kStackRole] = csbp::kRoleStackBytes;
  report.stack_size[kStackStrategy] = csbp::kStrategyStackBytes;
  report.stack_size[kStackFeeder] = kFeederStackBytes;
  os::start();
}
