// The CM5's buttons and LEDs (cm5_os/comm/panel, thesis 3.2.1 and 4.2.2):
// each button's effect once debounced, bounces ignored, held buttons acting
// once, team and strategy locked while playing, and the LEDs showing the
// state.
#include <gtest/gtest.h>

#include "cm5_os/comm/panel.hpp"
#include "cm5_os/csbp/ids.hpp"
#include "cm5_os/csbp/role_layer.hpp"
#include "cm5_os/csbp/walk_standin.hpp"

namespace {

using namespace comm;

struct Rig {
  world::WorldModel world;
  csbp::WalkStandIn walk;
  csbp::Planner planner;
  uint16_t goals[csbp::kMotionJoints];
  Panel panel;

  Rig() {
    world::world_init(world, 2, world::Pose2{0, 0, 0});
    csbp::standin_init(walk);
    for (uint16_t& g : goals) g = 512;
    csbp::planner_init(planner, world, csbp::standin_interface(walk), csbp::JointSink{nullptr, [](void*, const uint16_t*) {}},
                       goals, 2);
    panel_init(panel);
  }
  // Holds `buttons` for `ms` (sampled every 5 ms), then releases them for 50 ms.
  uint8_t press(uint8_t buttons, int ms = 40) {
    uint8_t acted = 0;
    for (int t = 0; t < ms; t += 5) acted |= panel_sample(panel, buttons, 5, world, planner);
    for (int t = 0; t < 50; t += 5) acted |= panel_sample(panel, 0, 5, world, planner);
    return acted;
  }
  bool led(PanelLed l) { return (panel_leds(panel, world, planner) >> l) & 1; }
};

constexpr uint8_t bit(PanelButton b) { return static_cast<uint8_t>(1u << b); }

TEST(Panel, StartAndStopSetTheGamePhase) {
  Rig rig;
  EXPECT_FALSE(rig.led(kLedPlaying));
  EXPECT_EQ(rig.press(bit(kButtonStart)), bit(kButtonStart));
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kPlaying);
  EXPECT_TRUE(rig.led(kLedPlaying));
  rig.press(bit(kButtonStop));
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kStopped);
  EXPECT_FALSE(rig.led(kLedPlaying));
}

TEST(Panel, ABounceShorterThanTheDebounceTimeDoesNothingAndAHeldButtonActsOnce) {
  Rig rig;
  // Contact bounce: pressed for 10 ms at a time, 5 ms open between.
  for (int k = 0; k < 6; ++k) {
    for (int t = 0; t < 10; t += 5) EXPECT_EQ(panel_sample(rig.panel, bit(kButtonTeam), 5, rig.world, rig.planner), 0);
    panel_sample(rig.panel, 0, 5, rig.world, rig.planner);
  }
  EXPECT_EQ(rig.world.game.team, 0);
  // Held for 2 s: one toggle.
  rig.press(bit(kButtonTeam), 2000);
  EXPECT_EQ(rig.world.game.team, 1);
  EXPECT_TRUE(rig.led(kLedTeam));
}

TEST(Panel, RoleCyclesThroughTheRolesAndTheLedsShowTheRunningOne) {
  Rig rig;
  const uint8_t expected[] = {csbp::kRoleAttacker, csbp::kRoleDefender, csbp::kRoleGoalKeeper, csbp::kRoleNone};
  for (uint8_t role : expected) {
    rig.press(bit(kButtonRole));
    csbp::role_step(rig.planner.role, 50);
    EXPECT_EQ(csbp::role_status(rig.planner.role).scenario, role);
    EXPECT_EQ(rig.led(kLedRole0), (role & 1) != 0) << int(role);
    EXPECT_EQ(rig.led(kLedRole1), (role & 2) != 0) << int(role);
  }
}

TEST(Panel, TeamAndStrategyAreLockedWhilePlaying) {
  Rig rig;
  rig.press(bit(kButtonStrategy));
  EXPECT_EQ(rig.world.game.strategy, 1);
  rig.press(bit(kButtonStart));
  rig.press(bit(kButtonStrategy));
  rig.press(bit(kButtonTeam));
  EXPECT_EQ(rig.world.game.strategy, 1);
  EXPECT_EQ(rig.world.game.team, 0);
  rig.press(bit(kButtonStop));
  rig.press(bit(kButtonStrategy));
  rig.press(bit(kButtonStrategy));
  EXPECT_EQ(rig.world.game.strategy, 0) << "wraps after the last arrangement";
}

TEST(Panel, TwoButtonsAtOnceBothAct) {
  Rig rig;
  EXPECT_EQ(rig.press(bit(kButtonTeam) | bit(kButtonStrategy)), bit(kButtonTeam) | bit(kButtonStrategy));
  EXPECT_EQ(rig.world.game.team, 1);
  EXPECT_EQ(rig.world.game.strategy, 1);
}

TEST(Panel, TheLedsShowAliveBallAndFall) {
  Rig rig;
  bool seen_on = false, seen_off = false;
  for (int t = 0; t < 2000; t += 10) {
    panel_sample(rig.panel, 0, 10, rig.world, rig.planner);
    (rig.led(kLedAlive) ? seen_on : seen_off) = true;
  }
  EXPECT_TRUE(seen_on && seen_off) << "the alive LED blinks";
  EXPECT_FALSE(rig.led(kLedBall));
  rig.world.ball.known = true;
  EXPECT_TRUE(rig.led(kLedBall));
  EXPECT_FALSE(rig.led(kLedFallen));
  rig.world.posture = world::Posture::kFallenBack;
  EXPECT_TRUE(rig.led(kLedFallen));
}

}  // namespace
