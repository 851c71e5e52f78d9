// The team messages (cm5_os/comm, thesis 4.2.2): the packets byte by byte
// as docs/comm.md gives them, every corruption rejected with its reason,
// the serial stream's framing, and real datagrams on loopback between two
// robots' bridges and the game server.
#include <gtest/gtest.h>

#include <cstring>

#include "cm5_os/comm/station.hpp"
#include "host/comm/game_server.hpp"
#include "host/comm/wlan_bridge.hpp"

namespace {

const comm::FieldLimits kLimits{4, 6, 8, 3};

comm::StatusPacket sample_status() {
  comm::StatusPacket s{};
  s.team = 1;
  s.ball_seen = true;
  s.x_mm = -1234;
  s.y_mm = 567;
  s.theta_mrad = -3000;
  s.ball_x_mm = 2000;
  s.ball_y_mm = -100;
  s.ball_age_ds = 7;
  s.role = 2;
  s.behaviour = 3;
  s.motion = 5;
  s.pose_sigma_cm = 12;
  s.phase = 2;
  return s;
}

TEST(CommPacket, StatusBytesAsDocumented) {
  uint8_t b[comm::kMaxPacketBytes];
  const uint8_t n = comm::encode_status({comm::PacketType::kStatus, 3, 200}, sample_status(), b);
  ASSERT_EQ(n, 26);
  const uint8_t head[] = {'F', 'U', 1, 1, 3, 200, 17};
  EXPECT_EQ(0, std::memcmp(b, head, 7));
  EXPECT_EQ(b[7], 0x01 | 0x04) << "team bit and ball-seen bit";
  EXPECT_EQ(b[8], 0x2E);  // -1234 = 0xFB2E, low byte first
  EXPECT_EQ(b[9], 0xFB);
  EXPECT_EQ(b[19], 2);    // role
  EXPECT_EQ(b[20], 3);    // behaviour
  EXPECT_EQ(b[21], 5);    // motion
  EXPECT_EQ(b[23], 2);    // phase
  const uint16_t crc = comm::crc16(b + 2, 22);
  EXPECT_EQ(b[24], crc & 0xFF);
  EXPECT_EQ(b[25], crc >> 8);
  // CRC-16/CCITT-FALSE's check value.
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(comm::crc16(check, 9), 0x29B1);

  comm::Decoded d;
  ASSERT_EQ(comm::decode(b, n, kLimits, d), comm::Reject::kNone);
  EXPECT_EQ(d.header.sender, 3);
  EXPECT_EQ(d.header.sequence, 200);
  EXPECT_EQ(d.status.x_mm, -1234);
  EXPECT_EQ(d.status.theta_mrad, -3000);
  EXPECT_EQ(d.status.ball_y_mm, -100);
  EXPECT_TRUE(d.status.ball_seen);
  EXPECT_FALSE(d.status.fallen);
  EXPECT_EQ(d.status.motion, 5);
}

TEST(CommPacket, EveryBitFlipIsRejected) {
  uint8_t good[comm::kMaxPacketBytes];
  const uint8_t n = comm::encode_status({comm::PacketType::kStatus, 3, 1}, sample_status(), good);
  int rejected = 0;
  for (uint8_t i = 0; i < n; ++i)
    for (int bit = 0; bit < 8; ++bit) {
      uint8_t b[comm::kMaxPacketBytes];
      std::memcpy(b, good, n);
      b[i] ^= uint8_t(1 << bit);
      comm::Decoded d;
      rejected += comm::decode(b, n, kLimits, d) != comm::Reject::kNone;
    }
  EXPECT_EQ(rejected, n * 8);
}

TEST(CommPacket, EachCheckHasItsReason) {
  uint8_t b[comm::kMaxPacketBytes];
  comm::Decoded d;
  const uint8_t n = comm::encode_status({comm::PacketType::kStatus, 3, 1}, sample_status(), b);
  EXPECT_EQ(comm::decode(b, 8, kLimits, d), comm::Reject::kTooShort);
  EXPECT_EQ(comm::decode(b, uint8_t(n - 1), kLimits, d), comm::Reject::kBadLength);

  auto resealed = [&](uint8_t index, uint8_t value, uint8_t* out) {
    std::memcpy(out, b, n);
    out[index] = value;
    const uint16_t crc = comm::crc16(out + 2, uint8_t(n - 4));
    out[n - 2] = uint8_t(crc & 0xFF);
    out[n - 1] = uint8_t(crc >> 8);
  };
  uint8_t c[comm::kMaxPacketBytes];
  resealed(0, 'X', c);
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadMagic);
  resealed(2, 2, c);
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadVersion);
  resealed(3, 9, c);
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kUnknownType);
  resealed(4, 0, c);
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadSender);
  resealed(19, kLimits.roles, c);  // role out of range
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadField);
  resealed(7, 0x81, c);  // an undefined flag
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadField);
  resealed(23, 4, c);  // no such phase
  EXPECT_EQ(comm::decode(c, n, kLimits, d), comm::Reject::kBadField);
  b[10] ^= 1;
  EXPECT_EQ(comm::decode(b, n, kLimits, d), comm::Reject::kBadChecksum);

  comm::ServerPacket s{comm::ServerCommand::kConfigure, comm::kBroadcastTarget, 1, 2, true};
  uint8_t sb[comm::kMaxPacketBytes];
  const uint8_t sn = comm::encode_server({comm::PacketType::kServer, comm::kServerId, 0}, s, sb);
  ASSERT_EQ(sn, 14);
  ASSERT_EQ(comm::decode(sb, sn, kLimits, d), comm::Reject::kNone);
  EXPECT_EQ(d.server.strategy, 2);
  EXPECT_TRUE(d.server.kick_off);
  s.strategy = kLimits.strategies;
  comm::encode_server({comm::PacketType::kServer, comm::kServerId, 0}, s, sb);
  EXPECT_EQ(comm::decode(sb, sn, kLimits, d), comm::Reject::kBadField);
  s.strategy = 0;
  comm::encode_server({comm::PacketType::kServer, 5, 0}, s, sb);
  EXPECT_EQ(comm::decode(sb, sn, kLimits, d), comm::Reject::kBadSender) << "only the server sends server packets";
}

