// The LUT upload on the host build of vision_fw (its backend writes the
// MCU's own copy of the flash block, mcu/host/mcu.hpp): over the virtual bus
// with the master's upload (host/vision/lut_upload.hpp), and lut_tool upload
// as a user runs it, through a pseudo-terminal bridged onto the bus
// (host/bus/pty_bridge.hpp). docs/vision_fw.md, "The LUT upload".
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "host/bus/pty_bridge.hpp"
#include "host/vision/bus_regions.hpp"
#include "host/vision/frame_feed.hpp"
#include "host/vision/frame_regions.hpp"
#include "host/vision/image_file.hpp"
#include "host/vision/lut_upload.hpp"
#include "mcu/host/mcu.hpp"
#include "support/region_keys.hpp"
#include "support/child_process.hpp"
#include "support/vision_module_on_bus.hpp"
#include "support/packets.hpp"
#include "vision_fw/colour_lut.hpp"
#include "vision_fw/control_table.hpp"
#include "vision_fw/lut_checksum.hpp"
#include "vision_fw/lut_upload.hpp"

namespace test {
namespace {

using mcu::host::kMs;
using std::chrono::milliseconds;
namespace reg = vision_fw::reg;

using region_keys::key;
using region_keys::sorted;
using region_keys::keys;

// The built-in table without the field's class: the frame loses its green regions.
vision_fw::Lut no_field() {
  vision_fw::Lut lut = vision_fw::kDefaultLut;
  for (uint8_t& c : lut.entry)
    if (c == vision_fw::kGreen) c = vision_fw::kUnknown;
  return lut;
}

std::string temp_path(const std::string& name) { return std::string(::testing::TempDir()) + "vision_lut_upload_" + name; }

class VisionLutUpload : public VisionModuleOnBus {
 protected:
  void reset() {
    module->power_off();
    module->power_on();
    run_for(5 * kMs);
  }
  std::vector<vision_fw::RegionResult> next_frames_regions() {
    for (int frames = 0; frames < 2; ++frames) {  // the next frame begun after the feed is back, whole
      uint8_t start = read_byte(reg::frame_counter);
      for (int i = 0; i < 100 && read_byte(reg::frame_counter) == start; ++i) run_for(5 * kMs);
    }
    host::vision::BusRegions got = host::vision::read_bus_regions(master, kId);
    EXPECT_EQ(got.result, dxl::Result::kOk);
    EXPECT_FALSE(got.torn);
    return sorted(got.regions);
  }
  std::vector<uint8_t> table(const vision_fw::FlashLut& lut) { return {lut.entry, lut.entry + vision_fw::kFlashLutSize}; }

};

TEST_F(VisionLutUpload, AWholeUploadChangesTheRegionsAndSurvivesAReset) {
  const vision_fw::Lut lut = no_field();
  auto expected = sorted(host::vision::frame_regions(frame, lut, 4));
  auto before = sorted(host::vision::frame_regions(frame, vision_fw::kDefaultLut, 4));
  ASSERT_NE(keys(expected), keys(before)) << "the new table must change the frame's regions";
  EXPECT_EQ(keys(next_frames_regions()), keys(before));
  host::vision::LutUploadResult up = host::vision::upload_lut(master, kId, host::vision::fold_lut(lut));
  ASSERT_TRUE(up.error.empty()) << up.error;
  EXPECT_EQ(up.status, vision_fw::kLutValid);
  EXPECT_EQ(module->flash_block(), table(host::vision::fold_lut(lut)));
  auto regions = next_frames_regions();
  ASSERT_EQ(regions.size(), expected.size());
  for (size_t i = 0; i < regions.size(); ++i) EXPECT_EQ(key(regions[i]), key(expected[i])) << "region " << i;
  run_for(30 * kMs);  // the checksum into EEPROM
  EXPECT_EQ(module->eeprom(vision_fw::kLutChecksumEeprom) | module->eeprom(vision_fw::kLutChecksumEeprom + 1) << 8,
            up.checksum);
  reset();
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutValid);
  EXPECT_EQ(module->flash_block(), table(host::vision::fold_lut(lut))) << "flash is kept across a reset";
  EXPECT_EQ(keys(next_frames_regions()), keys(expected));
}

TEST_F(VisionLutUpload, ACutUploadIsInvalidAfterAResetAndRunsNoFrames) {
  host::vision::LutUploadOptions options;
  options.stop_after = 700;  // inside page 10
  host::vision::LutUploadResult up = host::vision::upload_lut(master, kId, host::vision::fold_lut(no_field()), options);
  ASSERT_TRUE(up.error.empty()) << up.error;
  // And half of the next WRITE, cut on the wire.
  std::vector<uint8_t> write = instruction(kId, dxl::kWrite, {reg::lut_offset, 44, 0, 0, 0, 0});
  write.resize(write.size() / 2);
  exchange(write);
  reset();
  EXPECT_EQ(master.ping(kId), dxl::Result::kOk);
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutInvalid);
  uint8_t counter = read_byte(reg::frame_counter);
  run_for(400 * kMs);
  EXPECT_EQ(read_byte(reg::frame_counter), counter) << "no frames with an invalid LUT";
  // A whole upload makes it valid again.
  up = host::vision::upload_lut(master, kId, vision_fw::kDefaultFlashLut);
  ASSERT_TRUE(up.error.empty()) << up.error;
  EXPECT_EQ(module->flash_block(), table(vision_fw::kDefaultFlashLut));
  run_for(400 * kMs);
  EXPECT_NE(read_byte(reg::frame_counter), counter);
}

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

