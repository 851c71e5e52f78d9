// The static-motion editor as a team runs it: motion_edit against
// robot_sim --pty's simulated servos (IDs 1 and 2 AX-12s, 3 an RX-64 on the
// bench), read back with the dxl tool; its files checked line by line, and
// an export compiled by avr-g++ for the CM5 and by g++ and run. Every
// program runs as a child (tests/support/child_process.hpp).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/child_process.hpp"

namespace {

using std::chrono::milliseconds;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
  double seconds = 0;
};

Outcome run(const std::string& binary, const std::vector<std::string>& args) {
  Outcome r;
  child::ChildProcess p;
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  if (!p.start(binary, args, error)) {
    ADD_FAILURE() << error;
    return r;
  }
  int status = 0;
  if (!p.wait_for_exit(milliseconds(20000), status)) {
    ADD_FAILURE() << p.command_line() << ": still running after 20 s";
    p.signal(SIGKILL);
    p.wait_for_exit(milliseconds(2000), status);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = p.stdout_text();
  r.err = p.stderr_text();
  return r;
}

Outcome motion_edit(const std::vector<std::string>& args) { return run(child::host_dir() + "/motion_edit", args); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// "K ms g1 g2 ..." with '-' for the rest of the 22 joints.
std::string frame_line(int ms, const std::vector<std::string>& goals) {
  std::string line = "K " + std::to_string(ms);
  for (std::size_t j = 0; j < 22; ++j) line += " " + (j < goals.size() ? goals[j] : std::string("-"));
  return line + "\n";
}

// The fields of the file's K lines.
std::vector<std::vector<std::string>> frames_of(const std::string& text) {
  std::vector<std::vector<std::string>> frames;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("K ", 0) != 0) continue;
    std::istringstream fields(line.substr(2));
    std::vector<std::string> f;
    std::string w;
    while (fields >> w) f.push_back(w);
    frames.push_back(f);
  }
  return frames;
}

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/motion_edit_test_XXXXXX";
    path_ = mkdtemp(name) ? name : "";
  }
  ~TempDir() {
    if (!path_.empty()) std::system(("rm -rf '" + path_ + "'").c_str());
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

class MotionEdit : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(sim_.start_robot_sim({"--world", "bench", "--device", "servo:1", "--device", "servo:2", "--device",
                                      "servo:3:rx64", "--pty", "--duration", "300"},
                                     error))
        << error;
    port_ = sim_.wait_for_pty(milliseconds(10000), error);
    ASSERT_FALSE(port_.empty()) << error;
  }
  void TearDown() override {
    if (HasFailure())
      std::fprintf(stderr, "--- %s\n--- its stderr:\n%s---\n", sim_.command_line().c_str(), sim_.stderr_text().c_str());
  }
  // A status may come late while other work loads the machine: 60 ms a byte, not 20.
  Outcome on_bus(std::vector<std::string> args) {
    args.insert(args.begin(), {"--port", port_, "--timeout", "60"});
    return motion_edit(args);
  }
  Outcome dxl(std::vector<std::string> args) {
    args.insert(args.begin(), {"--port", port_, "--timeout", "60"});
    return run(child::host_dir() + "/dxl", args);
  }
  long read_register(int id, const std::string& name) {
    Outcome r = dxl({"read", std::to_string(id), name});
    long value = -1;
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::sscanf(r.out.c_str(), ("id %*d " + name + " %ld").c_str(), &value);
    return value;
  }
  // Present positions of ids 1..n once they stop changing (the wall clock paces the sim).
  std::vector<long> settled_positions(int n) {
    std::vector<long> last(n, -100), now(n, -1);
    for (int tries = 0; tries < 30; ++tries) {
      for (int i = 0; i < n; ++i) now[i] = read_register(i + 1, "present_position");
      bool still = true;
      for (int i = 0; i < n; ++i) still = still && std::labs(now[i] - last[i]) <= 1;
      if (still) break;
      last = now;
      std::this_thread::sleep_for(milliseconds(100));
    }
    return now;
  }

  child::ChildProcess sim_;
  std::string port_;
  TempDir dir_;
};