TEST(CommStream, FramesPacketsOutOfNoiseAndLosesOnlyTheDamagedOne) {
  uint8_t p1[comm::kMaxPacketBytes], p2[comm::kMaxPacketBytes], p3[comm::kMaxPacketBytes];
  const uint8_t n1 = comm::encode_status({comm::PacketType::kStatus, 2, 1}, sample_status(), p1);
  const uint8_t n2 = comm::encode_server({comm::PacketType::kServer, comm::kServerId, 2},
                                         {comm::ServerCommand::kGameStart, comm::kBroadcastTarget, 0, 0, false}, p2);
  const uint8_t n3 = comm::encode_status({comm::PacketType::kStatus, 4, 3}, sample_status(), p3);
  std::vector<uint8_t> line = {0x00, 'F', 'F', 'U', 7, 0x55};  // noise, a false start
  line.insert(line.end(), p1, p1 + n1);
  line.insert(line.end(), p2, p2 + 5);   // a server packet cut in its header ...
  line.insert(line.end(), p3, p3 + n3);  // ... by the next packet
  line.insert(line.end(), p1, p1 + 10);  // a status cut past its header ...
  line.insert(line.end(), p2, p2 + n2);  // ... swallows the next packet into a bad frame
  line.insert(line.end(), p3, p3 + n3);
  comm::StreamParser parser;
  comm::stream_reset(parser);
  std::vector<std::vector<uint8_t>> packets;
  for (uint8_t byte : line) {
    const uint8_t n = comm::stream_feed(parser, byte);
    if (n) packets.emplace_back(parser.buffer, parser.buffer + n);
  }
  const std::vector<std::vector<uint8_t>> expected = {
      {p1, p1 + n1}, {p3, p3 + n3}, {p2, p2 + n2}, {p3, p3 + n3}};
  EXPECT_EQ(packets, expected) << "only the two cut packets are lost";
  EXPECT_EQ(parser.bad_checksum, 1);
  EXPECT_GT(parser.dropped, 0);
}

