// robot_sim --match keeper|2v2: several robots on one field (docs/playing.md).
// One scheduler, one Physics and Field, and per robot its own bus with its
// 25 devices, its vision module among them (robot_rig.hpp), its own master (robot_script.hpp) and its own
// brain (player_motion.hpp: cm5_os's planner, vision and world model). The
// masters run at once (turns.hpp: a thread each, one at a time), each
// robot's camera sees the others (unless --match-blind).
//   keeper  the attacker of --controller attacker (team 0, player 3, its
//           start and the ball from --seed) against a goalkeeper (team 1,
//           player 1: strategy_layer.cpp's GoalKeeper) starting in the
//           yellow goal it defends
//   2v2     two teams of two, keeper and field player each, their team
//           messages and the game server's start and stop (match_radio.hpp)
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "host/sim/options.hpp"

namespace host {

// One robot's figures in a match.
struct MatchRobotResult {
  std::string name;               // "attacker", "keeper", "blue1", ...
  uint8_t team = 0, player = 3;
  double start[3] = {0, 0, 0};    // m, m, deg
  double distance_walked_m = 0;   // the trunk's path, sampled every 0.5 s
  uint32_t falls = 0;
  uint32_t ball_touches = 0;      // the ball came within kFootTouchM of a foot's centre or kTouchM of the trunk's (over the carpet)
  uint32_t saves = 0;             // touches within kSaveZoneM of its own goal line
  uint32_t dives = 0;             // the keeper's dive motions played (each a fall, counted in falls too)
  uint64_t failed_transactions = 0, bus_bytes = 0, bus_errors = 0;
  // Its own vision module (robot_rig.hpp): frames read over its bus and
  // seen, of the renders shown to it (PlayerMotion::VisionBusStats).
  uint32_t vision_frames = 0, vision_renders = 0, vision_unanswered = 0, vision_torn = 0;
  double end[2] = {0, 0};
  // How it kept its goal (the keeper): the share of the periods its trunk
  // stood in its own goal area (0.3 m of slack), the largest distance from
  // its goal's centre, and, of the periods with the ball in its half and
  // off the middle (|y| > 0.3 m), the share it stood on the ball's side.
  double in_goal_area_pct = 0, max_goal_distance_m = 0, ball_side_pct = 0;
  std::vector<uint8_t> roles;     // every role it played (csbp/ids.hpp), in order
  // 2v2: its team messages (match_radio.hpp), and when its world model
  // took the server's start and stop (-1: never); how far its trunk went
  // before the start, and from 1 s after the stop to the end.
  int datagrams_sent = 0, datagrams_received = 0;
  uint16_t packets_accepted = 0, packets_rejected = 0;
  double started_at_s = -1, stopped_at_s = -1;
  double moved_before_start_m = 0, moved_after_stop_m = 0;
};

constexpr double kTouchM = 0.22;      // the trunk: half its depth, the leg's reach and the ball's radius
constexpr double kFootTouchM = 0.12;  // a foot: half its length and the ball's radius
constexpr double kSaveZoneM = 1.2;   // from the goal line: the keeper's box and a step

struct MatchResult {
  std::string match;
  double sim_time_s = 0, wall_time_s = 0;
  bool scored = false, own_goal = false;  // the yellow goal (team 0's), the blue one
  double time_to_score_s = -1;
  int goals[2] = {0, 0};          // per team
  uint32_t ball_outs = 0;
  uint64_t handovers = 0;         // turns.hpp's: the masters' threads taking turns
  // 2v2: the game server's start and stop (sim time), its datagrams.
  double start_sent_s = -1, stop_sent_s = -1;
  int server_sent = 0, server_received = 0;
  std::vector<MatchRobotResult> robots;
};

constexpr double kGameStartS = 2.0;   // 2v2: the server's start
constexpr double kAfterStopS = 2.0;   // 2v2: the match runs on after the server's stop (a goal, or the end)

// Returns the process exit code (0 ok, 1 a failure, its message on stderr).
int run_match(const Options& options, MatchResult* result = nullptr);

}  // namespace host
