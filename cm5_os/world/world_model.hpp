// The CM5's world model (thesis 4.2.1, 4.2.2): what every CSBP layer reads.
// The robot's pose (pose_ekf), the ball relative to the robot and on the
// field, the last frame's field objects (percept), the team mates' reported
// states (from their status packets, cm5_os/comm), the game state the
// server sets, and the robot's posture from the IMU. Plain data, updated by
// the functions below from one thread at a time (the CSBP engines read it
// under the world model's mutex on the CM5). About 330 bytes.
#pragma once
#include <stdint.h>
#include "field_map.hpp"
#include "percept.hpp"
#include "pose_ekf.hpp"

namespace world {

constexpr uint8_t kMaxTeamMates = 4;        // a kid-size team is 3 players and a substitute
constexpr uint32_t kTeamMateTimeoutMs = 2000;  // a mate not heard for longer is gone
constexpr uint32_t kBallTimeoutMs = 3000;      // a ball not seen for longer is unknown

struct BallState {
  bool known;
  Point2 relative;    // robot frame, m
  Point2 field;       // field frame, through the pose estimate
  uint32_t seen_ms;
};

// A team mate's state as its status packet reports it.
struct TeamMate {
  bool valid;
  uint8_t id;
  Pose2 pose;
  bool ball_seen;
  Point2 ball;  // field frame
  uint8_t role, behaviour, motion;  // csbp's ids
  bool fallen;
  uint32_t heard_ms;
};

enum class GamePhase : uint8_t { kInitial, kReady, kPlaying, kStopped };

struct GameState {
  GamePhase phase;
  uint8_t team;       // 0: we play towards the yellow goal (+x), 1: towards the blue one
  uint8_t strategy;   // csbp's arrangement id, set before the game
  bool kick_off;
};

enum class Posture : uint8_t { kUpright, kFallenFront, kFallenBack, kFallenSide };

struct WorldModel {
  uint8_t own_id;
  PoseEkf pose;
  EkfNoise noise;
  CameraGeometry camera;
  PerceptSettings percept_settings;
  Percept last_percept;
  uint32_t percept_ms;
  BallState ball;
  TeamMate mates[kMaxTeamMates];
  GameState game;
  Posture posture;
  float roll;  // rad, the IMU's last roll (+ to the right: lying on the right side)
};

void world_init(WorldModel& world, uint8_t own_id, const Pose2& start);
// A step report from the walking engine.
void world_on_odometry(WorldModel& world, const Odometry& step);
// One frame's regions from the vision module: field objects, the ball, and
// the pose corrected by the bearings of what was seen.
void world_on_regions(WorldModel& world, const vision_fw::RegionResult* regions, uint8_t count, uint32_t now_ms);
// The same from field objects found elsewhere (the host's vision).
void world_on_percept(WorldModel& world, const Percept& percept, uint32_t now_ms);
// Field lines seen: the feet of their perpendiculars, robot frame.
void world_on_lines(WorldModel& world, const Point2* feet, uint8_t count);
// A team mate's status; false (and nothing changed) for our own id or a
// full table.
bool world_on_team_mate(WorldModel& world, const TeamMate& mate, uint32_t now_ms);
// Ages out the ball and the team mates.
void world_tick(WorldModel& world, uint32_t now_ms);
// The posture from the IMU's pitch and roll (rad; pitch positive forward,
// roll to the right); the roll is kept (on which side the robot lies).
void world_on_attitude(WorldModel& world, float pitch, float roll);

// The goal we attack and the one we defend, in the field frame.
Point2 opponent_goal(const WorldModel& world);
Point2 own_goal(const WorldModel& world);
// A field point in the robot's frame.
Point2 to_robot_frame(const Pose2& pose, const Point2& field_point);
Point2 to_field_frame(const Pose2& pose, const Point2& robot_point);

}  // namespace world