TEST_F(MotionEdit, LimpThenCaptureRecordsEveryServosPresentPosition) {
  // Posed: 1 and 2 driven away from the centre, then limp.
  ASSERT_EQ(dxl({"write", "254", "torque_enable", "1"}).exit_code, 0);
  ASSERT_EQ(dxl({"write", "1", "goal_position", "700"}).exit_code, 0);
  ASSERT_EQ(dxl({"write", "2", "goal_position", "330"}).exit_code, 0);
  std::this_thread::sleep_for(milliseconds(600));
  Outcome r = on_bus({"limp", "1-3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "ids 1, 2, 3: torque off")) << r.out;
  for (int id = 1; id <= 3; ++id) EXPECT_EQ(read_register(id, "torque_enable"), 0) << "id " << id;
  const std::vector<long> posed = settled_positions(3);
  EXPECT_NEAR(posed[0], 700, 15);
  EXPECT_NEAR(posed[1], 330, 15);

  const std::string file = dir_.file("pose.txt");
  r = on_bus({"capture", file, "--ids", "1-3", "--time", "400"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "frame 1:")) << r.out;
  auto frames = frames_of(read_text(file));
  ASSERT_EQ(frames.size(), 1u) << read_text(file);
  ASSERT_EQ(frames[0].size(), 23u);
  EXPECT_EQ(frames[0][0], "400");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::stol(frames[0][1 + i]), posed[i], 2) << "id " << i + 1;
  for (int j = 3; j < 22; ++j) EXPECT_EQ(frames[0][1 + j], "-") << "slot " << j << " was not captured";

  // A second pose appends a frame; the first stays as it was.
  ASSERT_EQ(dxl({"write", "3", "torque_enable", "1"}).exit_code, 0);
  ASSERT_EQ(dxl({"write", "3", "goal_position", "800"}).exit_code, 0);
  std::this_thread::sleep_for(milliseconds(600));
  ASSERT_EQ(on_bus({"limp", "3"}).exit_code, 0);
  const long third = settled_positions(3)[2];
  EXPECT_NEAR(third, 800, 15);
  r = on_bus({"capture", file, "--ids", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto again = frames_of(read_text(file));
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0], frames[0]);
  EXPECT_EQ(again[1][0], "1000");  // the default time
  EXPECT_EQ(again[1][1], "-");
  EXPECT_NEAR(std::stol(again[1][3]), third, 2);
  r = motion_edit({"show", file});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "2 frames, 1.400 s")) << r.out;
}

