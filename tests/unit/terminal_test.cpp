// The serial terminal (cm5_os/comm/terminal, thesis 4.2.2): each command's
// effect and answer, and every bad line answered with its reason and no
// change.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "cm5_os/comm/terminal.hpp"
#include "cm5_os/csbp/walk_standin.hpp"

namespace {

struct Rig {
  world::WorldModel world;
  csbp::WalkStandIn walk;
  csbp::Planner planner;
  uint16_t goals[csbp::kMotionJoints];
  bool bus_answers = true;
  comm::Terminal terminal;
  char reply[comm::kTerminalReplyBytes];

  Rig() {
    world::world_init(world, 2, world::Pose2{1.25f, -0.5f, 0.75f});
    csbp::standin_init(walk);
    for (uint16_t& g : goals) g = 512;
    csbp::planner_init(planner, world, csbp::standin_interface(walk), csbp::JointSink{nullptr, [](void*, const uint16_t*) {}},
                       goals, 2);
    terminal = comm::Terminal{&world, &planner,
                              [](void* c, uint16_t* p) {
                                if (!static_cast<Rig*>(c)->bus_answers) return false;
                                for (uint8_t j = 0; j < csbp::kMotionJoints; ++j) p[j] = j < 3 ? uint16_t(400 + j) : 0xFFFF;
                                return true;
                              },
                              this};
  }
  std::string run(const char* line, bool expect_ok = true) {
    EXPECT_EQ(comm::terminal_command(terminal, line, reply), expect_ok) << line << " -> " << reply;
    return reply;
  }
};

TEST(Terminal, CommandsDoWhatTheySay) {
  Rig rig;
  EXPECT_EQ(rig.run("status"), "role None behaviour Stand motion Stand pose 1250 -500 750 ball none\n");
  EXPECT_EQ(rig.run("  team 1 "), "ok\n");
  EXPECT_EQ(rig.world.game.team, 1);
  EXPECT_EQ(rig.run("strategy 2"), "ok\n");
  EXPECT_EQ(rig.world.game.strategy, csbp::kStrategyDefensive);
  EXPECT_EQ(rig.run("start\r\n"), "ok\n");
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kPlaying);
  EXPECT_EQ(rig.run("role goalkeeper"), "ok\n");
  csbp::role_step(rig.planner.role, 50);
  EXPECT_EQ(csbp::role_status(rig.planner.role).scenario, csbp::kRoleGoalKeeper);
  EXPECT_EQ(rig.run("stop"), "ok\n");
  EXPECT_EQ(rig.world.game.phase, world::GamePhase::kStopped);
  EXPECT_EQ(rig.run("rec 300").substr(0, 24), "K 300 400 401 402 - - - ");
  EXPECT_NE(rig.run("help").find("rec <ms>"), std::string::npos);
}

TEST(Terminal, ABadLineGetsItsReasonAndChangesNothing) {
  Rig rig;
  const world::GameState before = rig.world.game;
  EXPECT_EQ(rig.run("", false), "error: empty line (help lists the commands)\n");
  EXPECT_EQ(rig.run("kick", false), "error: unknown command (help lists them)\n");
  EXPECT_EQ(rig.run("team 2", false), "error: team takes 0 or 1\n");
  EXPECT_EQ(rig.run("team x", false), "error: team takes 0 or 1\n");
  EXPECT_EQ(rig.run("strategy 3", false).substr(0, 24), "error: strategy takes 0 ");
  EXPECT_EQ(rig.run("start now", false), "error: this command takes no argument\n");
  EXPECT_EQ(rig.run("role striker", false), "error: no such role (none attacker defender goalkeeper)\n");
  EXPECT_EQ(rig.run("team 1 0", false), "error: too many words\n");
  EXPECT_EQ(rig.run("rec 0", false), "error: rec takes the frame's duration in ms, 1..60000\n");
  rig.bus_answers = false;
  EXPECT_EQ(rig.run("rec 100", false), "error: the bus did not answer\n");
  EXPECT_EQ(0, std::memcmp(&before, &rig.world.game, sizeof before));
  csbp::role_step(rig.planner.role, 50);
  EXPECT_EQ(csbp::role_status(rig.planner.role).scenario, csbp::kRoleNone);
}

// The terminal keeps its names in flash: they are csbp/ids.cpp's.
TEST(Terminal, StatusNamesAreCsbpsNames) {
  Rig rig;
  uint32_t now = 0;
  for (uint8_t id = 0; id < csbp::kRoleCount; ++id) {
    csbp::switch_role(rig.planner.role, id);
    for (int i = 0; i < 4; ++i) csbp::role_step(rig.planner.role, now += 50);
    ASSERT_EQ(csbp::role_status(rig.planner.role).scenario, id);
    const std::string status = rig.run("status");
    EXPECT_EQ(status.rfind(std::string("role ") + csbp::role_name(id) + " behaviour ", 0), 0u) << status;
    const std::string behaviour = csbp::behaviour_name(csbp::behaviour_status(rig.planner.behaviour).scenario);
    EXPECT_NE(status.find(" behaviour " + behaviour + " motion "), std::string::npos) << status;
    const std::string motion = csbp::motion_name(csbp::motion_status(rig.planner.motion).scenario);
    EXPECT_NE(status.find(" motion " + motion + " pose "), std::string::npos) << status;
  }
}

}  // namespace
