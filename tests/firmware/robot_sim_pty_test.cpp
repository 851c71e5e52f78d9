// robot_sim end to end, as a user runs it: the program in a process of its
// own, `--pty`, and a Dynamixel 1.0 client written from the ROBOTIS e-manual
// (tests/support/dxl_e_manual_client.hpp, not mcu/dxl) on the pseudo-terminal
// it prints, on both backends: the host-compiled firmware and the real AVR
// images in simavr. The servos must be found, answer as an AX-12 would, and
// one under torque must reach a goal position written to it.
//
// The programs run as children (tests/support/child_process.hpp).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.hpp"
#include "support/dxl_e_manual_client.hpp"

namespace {

using child::avr_dir;
using child::describe_status;
using emanual::Bytes;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// AX-12 control table addresses (e-manual).
constexpr uint8_t kModelNumber = 0, kTorqueOffMode = 19, kTorqueEnable = 24, kGoalPosition = 30, kPresentPosition = 36;

std::string hex(const Bytes& b) {
  std::string s;
  char t[4];
  for (uint8_t x : b) {
    std::snprintf(t, sizeof t, "%02X ", x);
    s += t;
  }
  return s.empty() ? "(nothing)" : s;
}

// --- the end-to-end test, once per backend ----------------------------------

struct Backend {
  const char* name;
  milliseconds answer_timeout;  // the client's wait for one status packet
};

void PrintTo(const Backend& b, std::ostream* os) { *os << b.name; }

class RobotSimPty : public ::testing::TestWithParam<Backend> {
 protected:
  void TearDown() override {
    if (HasFailure()) {
      std::fprintf(stderr, "--- %s\n--- its stdout:\n%s--- its stderr:\n%s---\n", sim.command_line().c_str(),
                   sim.stdout_text().c_str(), sim.stderr_text().c_str());
    }
  }

  // A transaction with the backend's timeout; the status must be whole, of
  // the right ID, with a good checksum.
  emanual::StatusPacket ask(emanual::Port& port, uint8_t id, uint8_t instruction, const Bytes& parameters) {
    emanual::StatusPacket s =
        emanual::transact(port, emanual::instruction_packet(id, instruction, parameters), GetParam().answer_timeout);
    EXPECT_TRUE(s.complete) << "no whole status from ID " << int(id) << " for instruction " << int(instruction)
                            << "; got " << hex(s.raw);
    if (s.complete) {
      EXPECT_TRUE(s.checksum_ok) << hex(s.raw);
      EXPECT_EQ(s.id, id) << hex(s.raw);
    }
    return s;
  }
  int read_word(emanual::Port& port, uint8_t id, uint8_t address) {
    emanual::StatusPacket s = ask(port, id, emanual::READ_DATA, {address, 2});
    if (!s.complete || s.parameters.size() != 2 || s.error != 0) {
      ADD_FAILURE() << "READ of 2 bytes at " << int(address) << " from ID " << int(id) << ": " << hex(s.raw);
      return -1;
    }
    return s.parameters[0] | s.parameters[1] << 8;
  }