TEST_F(MotionEdit, PlayDrivesTheServosThroughTheFramesToTheLastOnesGoals) {
  const std::string file = dir_.file("wave.txt");
  write_text(file, "# a wave\n" + frame_line(400, {"650", "400", "-"}) + "\n" +
                       frame_line(400, {"350", "-", "700"}) + frame_line(400, {"600", "620", "-"}));
  Outcome r = on_bus({"play", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "3 frames played")) << r.out;
  EXPECT_GE(r.seconds, 1.2);  // the frames' time on the wall clock
  for (int id = 1; id <= 3; ++id) EXPECT_EQ(read_register(id, "torque_enable"), 1) << "id " << id;
  // The last goals written (3 keeps the second frame's), and reached.
  EXPECT_EQ(read_register(1, "goal_position"), 600);
  EXPECT_EQ(read_register(2, "goal_position"), 620);
  EXPECT_EQ(read_register(3, "goal_position"), 700);
  const std::vector<long> at = settled_positions(3);
  EXPECT_NEAR(at[0], 600, 15);
  EXPECT_NEAR(at[1], 620, 15);
  EXPECT_NEAR(at[2], 700, 15);

  // Twice the speed: half the time, the same end.
  write_text(file, frame_line(600, {"450", "450", "450"}) + frame_line(600, {"520", "560", "600"}));
  r = on_bus({"play", file, "--speed", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(r.seconds, 0.55);
  EXPECT_LT(r.seconds, 1.2 + 1.5);  // plus at most the second it waits for the servos
  const std::vector<long> end = settled_positions(3);
  EXPECT_NEAR(end[0], 520, 15);
  EXPECT_NEAR(end[1], 560, 15);
  EXPECT_NEAR(end[2], 600, 15);
}

TEST_F(MotionEdit, AServoThatDoesNotAnswerIsNamedAndNothingChanges) {
  const std::string file = dir_.file("motion.txt");
  const std::string before = "# kept as it is\n" + frame_line(300, {"512", "512", "512"});
  write_text(file, before);
  Outcome r = on_bus({"capture", file, "--ids", "1-5"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "ids 4, 5: no answer")) << r.err;
  EXPECT_TRUE(has(r.err, "unchanged")) << r.err;
  EXPECT_EQ(read_text(file), before);

  // A play that needs id 9 moves nobody: torque stays off, goals stay.
  write_text(file, frame_line(300, {"700", "-", "-", "-", "-", "-", "-", "-", "600"}));
  r = on_bus({"play", file});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "id 9: no answer")) << r.err;
  EXPECT_TRUE(has(r.err, "nothing played")) << r.err;
  EXPECT_EQ(read_register(1, "torque_enable"), 0);
  EXPECT_EQ(read_register(1, "goal_position"), 512);

  r = on_bus({"limp", "2,7"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.out, "id 2: torque off")) << r.out;
  EXPECT_TRUE(has(r.err, "id 7: no answer")) << r.err;
  r = on_bus({"limp"});  // every servo of 1-22 that answers: a smaller robot is no error
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "ids 1, 2, 3: torque off")) << r.out;
}

TEST(MotionEditFile, ACorruptFileIsRejectedWithItsLineNumberAndLeftAsItWas) {
  TempDir dir;
  const std::string file = dir.file("bad.txt");
  const std::string good = frame_line(300, {"512"});
  struct Bad {
    std::string line;
    const char* says;
  } bad[] = {
      {frame_line(300, {"1024"}), "a goal above 1023 or a duration of 0"},
      {frame_line(0, {"512"}), "a goal above 1023 or a duration of 0"},
      {frame_line(300, {"51x"}), "not a number"},
      {"K 300 512 512\n", "too few joints"},
      {frame_line(300, {}).substr(0, frame_line(300, {}).size() - 1) + " 5\n", "too many joints"},
      {"stand up\n", "not a keyframe line"},
  };
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.line);
    const std::string text = "# header\n" + good + b.line + good;
    write_text(file, text);
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"show", file},
             {"delete", file, "1"},
             {"export", file, "--c-array", "kBad"},
             {"--port", "/dev/null", "play", file},
             {"--port", "/dev/null", "capture", file}}) {
      Outcome r = motion_edit(args);
      EXPECT_EQ(r.exit_code, 2) << args[0];
      EXPECT_TRUE(has(r.err, file + ":3: " + b.says)) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
    EXPECT_EQ(read_text(file), text);
  }
}

