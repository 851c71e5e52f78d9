#include "station.hpp"

#include <math.h>

namespace comm {

namespace {

int16_t to_mm(float metres) {
  const float mm = metres * 1000.0f;
  if (mm > 32767.0f) return 32767;
  if (mm < -32767.0f) return -32767;
  return static_cast<int16_t>(mm < 0 ? mm - 0.5f : mm + 0.5f);
}

float from_mm(int16_t mm) { return mm * 0.001f; }

void apply_status(world::WorldModel& world, const Header& header, const StatusPacket& s, uint32_t now_ms) {
  world::TeamMate mate{};
  mate.id = header.sender;
  mate.pose = world::Pose2{from_mm(s.x_mm), from_mm(s.y_mm), s.theta_mrad * 0.001f};
  mate.ball_seen = s.ball_seen;
  mate.ball = world::Point2{from_mm(s.ball_x_mm), from_mm(s.ball_y_mm)};
  mate.role = s.role;
  mate.behaviour = s.behaviour;
  mate.motion = s.motion;
  mate.fallen = s.fallen;
  world::world_on_team_mate(world, mate, now_ms);
}

void apply_server(world::WorldModel& world, const ServerPacket& s) {
  switch (s.command) {
    case ServerCommand::kGameStart: world.game.phase = world::GamePhase::kPlaying; break;
    case ServerCommand::kGameStop: world.game.phase = world::GamePhase::kStopped; break;
    case ServerCommand::kReady: world.game.phase = world::GamePhase::kReady; break;
    case ServerCommand::kConfigure:
      world.game.team = s.team;
      world.game.strategy = s.strategy;
      world.game.kick_off = s.kick_off;
      break;
  }
}

void count_reject(Station& station, Reject reason) {
  uint16_t& count = station.rejected[static_cast<uint8_t>(reason)];
  if (count < 0xFFFF) ++count;
  station.last_reject = reason;
}

}  // namespace

void station_init(Station& station, uint8_t own_id, uint16_t period_ms, const FieldLimits& limits) {
  station = Station{};
  station.own_id = own_id;
  station.period_ms = period_ms;
  station.limits = limits;
  stream_reset(station.parser);
}

Reject station_apply(Station& station, world::WorldModel& world, const uint8_t* packet, uint8_t length, uint32_t now_ms) {
  Decoded decoded;
  Reject reason = decode(packet, length, station.limits, decoded);
  if (reason == Reject::kNone && decoded.header.sender == station.own_id) reason = Reject::kFromSelf;
  // A status from the other team (same field, same channel) is not a mate's.
  if (reason == Reject::kNone && decoded.header.type == PacketType::kStatus && decoded.status.team != world.game.team)
    reason = Reject::kOtherTeam;
  if (reason == Reject::kNone && decoded.header.type == PacketType::kServer && decoded.server.target != kBroadcastTarget &&
      decoded.server.target != station.own_id)
    reason = Reject::kNotAddressed;
  if (reason != Reject::kNone) {
    count_reject(station, reason);
    return reason;
  }
  if (decoded.header.type == PacketType::kStatus) apply_status(world, decoded.header, decoded.status, now_ms);
  else apply_server(world, decoded.server);
  if (station.accepted < 0xFFFF) ++station.accepted;
  return Reject::kNone;
}

void station_receive(Station& station, world::WorldModel& world, uint8_t byte, uint32_t now_ms) {
  const uint8_t bad_before = station.parser.bad_checksum;
  const uint8_t length = stream_feed(station.parser, byte);
  if (station.parser.bad_checksum != bad_before) count_reject(station, Reject::kBadChecksum);
  if (length) station_apply(station, world, station.parser.buffer, length, now_ms);
}

uint8_t station_status(Station& station, const world::WorldModel& world, const Decision& decision, uint32_t now_ms,
                       uint8_t* out) {
  StatusPacket s{};
  const world::PoseEkf& pose = world.pose;
  s.team = world.game.team;
  s.fallen = world.posture != world::Posture::kUpright;
  s.ball_seen = world.ball.known;
  const float sigma = sqrtf(pose.cov[0] + pose.cov[3]);
  s.pose_confident = sigma < 0.5f;
  s.x_mm = to_mm(pose.mean.x);
  s.y_mm = to_mm(pose.mean.y);
  s.theta_mrad = static_cast<int16_t>(pose.mean.theta * 1000.0f);
  if (s.theta_mrad > 3142) s.theta_mrad = 3142;
  if (s.theta_mrad < -3142) s.theta_mrad = -3142;
  s.ball_x_mm = to_mm(world.ball.field.x);
  s.ball_y_mm = to_mm(world.ball.field.y);
  const uint32_t age_ds = (now_ms - world.ball.seen_ms) / 100;
  s.ball_age_ds = static_cast<uint8_t>(!world.ball.known || age_ds > 254 ? 255 : age_ds);
  s.role = decision.role;
  s.behaviour = decision.behaviour;
  s.motion = decision.motion;
  const float sigma_cm = sigma * 100.0f;
  s.pose_sigma_cm = static_cast<uint8_t>(sigma_cm > 255.0f ? 255 : sigma_cm);
  s.phase = static_cast<uint8_t>(world.game.phase);
  const Header header{PacketType::kStatus, station.own_id, station.sequence++};
  return encode_status(header, s, out);
}

uint8_t station_status_due(Station& station, const world::WorldModel& world, const Decision& decision, uint32_t now_ms,
                           uint8_t* out) {
  if (station.sent_once && now_ms - station.last_sent_ms < station.period_ms) return 0;
  station.sent_once = true;
  station.last_sent_ms = now_ms;
  return station_status(station, world, decision, now_ms, out);
}

}  // namespace comm
