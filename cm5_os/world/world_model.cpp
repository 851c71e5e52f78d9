#include "world_model.hpp"

#include <math.h>

namespace world {

namespace {

constexpr float kFallenAngle = 1.0f;  // rad from upright (57 degrees): lying, not leaning

void use_bearing(WorldModel& world, uint8_t landmark, float bearing) {
  ekf_update_bearing(world.pose, landmark_position(landmark), bearing, world.noise);
}

// A goal's posts where the blob's edge is a post; the centre only when no
// post is in view and the goal is whole (never: a goal cut by the image's
// edge has its centre biased), so the centre is not used.
void use_goal(WorldModel& world, const GoalSighting& goal, uint8_t centre_landmark) {
  if (!goal.seen) return;
  if (goal.left_post_seen) use_bearing(world, static_cast<uint8_t>(centre_landmark + 1), goal.left_post_bearing);
  if (goal.right_post_seen) use_bearing(world, static_cast<uint8_t>(centre_landmark + 2), goal.right_post_bearing);
}

}  // namespace

void world_init(WorldModel& world, uint8_t own_id, const Pose2& start) {
  world = WorldModel{};
  world.own_id = own_id;
  world.noise = default_ekf_noise();
  world.camera = default_camera_geometry();
  world.percept_settings = default_percept_settings();
  ekf_reset(world.pose, start, 0.3f, 0.3f);
}

void world_on_odometry(WorldModel& world, const Odometry& step) {
  ekf_predict(world.pose, step, world.noise);
  if (!world.ball.known) return;
  // The ball stays where it was on the field: move it in the robot's frame.
  const float c = cosf(step.dtheta), s = sinf(step.dtheta);
  const float x = world.ball.relative.x - step.dx, y = world.ball.relative.y - step.dy;
  world.ball.relative.x = x * c + y * s;
  world.ball.relative.y = -x * s + y * c;
}

void world_on_regions(WorldModel& world, const vision_fw::RegionResult* regions, uint8_t count, uint32_t now_ms) {
  Percept percept;
  find_objects(regions, count, world.camera, world.percept_settings, percept);
  world_on_percept(world, percept, now_ms);
}

void world_on_percept(WorldModel& world, const Percept& percept, uint32_t now_ms) {
  world.last_percept = percept;
  world.percept_ms = now_ms;
  use_goal(world, percept.goal[kYellowGoalIndex], kYellowGoal);
  use_goal(world, percept.goal[kBlueGoalIndex], kBlueGoal);
  if (percept.pole[kPoleYellowBottom].seen) use_bearing(world, kPoleYby, percept.pole[kPoleYellowBottom].bearing);
  if (percept.pole[kPoleBlueBottom].seen) use_bearing(world, kPoleByb, percept.pole[kPoleBlueBottom].bearing);
  if (percept.ball.seen && percept.ball.distance > 0) {
    world.ball.known = true;
    world.ball.seen_ms = now_ms;
    world.ball.relative.x = percept.ball.distance * cosf(percept.ball.bearing);
    world.ball.relative.y = percept.ball.distance * sinf(percept.ball.bearing);
  }
  if (world.ball.known) world.ball.field = to_field_frame(world.pose.mean, world.ball.relative);
}

void world_on_lines(WorldModel& world, const Point2* feet, uint8_t count) {
  for (uint8_t i = 0; i < count; ++i) ekf_update_line(world.pose, feet[i], world.noise);
}

bool world_on_team_mate(WorldModel& world, const TeamMate& mate, uint32_t now_ms) {
  if (mate.id == world.own_id) return false;
  TeamMate* slot = nullptr;
  for (TeamMate& m : world.mates)
    if (m.valid && m.id == mate.id) slot = &m;
  for (TeamMate& m : world.mates)
    if (!slot && !m.valid) slot = &m;
  if (!slot) return false;
  *slot = mate;
  slot->valid = true;
  slot->heard_ms = now_ms;
  return true;
}

void world_tick(WorldModel& world, uint32_t now_ms) {
  if (world.ball.known && now_ms - world.ball.seen_ms > kBallTimeoutMs) world.ball.known = false;
  for (TeamMate& m : world.mates)
    if (m.valid && now_ms - m.heard_ms > kTeamMateTimeoutMs) m.valid = false;
}

// The IMU's angles are two tilts of the world's up in the trunk's axes
// (pitch = atan2(-up.x, up.z), roll = atan2(up.y, up.z)). Lying, up.z is
// near 0 and the angle across the fall may read anything near +-90: on a
// side the pitch, on the front or back the roll. So the side is taken when
// the roll is past the fallen angle and up's sideways part (sin roll cos
// pitch) is the larger; otherwise the pitch's sign says front or back.
void world_on_attitude(WorldModel& world, float pitch, float roll) {
  world.roll = roll;
  const bool pitched = fabsf(pitch) > kFallenAngle, rolled = fabsf(roll) > kFallenAngle;
  if (!pitched && !rolled) world.posture = Posture::kUpright;
  else if (rolled && (!pitched || fabsf(sinf(roll) * cosf(pitch)) > fabsf(sinf(pitch) * cosf(roll))))
    world.posture = Posture::kFallenSide;
  else world.posture = pitch > 0 ? Posture::kFallenFront : Posture::kFallenBack;
}

Point2 opponent_goal(const WorldModel& world) {
  return landmark_position(world.game.team == 0 ? kYellowGoal : kBlueGoal);
}

Point2 own_goal(const WorldModel& world) {
  return landmark_position(world.game.team == 0 ? kBlueGoal : kYellowGoal);
}

Point2 to_robot_frame(const Pose2& pose, const Point2& p) {
  const float c = cosf(pose.theta), s = sinf(pose.theta), dx = p.x - pose.x, dy = p.y - pose.y;
  return Point2{dx * c + dy * s, -dx * s + dy * c};
}

Point2 to_field_frame(const Pose2& pose, const Point2& p) {
  const float c = cosf(pose.theta), s = sinf(pose.theta);
  return Point2{pose.x + p.x * c - p.y * s, pose.y + p.x * s + p.y * c};
}

}  // namespace world
