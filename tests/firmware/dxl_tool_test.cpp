// The dxl tool as a user runs it: every verb against robot_sim --pty's
// simulated servos (an AX-12 as ID 1 and an RX-64 as ID 2 on the bench),
// and `monitor` on a pseudo-terminal this test writes packets into. Both
// programs run as children (tests/support/child_process.hpp).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "support/child_process.hpp"
#include "tools/device_tables.hpp"

namespace {

using std::chrono::milliseconds;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// `dxl args...`; the exit code, stdout and stderr.
Outcome run_dxl(const std::vector<std::string>& args) {
  Outcome run;
  child::ChildProcess dxl;
  std::string error;
  if (!dxl.start(child::host_dir() + "/dxl", args, error)) {
    ADD_FAILURE() << error;
    return run;
  }
  int status = 0;
  if (!dxl.wait_for_exit(milliseconds(15000), status)) {
    ADD_FAILURE() << dxl.command_line() << ": still running after 15 s";
    dxl.signal(SIGKILL);
    dxl.wait_for_exit(milliseconds(2000), status);
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = dxl.stdout_text();
  run.err = dxl.stderr_text();
  return run;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class DxlTool : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(sim_.start_robot_sim(
        {"--world", "bench", "--device", "servo:1", "--device", "servo:2:rx64", "--pty", "--duration", "300"}, error))
        << error;
    port_ = sim_.wait_for_pty(milliseconds(10000), error);
    ASSERT_FALSE(port_.empty()) << error;
  }
  void TearDown() override {
    if (HasFailure())
      std::fprintf(stderr, "--- %s\n--- its stderr:\n%s---\n", sim_.command_line().c_str(), sim_.stderr_text().c_str());
  }
  // dxl on the simulator's pty.
  Outcome dxl(std::vector<std::string> args, long baud = 1000000) {
    args.insert(args.begin(), {"--port", port_, "--baud", std::to_string(baud)});
    return run_dxl(args);
  }

  child::ChildProcess sim_;
  std::string port_;
};

TEST_F(DxlTool, ScanFindsBothServosByModel) {
  Outcome r = dxl({"scan", "0", "10"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "id 1 model 12 AX-12")) << r.out;
  EXPECT_TRUE(has(r.out, "id 2 model 64 RX-64")) << r.out;
  EXPECT_TRUE(has(r.out, "2 found")) << r.out;
}

TEST_F(DxlTool, PingAnswersAndAMissingIdIsADeviceError) {
  Outcome r = dxl({"ping", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "id 2 ok")) << r.out;
  r = dxl({"ping", "9"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "id 9: no answer")) << r.err;
}

TEST_F(DxlTool, InfoShowsModelFirmwareVersionAndBaud) {
  Outcome r = dxl({"info", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "model 64 (RX-64")) << r.out;
  EXPECT_TRUE(has(r.out, "firmware_version " + std::to_string(servo_fw::kFirmwareVersion))) << r.out;
  EXPECT_TRUE(has(r.out, "baud_rate 1 (1000000 bps)")) << r.out;
}

TEST_F(DxlTool, VersionShowsTheFirmwareVersionAlone) {
  Outcome r = dxl({"version", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "id 1 firmware_version " + std::to_string(servo_fw::kFirmwareVersion) + " (model 12, AX-12"))
      << r.out;
  EXPECT_EQ(dxl({"version", "9"}).exit_code, 1);
}

// present_speed and present_load carry their direction in bit 10 (set = CW):
// read by name they come signed, CW negative, with the unit and the raw value.
TEST_F(DxlTool, SpeedAndLoadReadSignedByTheirDirectionBit) {
  ASSERT_EQ(dxl({"write", "1", "torque_enable", "1"}).exit_code, 0);
  for (long goal : {1000L, 100L}) {
    SCOPED_TRACE("towards " + std::to_string(goal));
    ASSERT_EQ(dxl({"write", "1", "goal_position", std::to_string(goal)}).exit_code, 0);
    const long sign = goal > 512 ? 1 : -1;  // positions count up counter-clockwise
    for (const char* name : {"present_speed", "present_load"}) {
      long value = 0, raw = -1;
      double amount = -1;
      char direction[4] = {};
      Outcome r;
      for (int tries = 0; tries < 10 && value * sign <= 20; ++tries) {
        if (tries) std::this_thread::sleep_for(milliseconds(20));
        r = dxl({"read", "1", name});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const std::string format = std::string("id 1 ") + name + " %ld (%lf %*s %3[CW], raw %ld)";
        ASSERT_EQ(std::sscanf(r.out.c_str(), format.c_str(), &value, &amount, direction, &raw), 4) << r.out;
      }
      EXPECT_GT(value * sign, 20) << r.out;
      EXPECT_STREQ(direction, sign > 0 ? "CCW" : "CW") << r.out;
      EXPECT_EQ(raw, sign > 0 ? value : 1024 - value) << r.out;
      EXPECT_GT(amount, 0) << r.out;
    }
  }
}

TEST_F(DxlTool, WriteAndReadByNameMoveTheServo) {
  ASSERT_EQ(dxl({"write", "1", "torque_enable", "1"}).exit_code, 0);
  Outcome r = dxl({"write", "1", "goal_position", "700"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = dxl({"read", "1", "30", "2"});  // the same register by address
  EXPECT_TRUE(has(r.out, "addr 30: BC 02 (700)")) << r.out;
  // robot_sim --pty runs at the wall clock's pace: the AX-12 needs about
  // 0.3 s for 188 counts unloaded.
  long position = -1;
  for (int tries = 0; tries < 40 && std::labs(position - 700) > 8; ++tries) {
    std::this_thread::sleep_for(milliseconds(100));
    r = dxl({"read", "1", "present_position"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::sscanf(r.out.c_str(), "id 1 present_position %ld", &position);
  }
  EXPECT_NEAR(position, 700, 8) << r.out;
}

TEST_F(DxlTool, AWriteByNameIsCheckedAgainstTheTableAndChangesNothingWhenBad) {
  struct Bad {
    std::vector<std::string> args;
    const char* says;
  } bad[] = {
      {{"write", "1", "goal_position", "2000"}, "goal_position takes 0-1023, not 2000"},
      {{"write", "1", "present_position", "3"}, "present_position is read-only"},
      {{"write", "1", "no_such_register", "3"}, "has no register 'no_such_register'"},
      {{"read", "2", "no_such_register"}, "has no register 'no_such_register'"},
  };
  for (const Bad& b : bad) {
    Outcome r = dxl(b.args);
    EXPECT_EQ(r.exit_code, 2) << b.args[2];
    EXPECT_TRUE(has(r.err, b.says)) << r.err;
  }
  Outcome r = dxl({"read", "1", "goal_position"});
  EXPECT_TRUE(has(r.out, "id 1 goal_position 512")) << r.out;
}

TEST_F(DxlTool, DumpListsEveryRegisterOfTheDevicesTable) {
  Outcome r = dxl({"dump", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const devtab::Device* rx64 = devtab::find_device(64);
  ASSERT_NE(rx64, nullptr);
  for (std::size_t i = 0; i < rx64->count; ++i) EXPECT_TRUE(has(r.out, rx64->rows[i].name)) << rx64->rows[i].name;
  std::size_t lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, rx64->count + 1) << r.out;  // a heading, then one line a register
  EXPECT_TRUE(has(r.out, "id                                2 RW")) << r.out;
}

TEST_F(DxlTool, SetIdMovesTheDeviceAndRefusesATakenOne) {
  Outcome r = dxl({"set-id", "2", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "id 1 is taken")) << r.err;
  r = dxl({"set-id", "2", "7"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "id 2 is now id 7")) << r.out;
  r = dxl({"scan", "0", "10"});
  EXPECT_TRUE(has(r.out, "id 7 model 64")) << r.out;
  EXPECT_FALSE(has(r.out, "id 2 model")) << r.out;
}

TEST_F(DxlTool, SetBaudSwitchesTheDeviceAndThePtyFollowsTheClientsRate) {
  Outcome r = dxl({"set-baud", "2", "500000"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "baud_rate 3")) << r.out;
  EXPECT_EQ(dxl({"ping", "2"}).exit_code, 1);           // no longer at 1 Mbps
  EXPECT_EQ(dxl({"ping", "2"}, 500000).exit_code, 0);   // found at 500 kbps
  EXPECT_EQ(dxl({"ping", "1"}, 500000).exit_code, 1);   // and the other one not
  EXPECT_EQ(dxl({"ping", "1"}).exit_code, 0);
  r = dxl({"set-baud", "1", "1500000"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "not 2000000 / (n + 1)")) << r.err;
  EXPECT_EQ(dxl({"ping", "1"}).exit_code, 0);
}

TEST_F(DxlTool, ResetRestoresTheFactoryDefaults) {
  ASSERT_EQ(dxl({"write", "1", "return_delay_time", "10"}).exit_code, 0);
  EXPECT_TRUE(has(dxl({"read", "1", "return_delay_time"}).out, "return_delay_time 10"));
  Outcome r = dxl({"reset", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(dxl({"read", "1", "return_delay_time"}).out, "return_delay_time 250"));
}

// io_fw's pitch is an int16 in 0.01 deg: on the robot pushed onto its back
// it reads about -90 deg, not 56,500 counts.
TEST(DxlToolOnTheRobot, TheImuBoardsPitchReadsSignedInDegrees) {
  child::ChildProcess sim;
  std::string error;
  ASSERT_TRUE(sim.start_robot_sim({"--robot", "fumanoid2009", "--pty", "--duration", "60", "--push", "0.3:-0.5,0,0"},
                                  error))
      << error;
  const std::string port = sim.wait_for_pty(milliseconds(10000), error);
  ASSERT_FALSE(port.empty()) << error;
  long pitch = 0;
  double degrees = 0;
  Outcome r;
  for (int tries = 0; tries < 50 && pitch > -6000; ++tries) {
    std::this_thread::sleep_for(milliseconds(100));
    // A loaded machine can slip the pty's real time: generous waits, retries.
    r = run_dxl({"--port", port, "--timeout", "60", "--retries", "3", "read", "100", "pitch"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(std::sscanf(r.out.c_str(), "id 100 pitch %ld (%lf deg)", &pitch, &degrees), 2) << r.out;
  }
  EXPECT_LT(pitch, -6000) << r.out;  // fallen backwards
  EXPECT_GT(pitch, -12000) << r.out;
  EXPECT_NEAR(degrees, pitch / 100.0, 0.006) << r.out;
  r = run_dxl({"--port", port, "--timeout", "60", "--retries", "3", "dump", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, " R   -")) << r.out;  // the dump too
  if (HasFailure()) std::fprintf(stderr, "--- robot_sim's stderr:\n%s---\n", sim.stderr_text().c_str());
}

TEST(DxlToolMonitor, DecodesThePacketsItHearsAndNamesTheRest) {
  int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  std::string path = ptsname(master);
  child::ChildProcess dxl;
  std::string error;
  ASSERT_TRUE(dxl.start(child::host_dir() + "/dxl", {"--port", path, "monitor", "2"}, error)) << error;
  std::this_thread::sleep_for(milliseconds(500));  // until the tool has the port open
  const uint8_t bytes[] = {
      0xFF, 0xFF, 0x01, 0x04, 0x02, 0x24, 0x02, 0xD2,  // READ 2 bytes at 36 from ID 1
      0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x02, 0xF8,  // its status: 512
      0x55,                                            // noise
      0xFF, 0xFF, 0xFE, 0x02, 0x01, 0x00,              // a broadcast PING, bad checksum
  };
  ASSERT_EQ(write(master, bytes, sizeof bytes), static_cast<ssize_t>(sizeof bytes));
  int status = 0;
  ASSERT_TRUE(dxl.wait_for_exit(milliseconds(10000), status));
  close(master);
  const std::string& out = dxl.stdout_text();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << child::describe_status(status);
  EXPECT_TRUE(has(out, "-> id=1 READ addr=36 len=2")) << out;
  EXPECT_TRUE(has(out, "<- status id=1 err=0 [00 02]")) << out;
  EXPECT_TRUE(has(out, "?? noise 55")) << out;
  EXPECT_TRUE(has(out, "-> id=254 PING BAD_CHECKSUM chk=0x00 want=0xFE")) << out;
  EXPECT_TRUE(has(out, "3 packets")) << out;
}

TEST(DxlToolCommandLine, BadArgumentsExitWith2AndSayWhy) {
  const std::vector<std::vector<std::string>> bad = {
      {"scan"},  // no --port
      {"--port", "/dev/null"},
      {"--port", "/dev/null", "fly", "1"},
      {"--port", "/dev/null", "read", "1", "0", "65"},
      {"--port", "/dev/null", "read", "254", "present_position"},
      {"--port", "/dev/null", "write", "1", "goal_position"},
      {"--port", "/dev/null", "set-id", "1", "254"},
      {"--port", "/dev/null", "set-baud", "1", "fast"},
      {"--port", "/dev/null", "monitor", "0"},
      {"--port", "/dev/no_such_port", "ping", "1"},
      {"--port", "/dev/null", "--baud", "x", "ping", "1"},
  };
  for (const auto& args : bad) {
    std::string line;
    for (const std::string& a : args) line += a + " ";
    SCOPED_TRACE("dxl " + line);
    Outcome r = run_dxl(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(has(r.err, "dxl: ")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
