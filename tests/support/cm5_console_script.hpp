// The cm5_os image's user interface, one script for both tiers
// (tests/firmware/cm5_console_test.cpp on the host backend,
// tests/simavr/cm5_console_simavr_test.cpp with the real image): lines
// typed into the CM5's USART1 and their answers, a bad and a corrupt line
// that change nothing, the panel's buttons and LEDs on the board's pins,
// the team station's packets on the same line and its status broadcast.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "cm5_os/comm/packet.hpp"
#include "tests/support/cm5_bus_rig.hpp"

namespace test {

class Cm5Console {
 public:
  explicit Cm5Console(Cm5BusRig& rig) : rig_(rig) {
    release_buttons();
  }

  // The buttons rest high (the pull-ups); the test holds a pin low to press.
  void release_buttons() {
    rig_.cm5->set_input_pin('D', 0, true);
    for (uint8_t bit = 4; bit <= 7; ++bit) rig_.cm5->set_input_pin('E', bit, true);
  }

  void type(const std::string& bytes) {
    for (char c : bytes) ASSERT_TRUE(rig_.cm5->console_type(static_cast<uint8_t>(c)));
  }

  // Types `line` and returns the answer: what the CM5 sent after it up to
  // and with the first "\r\n", within 300 ms ("" if none came).
  std::string command(const std::string& line) {
    seen_ = rig_.cm5->console_output().size();
    type(line);
    for (int step = 0; step < 60; ++step) {
      rig_.run_for(5 * mcu::host::kMs);
      const std::string& out = rig_.cm5->console_output();
      std::size_t end = out.find("\r\n", seen_);
      if (end != std::string::npos) {
        std::string answer = out.substr(seen_, end + 2 - seen_);
        seen_ = end + 2;
        return answer;
      }
    }
    return "";
  }

  // Holds a button for `ms`, then lets it go.
  void press(char port, uint8_t bit, int ms) {
    rig_.cm5->set_input_pin(port, bit, false);
    rig_.run_for(ms * mcu::host::kMs);
    rig_.cm5->set_input_pin(port, bit, true);
  }

  bool led_lit(uint8_t n) const { return !rig_.cm5->pin('C', n); }  // PCn, lit low

  std::string role() {
    std::string s = command("status\r");
    return s.substr(0, s.find(" behaviour"));
  }

 private:
  Cm5BusRig& rig_;
  std::size_t seen_ = 0;
};

// A server packet as the game server sends it (docs/comm.md).
inline std::string server_packet(comm::ServerCommand command, uint8_t sequence, bool corrupt = false) {
  uint8_t out[comm::kMaxPacketBytes];
  comm::ServerPacket p{command, 0xFF, 0, 0, false};
  uint8_t n = comm::encode_server(comm::Header{comm::PacketType::kServer, 0xF0, sequence}, p, out);
  if (corrupt) out[n - 1] ^= 0x5A;  // the CRC's high byte
  return std::string(reinterpret_cast<char*>(out), n);
}

inline void expect_console_script(Cm5BusRig& rig) {
  using mcu::host::kMs;
  Cm5Console console(rig);
  rig.run_for(200 * kMs);  // the scan, the threads' first rounds
  EXPECT_TRUE(console.led_lit(0) || (rig.run_for(500 * kMs), console.led_lit(0))) << "the alive LED blinks";

  // status, then a role by hand; its LEDs (role 1: PC3 lit, PC4 dark).
  std::string status = console.command("status\r");
  EXPECT_EQ(status.rfind("role None behaviour Stand motion Stand pose ", 0), 0u) << status;
  EXPECT_NE(status.find(" ball none\r\n"), std::string::npos) << status;
  EXPECT_EQ(console.command("role attacker\r"), "ok\r\n");
  rig.run_for(120 * kMs);  // the role layer's period is 50 ms
  EXPECT_EQ(console.role(), "role Attacker");
  EXPECT_TRUE(console.led_lit(3));
  EXPECT_FALSE(console.led_lit(4));

  // A bad line and a corrupt one are answered and change nothing.
  EXPECT_EQ(console.command("dance\r"), "error: unknown command (help lists them)\r\n");
  EXPECT_EQ(console.command("role \xff\x01" "defender\r"), "error: bad line (a corrupt byte or too long)\r\n");
  EXPECT_EQ(console.command("role   goalie\r"), "error: no such role (none attacker defender goalkeeper)\r\n");
  rig.run_for(120 * kMs);
  EXPECT_EQ(console.role(), "role Attacker");
  EXPECT_TRUE(console.led_lit(3));

  // The ROLE button (UP, PE4): the next role, defender (PC3 dark, PC4 lit).
  // A 10 ms press is bounce: nothing.
  console.press('E', 4, 10);
  rig.run_for(120 * kMs);
  EXPECT_EQ(console.role(), "role Attacker") << "a 10 ms press is shorter than the debounce";
  console.press('E', 4, 60);
  rig.run_for(120 * kMs);
  EXPECT_EQ(console.role(), "role Defender");
  EXPECT_FALSE(console.led_lit(3));
  EXPECT_TRUE(console.led_lit(4));

  // START (PD0): playing (PC1 lit); the Strategy now arranges the roles:
  // player 1 keeps the goal (role 3: both role LEDs lit).
  EXPECT_FALSE(console.led_lit(1));
  console.press('D', 0, 60);
  rig.run_for(150 * kMs);
  EXPECT_TRUE(console.led_lit(1)) << "playing";
  EXPECT_EQ(console.role(), "role GoalKeeper");
  EXPECT_TRUE(console.led_lit(3) && console.led_lit(4));

  // The station on the same line: a corrupt server packet changes nothing,
  // a good STOP stops the game, then the status broadcast starts.
  EXPECT_EQ(rig.cm5->console_output().find("FU\x01\x01"), std::string::npos) << "no broadcast before the bridge is heard";
  console.type(server_packet(comm::ServerCommand::kGameStop, 1, true));
  rig.run_for(60 * kMs);
  EXPECT_TRUE(console.led_lit(1)) << "a packet with a bad CRC changes nothing";
  console.type(server_packet(comm::ServerCommand::kGameStop, 2));
  rig.run_for(60 * kMs);
  EXPECT_FALSE(console.led_lit(1)) << "the server's stop";
  rig.run_for(600 * kMs);
  const std::string& out = rig.cm5->console_output();
  std::size_t at = out.find("FU\x01\x01");
  ASSERT_NE(at, std::string::npos) << "the status broadcast after a good packet";
  ASSERT_GE(out.size(), at + 26);
  EXPECT_EQ(static_cast<uint8_t>(out[at + 4]), 1) << "our id";
  EXPECT_EQ(static_cast<uint8_t>(out[at + 19]), 3) << "role goal keeper";
  EXPECT_EQ(static_cast<uint8_t>(out[at + 23]), 3) << "phase stopped";
  // And the terminal still answers between broadcasts; stopped, the role
  // holds.
  EXPECT_EQ(console.role(), "role GoalKeeper");
}

}  // namespace test