// lut_tool upload through a pty onto the bus: the bridge's thread runs the
// simulation while the tool runs.
class LutToolUpload : public VisionLutUpload {
 protected:
  ToolRun upload(const std::vector<std::string>& args) {
    host::PtyBridge bridge(scheduler, bus, 1);
    std::string error;
    ToolRun run;
    if (!bridge.open(&error)) {
      ADD_FAILURE() << error;
      return run;
    }
    std::atomic<bool> stop{false};
    host::PtyRunOptions options;
    options.stop = &stop;
    std::thread loop([&] { host::run_pty_bridge(scheduler, bridge, options); });
    std::vector<std::string> all = {"upload", "--port", bridge.path()};
    all.insert(all.end(), args.begin(), args.end());
    child::ChildProcess tool;
    if (tool.start(child::host_dir() + "/lut_tool", all, error)) {
      int status = 0;
      if (!tool.wait_for_exit(milliseconds(60000), status)) {
        ADD_FAILURE() << "lut_tool upload still running after 60 s";
        tool.signal(SIGKILL);
        tool.wait_for_exit(milliseconds(2000), status);
      }
      run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      run.out = tool.stdout_text();
      run.err = tool.stderr_text();
    } else {
      ADD_FAILURE() << error;
    }
    stop = true;
    loop.join();
    return run;
  }
};

TEST_F(LutToolUpload, UploadsAFileAndSaysTheModuleCheckedIt) {
  const std::string file = temp_path("no_field.lut");
  host::vision::write_lut(file, no_field());
  ToolRun run = upload({file});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  char checksum[16];
  std::snprintf(checksum, sizeof checksum, "0x%04X", vision_fw::lut_checksum(host::vision::fold_lut(no_field())));
  EXPECT_NE(run.out.find("\"entries\": 2048"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(checksum), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"lut_status\": 1"), std::string::npos) << run.out;
  EXPECT_EQ(module->flash_block(), table(host::vision::fold_lut(no_field())));
}

TEST_F(LutToolUpload, ATableThatDoesNotFoldIsRefusedBeforeAByteIsSent) {
  vision_fw::Lut split = vision_fw::kDefaultLut;
  split.entry[vision_fw::colour_code(5, 6, 6)] = vision_fw::kCyan;  // Y 5 differs from Y 4
  const std::string file = temp_path("split.lut");
  host::vision::write_lut(file, split);
  ToolRun run = upload({file});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not foldable"), std::string::npos) << run.err;
  EXPECT_EQ(module->flash_block(), table(vision_fw::kDefaultFlashLut));
  EXPECT_EQ(read_byte(reg::lut_status), vision_fw::kLutValid) << "nothing started";
}

TEST_F(LutToolUpload, NoAnswerAndBadArgumentsSaySo) {
  const std::string file = temp_path("default.lut");
  host::vision::write_lut(file, vision_fw::kDefaultLut);
  ToolRun run = upload({"--id", "201", "--timeout", "5", file});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("no answer"), std::string::npos) << run.err;
  EXPECT_EQ(upload({"--id", "300", file}).exit_code, 2);
  EXPECT_EQ(upload({}).exit_code, 2);
  ToolRun missing = upload({temp_path("missing.lut")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(missing.err.empty());
}

}  // namespace
}  // namespace test