  child::ChildProcess sim;
};

TEST_P(RobotSimPty, AnEManualClientFindsTheServosAndOneUnderTorqueReachesItsGoal) {
  const Backend& backend = GetParam();
  Clock::time_point test_start = Clock::now();
  std::vector<std::string> args = {"--world", "bench", "--device", "servo:1", "--device", "servo:2",
                                   "--backend", backend.name, "--pty", "--duration", "20"};
  if (std::string(backend.name) == "simavr") {
    args.insert(args.end(), {"--avr-dir", avr_dir()});
  }
  std::string error;
  ASSERT_TRUE(sim.start_robot_sim(args, error)) << error;
  std::string path = sim.wait_for_pty(milliseconds(10000), error);
  ASSERT_FALSE(path.empty()) << error;
  ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << "pty line names '" << path << "'";

  emanual::Port port(path);
  ASSERT_TRUE(port.ok()) << "cannot open " << path << ": " << strerror(errno);

  // The servos boot when the run starts; a client waits for the first to
  // answer before it scans (bounded).
  {
    Clock::time_point deadline = Clock::now() + milliseconds(3000);
    bool answered = false;
    while (!answered && Clock::now() < deadline)
      answered = emanual::transact(port, emanual::instruction_packet(1, emanual::PING, {}), backend.answer_timeout, 1)
                     .complete;
    ASSERT_TRUE(answered) << "ID 1 never answered a PING in 3 s";
  }

  // Scan 0-5 with PING: exactly 1 and 2 answer, each with an empty status.
  std::vector<int> found;
  for (int id = 0; id <= 5; ++id) {
    emanual::StatusPacket s =
        emanual::transact(port, emanual::instruction_packet(static_cast<uint8_t>(id), emanual::PING, {}),
                          backend.answer_timeout, 2);
    if (!s.complete) {
      EXPECT_TRUE(s.raw.empty()) << "a partial answer for ID " << id << ": " << hex(s.raw);
      continue;
    }
    // ID, LENGTH 2, ERROR 0, CHECKSUM: FF FF id 02 00 ~(id+2)
    EXPECT_EQ(s.raw, (Bytes{0xFF, 0xFF, static_cast<uint8_t>(id), 0x02, 0x00, static_cast<uint8_t>(~(id + 2) & 0xFF)}))
        << hex(s.raw);
    found.push_back(id);
  }
  EXPECT_EQ(found, (std::vector<int>{1, 2}));

  // READ of the model number, two bytes at 0: 12 = 0x000C for an AX-12.
  // ID 1: FF FF 01 04 00 0C 00 ~(01+04+00+0C+00) = EE; ID 2: ... ED.
  EXPECT_EQ(ask(port, 1, emanual::READ_DATA, {kModelNumber, 2}).raw,
            (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x00, 0x0C, 0x00, 0xEE}));
  EXPECT_EQ(ask(port, 2, emanual::READ_DATA, {kModelNumber, 2}).raw,
            (Bytes{0xFF, 0xFF, 0x02, 0x04, 0x00, 0x0C, 0x00, 0xED}));

  // Torque on, then goal position 200 counts from where it is and moving
  // speed 0 (no limit) in one WRITE at 30: each answered FF FF 01 02 00 FC.
  const Bytes write_ok = {0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC};
  EXPECT_EQ(ask(port, 1, emanual::WRITE_DATA, {kTorqueEnable, 1}).raw, write_ok);
  int start = read_word(port, 1, kPresentPosition);
  ASSERT_GE(start, 0);
  ASSERT_LE(start, 1023);
  int goal = start < 512 ? start + 200 : start - 200;
  EXPECT_EQ(ask(port, 1, emanual::WRITE_DATA,
                {kGoalPosition, static_cast<uint8_t>(goal & 0xFF), static_cast<uint8_t>(goal >> 8), 0, 0})
                .raw,
            write_ok);
  EXPECT_EQ(read_word(port, 1, kGoalPosition), goal);

  // Poll the present position until it is within 5 counts (3 s at most: an
  // AX-12 turns 200 counts, 59 degrees, in about 0.1-0.2 s).
  Clock::time_point moved_at = Clock::now();
  int position = start;
  std::vector<int> trace;
  while (Clock::now() - moved_at < milliseconds(3000)) {
    int p = read_word(port, 1, kPresentPosition);
    if (p >= 0) {
      position = p;
      if (trace.empty() || trace.back() != p) trace.push_back(p);
      if (std::abs(position - goal) <= 5) break;
    }
    std::this_thread::sleep_for(milliseconds(10));
  }
  double took_s = std::chrono::duration<double>(Clock::now() - moved_at).count();
  std::string seen;
  for (std::size_t i = 0; i < trace.size() && i < 40; ++i) seen += std::to_string(trace[i]) + " ";
  EXPECT_LE(std::abs(position - goal), 5) << "from " << start << " to goal " << goal << ": at " << position
                                          << " after " << took_s << " s; positions seen: " << seen;
  std::printf("[ %s ] servo 1: %d -> %d (goal %d) in %.2f s wall\n", backend.name, start, position, goal, took_s);

