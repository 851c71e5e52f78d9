// A keyframe recorded from a robot posed by hand (thesis 4.2.3's static
// motions; issue 5: "recorded over the serial port from a robot posed by
// hand (torque off, positions read)"): servo_fw instances on the host bus,
// their pots set as a hand would turn the joints, torque off, the present
// positions read over the bus by dxl::Master, the frame made, printed as the
// terminal's line and parsed back, and played.
#include "servo_fixture.hpp"

#include <cstring>
#include <string>

#include "cm5_os/csbp/keyframe.hpp"
#include "servo_fw/control_table.hpp"
#include "support/packets.hpp"

namespace test {
namespace {

namespace reg = servo_fw::reg;

class KeyframeRecord : public ServoOnBus {
 protected:
  // Three servos with ids 1, 2 and 3 (each renamed while the others are off).
  void SetUp() override {
    for (int i = 0; i < 3; ++i) add_servo(512);
    run_for(5 * kMs);
    for (uint8_t id = 3; id >= 2; --id) {
      for (size_t i = 0; i < servos.size(); ++i)
        if (i != id - 1u) servos[i]->power_off();
      master.write_byte(1, reg::id, id);
      run_for(300 * kMs);  // the EEPROM slot written
      for (size_t i = 0; i < servos.size(); ++i)
        if (i != id - 1u) servos[i]->power_on();
      run_for(50 * kMs);
    }
  }
};

TEST_F(KeyframeRecord, PositionsReadOverTheBusBecomeATerminalLineAndPlayBack) {
  // Posed by hand, torque off.
  const uint16_t posed[3] = {300, 700, 515};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(master.write_byte(uint8_t(i + 1), reg::torque_enable, 0), dxl::Result::kOk);
    servos[i]->set_analog(0, posed[i]);
  }
  run_for(5 * kMs);
  uint16_t present[csbp::kMotionJoints];
  int answered = 0;
  for (uint8_t slot = 0; slot < csbp::kMotionJoints; ++slot) {
    uint16_t p = 0;
    const bool ok = master.read_word(uint8_t(slot + 1), reg::present_position, p) == dxl::Result::kOk;
    present[slot] = ok ? p : 0xFFFF;
    answered += ok;
  }
  EXPECT_EQ(answered, 3);
  csbp::Keyframe frame;
  csbp::keyframe_record(frame, 500, present);
  EXPECT_EQ(frame.goal[0], 300);
  EXPECT_EQ(frame.goal[1], 700);
  EXPECT_EQ(frame.goal[2], 515);
  EXPECT_EQ(frame.goal[3], csbp::kKeepJoint) << "no servo 4 on this bus";

  char line[csbp::kKeyframeLineBytes];
  csbp::keyframe_format(frame, line);
  EXPECT_EQ(std::string(line).substr(0, 22), "K 500 300 700 515 - - ");
  csbp::Keyframe parsed;
  ASSERT_EQ(csbp::keyframe_parse(line, parsed), csbp::ParseError::kNone);
  EXPECT_EQ(0, std::memcmp(&parsed, &frame, sizeof frame));

  // Played from the straight stance: halfway after 250 ms, there at 500.
  const csbp::Clip clip{&parsed, 1};
  csbp::Player player;
  uint16_t goals[csbp::kMotionJoints];
  for (uint16_t& g : goals) g = 512;
  csbp::player_start(player, goals);
  ASSERT_TRUE(csbp::player_step(player, clip, 250, goals));
  EXPECT_EQ(goals[0], 406);
  EXPECT_EQ(goals[3], 512);
  EXPECT_FALSE(csbp::player_step(player, clip, 250, goals));
  EXPECT_EQ(goals[1], 700);
}

}  // namespace
}  // namespace test