struct Robot {
  world::WorldModel world;
  comm::Station station;
  host::comm::WlanBridge bridge;
  explicit Robot(uint8_t id) {
    world::world_init(world, id, world::Pose2{0.5f * id, -0.2f * id, 0.1f * id});
    comm::station_init(station, id, 500, kLimits);
  }
  // What the bridge received goes down the serial line into the station.
  int listen(int timeout_ms, uint32_t now_ms) {
    std::vector<uint8_t> serial;
    const int datagrams = bridge.to_robot(serial, timeout_ms);
    for (uint8_t byte : serial) comm::station_receive(station, world, byte, now_ms);
    return datagrams;
  }
  void broadcast(uint32_t now_ms, const comm::Decision& decision) {
    uint8_t packet[comm::kMaxPacketBytes];
    const uint8_t n = comm::station_status_due(station, world, decision, now_ms, packet);
    bridge.from_robot(packet, n);  // the USART's bytes
  }
};

TEST(CommUdp, TeamMatesAndTheServerOverLoopback) {
  Robot a(1), b(2);
  host::comm::GameServer server(kLimits);
  a.bridge.set_peers({b.bridge.port(), server.port()});
  b.bridge.set_peers({a.bridge.port(), server.port()});
  server.set_robots({a.bridge.port(), b.bridge.port()});

  // The server configures and starts the game.
  server.send({comm::ServerCommand::kConfigure, comm::kBroadcastTarget, 0, 2, true});
  server.send({comm::ServerCommand::kGameStart, comm::kBroadcastTarget, 0, 0, false});
  EXPECT_EQ(a.listen(1000, 0), 2);
  EXPECT_EQ(b.listen(1000, 0), 2);
  EXPECT_EQ(a.world.game.phase, world::GamePhase::kPlaying);
  EXPECT_EQ(b.world.game.strategy, 2);
  EXPECT_TRUE(b.world.game.kick_off);

  // Robot 1's status every 500 ms: one datagram at 0 and at 500, none at 300.
  a.broadcast(0, {1, 2, 3});
  a.broadcast(300, {1, 2, 3});
  a.broadcast(500, {1, 2, 3});
  EXPECT_EQ(a.bridge.datagrams_sent(), 2);
  EXPECT_EQ(b.listen(1000, 600), 2);
  ASSERT_TRUE(b.world.mates[0].valid);
  EXPECT_EQ(b.world.mates[0].id, 1);
  EXPECT_NEAR(b.world.mates[0].pose.x, 0.5, 0.001);
  EXPECT_NEAR(b.world.mates[0].pose.y, -0.2, 0.001);
  EXPECT_NEAR(b.world.mates[0].pose.theta, 0.1, 0.001);
  EXPECT_EQ(b.world.mates[0].behaviour, 2);
  EXPECT_EQ(b.station.accepted, 4);
  EXPECT_EQ(server.poll(1000), 2);
  const uint16_t robot1 = host::comm::GameServer::robot_key(a.world.game.team, 1);
  ASSERT_EQ(server.robots().count(robot1), 1u);
  EXPECT_EQ(server.robots().at(robot1).x_mm, 500);
  EXPECT_EQ(server.robots().at(robot1).role, 1);

  // A server packet for robot 2 only.
  server.send({comm::ServerCommand::kGameStop, 2, 0, 0, false});
  a.listen(1000, 700);
  b.listen(1000, 700);
  EXPECT_EQ(a.world.game.phase, world::GamePhase::kPlaying);
  EXPECT_EQ(a.station.rejected[uint8_t(comm::Reject::kNotAddressed)], 1);
  EXPECT_EQ(b.world.game.phase, world::GamePhase::kStopped);
}

