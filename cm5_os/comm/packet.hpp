// The team messages of thesis 4.2.2: "in the game mode [the robot]
// broadcasted its status periodically out and could receive status packets
// from other robots. Game start and stop signals together with other
// configuration commands could be sent from an external computer in the
// form of server packets. Status packets contained [...] its position and
// ball position, as well as the decision state, i.e. what is the active
// role, behavior and motion." The thesis gives no byte layout; this is ours
// (docs/comm.md, byte by byte). Every field is little-endian and written
// byte by byte, never as a struct, so the AVR and the host agree.
//
//   0  'F' 1 'U'       magic
//   2  version         kVersion
//   3  type            PacketType
//   4  sender          robot id 1..kMaxRobotId, kServerId for the server
//   5  sequence        the sender's counter, wraps
//   6  length          payload bytes: exactly the type's
//   7.. payload
//   n-2, n-1           CRC-16/CCITT-FALSE of bytes 2 .. n-3, low byte first
#pragma once
#include <stdint.h>

namespace comm {

constexpr uint8_t kMagic0 = 'F', kMagic1 = 'U';
constexpr uint8_t kVersion = 1;
constexpr uint8_t kHeaderBytes = 7, kCrcBytes = 2;
constexpr uint8_t kServerId = 0xF0;
constexpr uint8_t kMaxRobotId = 15;
constexpr uint8_t kBroadcastTarget = 0xFF;

enum class PacketType : uint8_t { kStatus = 1, kServer = 2 };

constexpr uint8_t kStatusPayloadBytes = 17;
constexpr uint8_t kServerPayloadBytes = 5;
constexpr uint8_t kMaxPayloadBytes = kStatusPayloadBytes;
constexpr uint8_t kMaxPacketBytes = kHeaderBytes + kMaxPayloadBytes + kCrcBytes;  // 26

// Why a packet was not applied; each counted by the receiver.
enum class Reject : uint8_t {
  kNone,
  kTooShort,      // fewer bytes than the header and the CRC
  kBadMagic,
  kBadVersion,
  kUnknownType,
  kBadLength,     // length is not the type's, or the bytes do not match it
  kBadChecksum,
  kBadSender,     // not a robot id (status) or not the server (server packet)
  kBadField,      // a value out of its range (docs/comm.md)
  kFromSelf,      // our own broadcast come back
  kOtherTeam,     // a status of the other team's robot (same channel)
  kNotAddressed,  // a server packet for another robot
  kCount,
};
const char* reject_name(Reject reason);

// A robot's status (payload, 17 bytes).
struct StatusPacket {
  uint8_t team;         // 0 or 1
  bool fallen, ball_seen, pose_confident;
  int16_t x_mm, y_mm;   // field frame
  int16_t theta_mrad;   // -3142..3142
  int16_t ball_x_mm, ball_y_mm;
  uint8_t ball_age_ds;  // tenths of a second since the ball was seen, 255: longer
  uint8_t role, behaviour, motion;  // csbp's ids, < csbp's counts
  uint8_t pose_sigma_cm;  // position uncertainty, saturated
  uint8_t phase;        // world::GamePhase the robot is in
};

enum class ServerCommand : uint8_t { kGameStart = 1, kGameStop = 2, kConfigure = 3, kReady = 4 };

// A server packet (payload, 5 bytes).
struct ServerPacket {
  ServerCommand command;
  uint8_t target;    // a robot id, or kBroadcastTarget
  uint8_t team;      // kConfigure: 0 or 1
  uint8_t strategy;  // kConfigure: the arrangement
  bool kick_off;     // kConfigure
};

struct Header {
  PacketType type;
  uint8_t sender, sequence;
};

// The limits of the ids carried (csbp's counts), checked on receipt.
struct FieldLimits {
  uint8_t roles, behaviours, motions, strategies;
};

uint16_t crc16(const uint8_t* data, uint8_t length);

// Writes a packet; returns its length (at most kMaxPacketBytes).
uint8_t encode_status(const Header& header, const StatusPacket& status, uint8_t* out);
uint8_t encode_server(const Header& header, const ServerPacket& server, uint8_t* out);

// Checks a whole packet (header, length, CRC, every field) and decodes it
// into header and the one matching struct. Nothing is written unless the
// result is kNone.
struct Decoded {
  Header header;
  StatusPacket status;
  ServerPacket server;
};
Reject decode(const uint8_t* data, uint8_t length, const FieldLimits& limits, Decoded& out);

}  // namespace comm
