// Several robots on one simulated field (robot_sim --match, docs/playing.md):
// one scheduler and ODE world, each robot on its own bus with its own 24
// devices, master and cm5_os planner. Short scenes of the code `make sim
// SCENARIO=keeper` plays.
#include <gtest/gtest.h>

#include <cmath>

#include "host/sim/match_run.hpp"
#include "host/sim/options.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/sim/robot_script.hpp"
#include "host/world/robot_world.hpp"

namespace {

host::Options keeper_match(double attacker_x, double attacker_y, double yaw_deg, double ball_x, double ball_y,
                           double duration) {
  host::Options o;
  o.world = "field";
  o.robot = "fumanoid2009";
  o.controller = "attacker";
  o.match = "keeper";
  o.start[0] = attacker_x, o.start[1] = attacker_y, o.start[2] = yaw_deg;
  o.start_given = true;
  o.ball[0] = ball_x, o.ball[1] = ball_y;
  o.ball_given = true;
  o.duration_s = duration;
  return o;
}

// Two robots, no master: both limp. Robot 0 pushed at robot 1, 0.3 m ahead
// of it, moves it; alone robot 1 stays where it fell. Robot against robot
// collides in ODE (each robot's geoms a space of its own).
double moved_by_the_other(bool other) {
  mcu::host::Scheduler scheduler;
  host::world::RobotModel model;
  EXPECT_TRUE(host::world::robot_model("fumanoid2009", model));
  host::world::RobotWorld world(scheduler, model, 1, host::world::Physics::kDefaultStep, {}, {2.0, 0.0, 0.0});
  const std::size_t target = world.add_robot(model, {0.3, 0.0, 0.0});
  if (other) world.add_robot(model, {0.0, 0.0, 0.0});
  world.add_push({0.01, {3.0, 0.0, 0.0}, other ? 2u : 0u});  // robot 2 runs into robot 1
  world.start();
  const host::world::Pose before = world.robot(target).trunk_pose();
  scheduler.run_until(mcu::host::kS * 3 / 2);
  const host::world::Pose after = world.robot(target).trunk_pose();
  return std::hypot(after.position[0] - before.position[0], after.position[1] - before.position[1]);
}

TEST(MatchRobot, ARobotRunIntoAnotherMovesIt) {
  const double alone = moved_by_the_other(false), hit = moved_by_the_other(true);
  EXPECT_LT(alone, 0.25) << "it falls where it stands";
  EXPECT_GT(hit, alone + 0.05) << "alone " << alone << " m, hit " << hit << " m";
}

// The rig's robots each on their own bus: every device of each answers a
// PING from its own master, and a READ of robot 1's servo 1 comes from
// robot 1's chip, not robot 0's.
TEST(MatchRobot, TwoRobotsAnswerEachOnItsOwnBus) {
  host::Options o = keeper_match(0, 0, 0, 1, 0, 1);
  host::RobotRig rig(o, {{-1.0, 0.0, 0.0}, {1.0, 0.0, 3.14159}});
  rig.world().start();
  ASSERT_EQ(rig.robots(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(rig.devices(k), 25u);  // 22 servos, 2 IO boards, the vision module
  EXPECT_NE(rig.chip(1, 0), rig.chip(1, 1));
  host::Master a(rig.port(0)), b(rig.port(1));
  rig.scheduler().run_until(mcu::host::kS / 20);  // the AVRs' start-up
  const uint64_t bytes_before = rig.bus(1).bytes();
  for (uint8_t id : rig.model().servo_ids()) EXPECT_EQ(a.ping(id), dxl::Result::kOk) << "robot 0, id " << int(id);
  EXPECT_EQ(rig.bus(1).bytes(), bytes_before) << "robot 0's packets stay on its bus";
  for (uint8_t id : rig.model().servo_ids()) EXPECT_EQ(b.ping(id), dxl::Result::kOk) << "robot 1, id " << int(id);
  EXPECT_EQ(a.ping(rig.model().imu_board_id), dxl::Result::kOk);
  EXPECT_EQ(b.ping(rig.model().feet_board_id), dxl::Result::kOk);
}

// The keeper (team 1, player 1) from its goal line's middle, the ball in
// its half on the +y side, the attacker far off: it keeps to its goal area,
// steps to the ball's side, and stays up; both masters ran with no failed
// transaction.
TEST(MatchRobot, TheKeeperStaysInItsGoalAndMovesToTheBallsSide) {
  host::MatchResult r;
  ASSERT_EQ(host::run_match(keeper_match(-2.5, -1.5, 180, 1.6, 1.0, 8.0), &r), 0);
  ASSERT_EQ(r.robots.size(), 2u);
  const host::MatchRobotResult& attacker = r.robots[0];
  const host::MatchRobotResult& keeper = r.robots[1];
  EXPECT_EQ(keeper.name, "keeper");
  EXPECT_EQ(keeper.team, 1);
  EXPECT_EQ(keeper.player, 1);
  ASSERT_FALSE(keeper.roles.empty());
  EXPECT_EQ(keeper.roles.back(), 3u) << "kRoleGoalKeeper";  // csbp/ids.hpp
  EXPECT_EQ(attacker.roles.back(), 1u) << "kRoleAttacker";
  for (const host::MatchRobotResult& m : r.robots) {
    EXPECT_EQ(m.failed_transactions, 0u) << m.name;
    EXPECT_EQ(m.bus_errors, 0u) << m.name;
    EXPECT_GT(m.bus_bytes, 100000u) << m.name;
    EXPECT_EQ(m.falls, 0u) << m.name;
  }
  EXPECT_GT(keeper.in_goal_area_pct, 95.0);
  EXPECT_LT(keeper.max_goal_distance_m, 0.9);
  EXPECT_GT(keeper.end[1], 0.15) << "towards the ball's side (+y)";
  EXPECT_GT(keeper.ball_side_pct, 50.0);
  EXPECT_FALSE(r.scored);
  EXPECT_NEAR(r.sim_time_s, 8.0, 0.1);
}

}  // namespace

namespace {

// Two against two: each robot's status over real loopback UDP to its mate
// and the game server, the server's start at 2 s and stop at 4 s. Nobody
// walks before the start; the field players walk between; all stand still
// from a second after the stop; the keepers keep, the field players attack.
TEST(MatchRobot, TwoAgainstTwoTalkOverUdpAndPlayOnlyBetweenTheServersStartAndStop) {
  host::Options o = keeper_match(0, 0, 0, 0.0, 0.1, 6.0);
  o.match = "2v2";
  o.start_given = false;
  host::MatchResult r;
  ASSERT_EQ(host::run_match(o, &r), 0);
  ASSERT_EQ(r.robots.size(), 4u);
  EXPECT_NEAR(r.start_sent_s, host::kGameStartS, 0.02);
  EXPECT_NEAR(r.stop_sent_s, 6.0 - host::kAfterStopS, 0.02);
  EXPECT_EQ(r.server_sent, 8);  // start and stop to each of the four
  EXPECT_GE(r.server_received, 4 * 11) << "a status every 0.5 s from each";
  for (const host::MatchRobotResult& m : r.robots) {
    EXPECT_EQ(m.failed_transactions, 0u) << m.name;
    EXPECT_GE(m.datagrams_sent, 11) << m.name;
    // Its mate's statuses and the server's two packets came in, all accepted.
    EXPECT_GE(m.datagrams_received, 11 + 2) << m.name;
    EXPECT_EQ(m.packets_accepted, m.datagrams_received) << m.name;
    EXPECT_EQ(m.packets_rejected, 0) << m.name;
    EXPECT_NEAR(m.started_at_s, host::kGameStartS, 0.05) << m.name;
    EXPECT_NEAR(m.stopped_at_s, 6.0 - host::kAfterStopS, 0.05) << m.name;
    EXPECT_LT(m.moved_before_start_m, 0.05) << m.name << " stood until the start";
    EXPECT_LT(m.moved_after_stop_m, 0.05) << m.name << " stood after the stop";
    ASSERT_GE(m.roles.size(), 3u) << m.name;
    EXPECT_EQ(m.roles.front(), 0u) << m.name << ": kRoleNone before the start";
    EXPECT_EQ(m.roles.back(), 0u) << m.name << ": and after the stop";
    EXPECT_EQ(m.roles[1], m.player == 1 ? 3u : 1u) << m.name << ": the keeper keeps, the field player attacks";
  }
  // The field players walked towards the ball while the game was on.
  for (std::size_t k : {1u, 3u}) {
    const host::MatchRobotResult& m = r.robots[k];
    EXPECT_GT(std::hypot(m.end[0] - m.start[0], m.end[1] - m.start[1]), 0.1) << m.name;
  }
}

}  // namespace