  // SIGTERM ends the run cleanly: exit code 0 and the closing report line.
  port.close();
  sim.signal(SIGTERM);
  int status = 0;
  bool ended = sim.wait_for_exit(milliseconds(5000), status);
  ASSERT_TRUE(ended) << "robot_sim still runs 5 s after SIGTERM";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << describe_status(status);
  EXPECT_NE(sim.stdout_text().find("simulated in"), std::string::npos) << "no closing report on stdout";
  EXPECT_NE(sim.stdout_text().find(" 0 errors"), std::string::npos) << "bus errors reported";
  EXPECT_LT(Clock::now() - test_start, std::chrono::seconds(15)) << "the run took too long";
}

INSTANTIATE_TEST_SUITE_P(RobotSim, RobotSimPty,
                         ::testing::Values(Backend{"host", milliseconds(50)}, Backend{"simavr", milliseconds(100)}),
                         [](const ::testing::TestParamInfo<Backend>& info) { return std::string(info.param.name); });

// --- the robot on the field, with the pty in the CM5's place -----------------

// The summary's "fell" field, or -1 when the file has none.
int summary_fell(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  std::string text = s.str();
  std::size_t at = text.find("\"fell\": ");
  if (at == std::string::npos) return -1;
  return text.compare(at + 8, 4, "true") == 0 ? 1 : 0;
}

