#include "packet.hpp"

namespace comm {

const char* reject_name(Reject reason) {
  switch (reason) {
    case Reject::kNone: return "none";
    case Reject::kTooShort: return "too short";
    case Reject::kBadMagic: return "bad magic";
    case Reject::kBadVersion: return "bad version";
    case Reject::kUnknownType: return "unknown type";
    case Reject::kBadLength: return "bad length";
    case Reject::kBadChecksum: return "bad checksum";
    case Reject::kBadSender: return "bad sender";
    case Reject::kBadField: return "field out of range";
    case Reject::kFromSelf: return "from self";
    case Reject::kOtherTeam: return "other team";
    case Reject::kNotAddressed: return "not addressed to us";
    default: return "?";
  }
}

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection.
uint16_t crc16(const uint8_t* data, uint8_t length) {
  uint16_t crc = 0xFFFF;
  for (uint8_t i = 0; i < length; ++i) {
    crc = static_cast<uint16_t>(crc ^ (data[i] << 8));
    for (uint8_t bit = 0; bit < 8; ++bit)
      crc = static_cast<uint16_t>(crc & 0x8000 ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

namespace {

void put16(uint8_t* p, int16_t v) {
  const uint16_t u = static_cast<uint16_t>(v);
  p[0] = static_cast<uint8_t>(u & 0xFF);
  p[1] = static_cast<uint8_t>(u >> 8);
}

int16_t get16(const uint8_t* p) { return static_cast<int16_t>(p[0] | p[1] << 8); }

uint8_t frame(const Header& header, uint8_t payload_bytes, uint8_t* out) {
  out[0] = kMagic0;
  out[1] = kMagic1;
  out[2] = kVersion;
  out[3] = static_cast<uint8_t>(header.type);
  out[4] = header.sender;
  out[5] = header.sequence;
  out[6] = payload_bytes;
  const uint8_t end = static_cast<uint8_t>(kHeaderBytes + payload_bytes);
  const uint16_t crc = crc16(out + 2, static_cast<uint8_t>(end - 2));
  out[end] = static_cast<uint8_t>(crc & 0xFF);
  out[end + 1] = static_cast<uint8_t>(crc >> 8);
  return static_cast<uint8_t>(end + kCrcBytes);
}

enum StatusFlags : uint8_t { kTeamBit = 1, kFallenBit = 2, kBallSeenBit = 4, kPoseConfidentBit = 8 };
constexpr uint8_t kPhases = 4;  // world::GamePhase
constexpr int16_t kMaxThetaMrad = 3142;

}  // namespace

uint8_t encode_status(const Header& header, const StatusPacket& s, uint8_t* out) {
  uint8_t* p = out + kHeaderBytes;
  p[0] = static_cast<uint8_t>((s.team & 1) | (s.fallen ? kFallenBit : 0) | (s.ball_seen ? kBallSeenBit : 0) |
                              (s.pose_confident ? kPoseConfidentBit : 0));
  put16(p + 1, s.x_mm);
  put16(p + 3, s.y_mm);
  put16(p + 5, s.theta_mrad);
  put16(p + 7, s.ball_x_mm);
  put16(p + 9, s.ball_y_mm);
  p[11] = s.ball_age_ds;
  p[12] = s.role;
  p[13] = s.behaviour;
  p[14] = s.motion;
  p[15] = s.pose_sigma_cm;
  p[16] = s.phase;
  Header h = header;
  h.type = PacketType::kStatus;
  return frame(h, kStatusPayloadBytes, out);
}

uint8_t encode_server(const Header& header, const ServerPacket& s, uint8_t* out) {
  uint8_t* p = out + kHeaderBytes;
  p[0] = static_cast<uint8_t>(s.command);
  p[1] = s.target;
  p[2] = s.team;
  p[3] = s.strategy;
  p[4] = s.kick_off ? 1 : 0;
  Header h = header;
  h.type = PacketType::kServer;
  return frame(h, kServerPayloadBytes, out);
}

Reject decode(const uint8_t* data, uint8_t length, const FieldLimits& limits, Decoded& out) {
  if (length < kHeaderBytes + kCrcBytes) return Reject::kTooShort;
  if (data[0] != kMagic0 || data[1] != kMagic1) return Reject::kBadMagic;
  if (data[2] != kVersion) return Reject::kBadVersion;
  const uint8_t type = data[3], sender = data[4], payload_bytes = data[6];
  uint8_t expected;
  if (type == static_cast<uint8_t>(PacketType::kStatus)) expected = kStatusPayloadBytes;
  else if (type == static_cast<uint8_t>(PacketType::kServer)) expected = kServerPayloadBytes;
  else return Reject::kUnknownType;
  if (payload_bytes != expected || length != kHeaderBytes + payload_bytes + kCrcBytes) return Reject::kBadLength;
  const uint8_t end = static_cast<uint8_t>(kHeaderBytes + payload_bytes);
  const uint16_t crc = static_cast<uint16_t>(data[end] | data[end + 1] << 8);
  if (crc != crc16(data + 2, static_cast<uint8_t>(end - 2))) return Reject::kBadChecksum;
  const uint8_t* p = data + kHeaderBytes;

  if (type == static_cast<uint8_t>(PacketType::kStatus)) {
    if (sender == 0 || sender > kMaxRobotId) return Reject::kBadSender;
    StatusPacket s;
    s.team = p[0] & kTeamBit;
    s.fallen = p[0] & kFallenBit;
    s.ball_seen = p[0] & kBallSeenBit;
    s.pose_confident = p[0] & kPoseConfidentBit;
    s.x_mm = get16(p + 1);
    s.y_mm = get16(p + 3);
    s.theta_mrad = get16(p + 5);
    s.ball_x_mm = get16(p + 7);
    s.ball_y_mm = get16(p + 9);
    s.ball_age_ds = p[11];
    s.role = p[12];
    s.behaviour = p[13];
    s.motion = p[14];
    s.pose_sigma_cm = p[15];
    s.phase = p[16];
    if ((p[0] & 0xF0) || s.theta_mrad > kMaxThetaMrad || s.theta_mrad < -kMaxThetaMrad || s.role >= limits.roles ||
        s.behaviour >= limits.behaviours || s.motion >= limits.motions || s.phase >= kPhases)
      return Reject::kBadField;
    out.status = s;
  } else {
    if (sender != kServerId) return Reject::kBadSender;
    ServerPacket s;
    const uint8_t command = p[0];
    if (command < static_cast<uint8_t>(ServerCommand::kGameStart) || command > static_cast<uint8_t>(ServerCommand::kReady))
      return Reject::kBadField;
    s.command = static_cast<ServerCommand>(command);
    s.target = p[1];
    s.team = p[2];
    s.strategy = p[3];
    s.kick_off = p[4] != 0;
    if ((s.target != kBroadcastTarget && (s.target == 0 || s.target > kMaxRobotId)) || s.team > 1 || p[4] > 1 ||
        s.strategy >= limits.strategies)
      return Reject::kBadField;
    out.server = s;
  }
  out.header.type = static_cast<PacketType>(type);
  out.header.sender = sender;
  out.header.sequence = data[5];
  return Reject::kNone;
}

}  // namespace comm