TEST(MotionEditFile, DeleteRemovesOneFrameAndShowListsTheRest) {
  TempDir dir;
  const std::string file = dir.file("m.txt");
  write_text(file, "# three\n" + frame_line(100, {"100"}) + "# the middle one\n" + frame_line(200, {"200"}) +
                       frame_line(300, {"300", "-", "301"}));
  Outcome r = motion_edit({"delete", file, "4"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "has 3 frames, no frame 4")) << r.err;
  r = motion_edit({"delete", file, "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(file), "# three\n" + frame_line(100, {"100"}) + "# the middle one\n" +
                                 frame_line(300, {"300", "-", "301"}));
  r = motion_edit({"show", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "2 frames, 0.400 s")) << r.out;
  EXPECT_TRUE(has(r.out, "frame  line     ms     at    1    3\n")) << r.out;  // the ids some frame moves
  EXPECT_TRUE(has(r.out, "    2     4    300    400  300  301\n")) << r.out;
  EXPECT_TRUE(has(r.out, "    1     2    100    100  100    -\n")) << r.out;
}

TEST(MotionEditFile, AnExportCompilesForTheCm5AndHoldsTheFrames) {
  TempDir dir;
  const std::string file = dir.file("kick.txt");
  write_text(file, frame_line(250, {"600", "-", "420"}) + frame_line(120, {"-", "1023", "0"}));
  const std::string source = dir.file("clip.cpp");
  Outcome r = motion_edit({"export", file, "--c-array", "kMyKick", "--out", source});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string text = read_text(source);
  EXPECT_TRUE(has(text, "const csbp::Keyframe kMyKick[] MCU_FLASH = {")) << text;
  // As cm5_os/csbp/motions.cpp would hold it: a clip of the frames.
  write_text(source, "#include \"cm5_os/csbp/keyframe.hpp\"\n#include \"mcu/hal/system.hpp\"\n" + text +
                         "csbp::Clip my_kick() { return csbp::Clip{kMyKick, sizeof kMyKick / sizeof kMyKick[0]}; }\n");
  r = run("/bin/sh", {"-c", "avr-g++ -std=gnu++14 -Os -mmcu=atmega128 -fno-exceptions -fno-rtti -Wall -Wextra -Werror "
                            "-I. -Imcu/avr -c " + source + " -o " + dir.file("clip.o")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // On the host, the values themselves.
  write_text(dir.file("main.cpp"), "#include <cstdio>\n#include \"" + source +
                                       "\"\nint main() {\n  for (const csbp::Keyframe& k : kMyKick) {\n"
                                       "    std::printf(\"%u\", k.duration_ms);\n"
                                       "    for (uint16_t g : k.goal) std::printf(\" %u\", g);\n"
                                       "    std::printf(\"\\n\");\n  }\n}\n");
  r = run("/bin/sh", {"-c", "g++ -std=c++14 -I. -Imcu/host " + dir.file("main.cpp") + " -o " + dir.file("main") +
                                " && " + dir.file("main")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string keep;
  for (int j = 3; j < 22; ++j) keep += " 65535";
  EXPECT_EQ(r.out, "250 600 65535 420" + keep + "\n120 65535 1023 0" + keep + "\n");
}

TEST(MotionEditCommandLine, BadArgumentsExitWith2AndSayWhy) {
  const std::vector<std::vector<std::string>> bad = {
      {},
      {"fly"},
      {"capture", "x.txt"},  // no --port
      {"--port", "/dev/null", "capture"},
      {"--port", "/dev/null", "capture", "x.txt", "--ids", "0-3"},
      {"--port", "/dev/null", "capture", "x.txt", "--ids", "23"},
      {"--port", "/dev/null", "capture", "x.txt", "--ids", "5-2"},
      {"--port", "/dev/null", "capture", "x.txt", "--time", "0"},
      {"--port", "/dev/null", "play", "x.txt", "--speed", "fast"},
      {"--port", "/dev/null", "limp", "1-x"},
      {"delete", "x.txt", "0"},
      {"export", "x.txt"},
      {"export", "x.txt", "--c-array", "2bad"},
      {"show", "/no/such/file.txt"},
      {"show", "x.txt", "--ids", "1-3"},  // an option of another verb
      {"--port", "/dev/null", "play", "x.txt", "--time", "100"},
      {"--port", "/dev/no_such_port", "limp"},
  };
  for (const auto& args : bad) {
    std::string line;
    for (const std::string& a : args) line += a + " ";
    SCOPED_TRACE("motion_edit " + line);
    Outcome r = motion_edit(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(has(r.err, "motion_edit: ")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