// Runs the 2009 robot for `seconds` of wall time with a client on its bus
// and a push; `torque` says whether the client turns every servo's torque on. The
// client must find all 22 servos and both IO boards. Returns the summary's
// fell (1, 0; -1 when missing).
int robot_on_the_pty(bool torque, double seconds) {
  child::ChildProcess sim;
  std::string error, summary = "/tmp/robot_sim_pty_field_" + std::to_string(getpid()) + ".json";
  // A push from behind at 1.5 s (0.3 N s, as make sim's): braced, the robot takes it.
  if (!sim.start_robot_sim({"--robot", "fumanoid2009", "--pty", "--duration", std::to_string(seconds), "--push",
                            "1.5:0.3,0,0", "--summary", summary},
                           error)) {
    ADD_FAILURE() << error;
    return -1;
  }
  std::string path = sim.wait_for_pty(milliseconds(10000), error);
  if (path.empty()) {
    ADD_FAILURE() << error << "\n" << sim.stderr_text();
    return -1;
  }
  emanual::Port port(path);
  std::vector<int> ids;
  for (int id = 1; id <= 22; ++id) ids.push_back(id);
  ids.push_back(100);
  ids.push_back(101);
  for (int id : ids) {
    // Each device needs a few ms to boot: up to 5 tries 20 ms apart.
    emanual::StatusPacket s = emanual::transact(port, emanual::instruction_packet(id, emanual::PING, {}),
                                                milliseconds(20), 5);
    EXPECT_TRUE(s.complete && s.checksum_ok && s.id == id) << "ID " << id << " did not answer: " << hex(s.raw);
  }
  // Broadcast, never answered: torque on at every servo at once; or off
  // and free-wheeling (servo_fw's torque_off_mode at 19: 1), so the
  // shorted motors' braking does not hold the robot up.
  if (torque)
    port.write(emanual::instruction_packet(emanual::BROADCAST_ID, emanual::WRITE_DATA, {kTorqueEnable, 1}));
  else
    port.write(emanual::instruction_packet(emanual::BROADCAST_ID, emanual::WRITE_DATA, {kTorqueOffMode, 1}));
  // The IMU board (ID 100) reads the trunk upright: pitch at 44, 0.01 deg.
  emanual::StatusPacket pitch =
      emanual::transact(port, emanual::instruction_packet(100, emanual::READ_DATA, {44, 2}), milliseconds(20));
  EXPECT_TRUE(pitch.complete && pitch.parameters.size() == 2) << hex(pitch.raw);
  if (pitch.parameters.size() == 2) {
    int16_t cdeg = static_cast<int16_t>(pitch.parameters[0] | pitch.parameters[1] << 8);
    EXPECT_LT(std::abs(cdeg), 500) << "pitch " << cdeg / 100.0 << " deg at the start";
  }
  int status = 0;
  if (!sim.wait_for_exit(milliseconds(static_cast<long>(seconds * 1000) + 10000), status)) {
    ADD_FAILURE() << "robot_sim did not end after its --duration";
    sim.signal(SIGKILL);
    sim.wait_for_exit(milliseconds(2000), status);
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << describe_status(status) << sim.stderr_text();
  int fell = summary_fell(summary);
  std::remove(summary.c_str());
  return fell;
}

TEST(RobotSimPtyField, AClientOnTheRobotsBusFindsEveryDeviceAndItsTorqueHoldsTheRobotUp) {
  EXPECT_EQ(robot_on_the_pty(true, 3.5), 0) << "with torque on it takes the push";
  EXPECT_EQ(robot_on_the_pty(false, 3.5), 1) << "free-wheeling it falls under it";
}

// --- the command line --------------------------------------------------------

struct Outcome {
  int status = 0;
  std::string out, err;
};

Outcome run_robot_sim(const std::vector<std::string>& args) {
  Outcome run;
  child::ChildProcess sim;
  std::string error;
  if (!sim.start_robot_sim(args, error)) {
    ADD_FAILURE() << error;
    return run;
  }
  if (!sim.wait_for_exit(milliseconds(10000), run.status)) {
    ADD_FAILURE() << sim.command_line() << ": still running after 10 s";
    sim.signal(SIGKILL);
    sim.wait_for_exit(milliseconds(2000), run.status);
  }
  run.out = sim.stdout_text();
  run.err = sim.stderr_text();
  return run;
}

TEST(RobotSimCommandLine, BadCommandLinesExitWith2AndSayWhyOnStderr) {
  const std::vector<std::vector<std::string>> bad = {
      {"--no-such-option"},
      {"--device", "servo:300"},
      {"--device", "servo:-1"},
      {"--device", "servo:1.5"},
      {"--device", "servo:1:ax99"},
      {"--device", "lamp:1"},
      {"--device", "servo:1", "--device", "servo:1"},
      {"--device"},
      // 12345 bps is 2000000/162 to 0.006 %, a Dynamixel rate (register
      // 161): robot_sim takes it. These are not Dynamixel rates:
      {"--baud", "1500000"},
      {"--baud", "3000000"},
      {"--baud", "0"},
      {"--baud", "fast"},
      {"--duration", "-1"},
      {"--duration", "0"},
      {"--duration", "nan"},
      {"--duration", "1e999"},
      {"--duration", "10s"},
      {"--backend", "qemu"},
      {"--world", "moon"},
      {"--seed", "-3"},
  };
  for (const std::vector<std::string>& args : bad) {
    std::string line;
    for (const std::string& a : args) line += a + " ";
    SCOPED_TRACE("robot_sim " + line);
    Outcome run = run_robot_sim(args);
    EXPECT_TRUE(WIFEXITED(run.status)) << describe_status(run.status) << "\n" << run.err;
    if (WIFEXITED(run.status)) {
      EXPECT_EQ(WEXITSTATUS(run.status), 2) << run.err;
    }
    EXPECT_EQ(run.err.rfind("robot_sim: ", 0), 0u) << "stderr: " << run.err;
    EXPECT_NE(run.err.find("usage:"), std::string::npos) << "stderr: " << run.err;
    EXPECT_EQ(run.out, "") << "a bad command line runs nothing";
  }
}

TEST(RobotSimCommandLine, HelpGoesToStdoutWithExitCode0) {
  Outcome run = run_robot_sim({"--help"});
  EXPECT_TRUE(WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0) << describe_status(run.status);
  EXPECT_NE(run.out.find("--pty"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "");
}

}  // namespace