TEST(CommUdp, BadDatagramsAreCountedAndChangeNothing) {
  Robot b(2);
  host::comm::UdpSocket intruder;
  // A team mate's valid status, then garbage, a forged one with a bad CRC,
  // one from "ourselves", one of the other team.
  uint8_t good[comm::kMaxPacketBytes];
  comm::StatusPacket s = sample_status();
  s.team = 0;
  const uint8_t n = comm::encode_status({comm::PacketType::kStatus, 3, 1}, s, good);
  intruder.send_to(b.bridge.port(), good, n);
  ASSERT_EQ(b.listen(1000, 100), 1);
  ASSERT_TRUE(b.world.mates[0].valid);
  const world::WorldModel before = b.world;

  const uint8_t junk[] = {1, 2, 3, 'F', 'U', 9};
  intruder.send_to(b.bridge.port(), junk, sizeof junk);
  uint8_t forged[comm::kMaxPacketBytes];
  std::memcpy(forged, good, n);
  forged[8] ^= 0x40;  // x moved, CRC not
  intruder.send_to(b.bridge.port(), forged, n);
  uint8_t self[comm::kMaxPacketBytes];
  intruder.send_to(b.bridge.port(), self, comm::encode_status({comm::PacketType::kStatus, 2, 9}, s, self));
  s.team = 1;
  uint8_t other[comm::kMaxPacketBytes];
  intruder.send_to(b.bridge.port(), other, comm::encode_status({comm::PacketType::kStatus, 4, 9}, s, other));
  int datagrams = 0;
  for (int tries = 0; tries < 10 && datagrams < 4; ++tries) datagrams += b.listen(200, 150);
  EXPECT_EQ(datagrams, 4);

  EXPECT_EQ(b.station.rejected[uint8_t(comm::Reject::kBadChecksum)], 1);
  EXPECT_EQ(b.station.rejected[uint8_t(comm::Reject::kFromSelf)], 1);
  EXPECT_EQ(b.station.rejected[uint8_t(comm::Reject::kOtherTeam)], 1);
  EXPECT_EQ(b.station.accepted, 1);
  EXPECT_GT(b.station.parser.dropped, 0) << "the junk was skipped";
  EXPECT_EQ(0, std::memcmp(&before.mates, &b.world.mates, sizeof before.mates));
  EXPECT_EQ(0, std::memcmp(&before.game, &b.world.game, sizeof before.game));
  EXPECT_STREQ(comm::reject_name(b.station.last_reject), "other team");
}

// Both teams number their players from 1: the server keeps player 1 of
// each team apart.
TEST(CommUdp, TheServerTellsTheTeamsPlayersApart) {
  host::comm::GameServer server(kLimits);
  host::comm::UdpSocket robots;
  comm::StatusPacket s = sample_status();
  uint8_t bytes[comm::kMaxPacketBytes];
  for (uint8_t team = 0; team < 2; ++team) {
    s.team = team;
    s.x_mm = static_cast<int16_t>(team == 0 ? -1000 : 1000);
    robots.send_to(server.port(), bytes, comm::encode_status({comm::PacketType::kStatus, 1, team}, s, bytes));
  }
  int kept = 0;
  for (int tries = 0; tries < 10 && kept < 2; ++tries) kept += server.poll(200);
  ASSERT_EQ(kept, 2);
  ASSERT_EQ(server.robots().size(), 2u);
  EXPECT_EQ(server.robots().at(host::comm::GameServer::robot_key(0, 1)).x_mm, -1000);
  EXPECT_EQ(server.robots().at(host::comm::GameServer::robot_key(1, 1)).x_mm, 1000);
}

}  // namespace
