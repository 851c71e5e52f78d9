// docs/servo_fw_registers.md is what tools/regmap generates from the table:
// the docs cannot drift from servo_fw/control_table.def.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

#define REGMAP_NO_MAIN
#include "tools/regmap.cpp"

namespace {

// The repository root: the working directory under `make test`, else found
// from the test binary (build*/host-asan/tests/unit_tests).
std::string read_docs(const char* name = "docs/servo_fw_registers.md") {
  std::ifstream in(name);
  if (!in) {
    char exe[4096] = {};
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    std::string root = n > 0 ? std::string(exe, static_cast<size_t>(n)) : "";
    for (int up = 0; up < 4 && !root.empty(); ++up) root = root.substr(0, root.rfind('/'));
    in.open(root + "/" + name);
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Regmap, EveryRegisterHasAMeaning) {
  std::string out, error;
  EXPECT_TRUE(regmap::markdown(out, error)) << error;
}

TEST(Regmap, TheCommittedDocsAreTheGeneratorsOutput) {
  std::string out, error;
  ASSERT_TRUE(regmap::markdown(out, error)) << error;
  EXPECT_EQ(read_docs(), out) << "regenerate: build/host/regmap > docs/servo_fw_registers.md";
}

TEST(Regmap, ListsEveryRegisterOfTheTableWithItsRange) {
  std::string out, error;
  regmap::markdown(out, error);
  EXPECT_NE(out.find("| 30-31 | `goal_position` | 2 | RW | RAM | 512 | 0 | 1023 |"), std::string::npos);
  EXPECT_NE(out.find("| 3 | `id` | 1 | RW | EEPROM | 1 | 0 | 253 |"), std::string::npos);
  EXPECT_NE(out.find("| `model_number` | 12 | 28 | 64 |"), std::string::npos);
  EXPECT_NE(out.find("Reserved (read as 0, writes are range errors): 10, 20-23, 29, 45."), std::string::npos);
  EXPECT_EQ(regmap::kRowCount, servo_fw::ControlTable::kRegisterCount);
}

TEST(Regmap, IoFwEveryRegisterHasAMeaning) {
  std::string out, error;
  EXPECT_TRUE(regmap::io_markdown(out, error)) << error;
}

TEST(Regmap, IoFwTheCommittedDocsAreTheGeneratorsOutput) {
  std::string out, error;
  ASSERT_TRUE(regmap::io_markdown(out, error)) << error;
  EXPECT_EQ(read_docs("docs/io_fw_registers.md"), out)
      << "regenerate: build/host/regmap io_fw > docs/io_fw_registers.md";
}

TEST(Regmap, IoFwListsEveryRegisterOfTheTableWithItsRange) {
  std::string out, error;
  regmap::io_markdown(out, error);
  EXPECT_NE(out.find("| 0-1 | `model_number` | 2 | R | EEPROM | 0x5101 |"), std::string::npos);
  EXPECT_NE(out.find("| 3 | `id` | 1 | RW | EEPROM | 100 | 0 | 253 |"), std::string::npos);
  EXPECT_NE(out.find("| 6 | `channel_mode_0` | 1 | RW | EEPROM | 2 | 0 | 2 |"), std::string::npos);
  EXPECT_NE(out.find("Reserved (read as 0, writes are range errors): 20-23, 27."), std::string::npos);
  EXPECT_EQ(regmap::io::kRowCount, io_fw::ControlTable::kRegisterCount);
}

TEST(Regmap, VisionFwTheCommittedDocsAreTheGeneratorsOutput) {
  std::string out, error;
  ASSERT_TRUE(regmap::vision_markdown(out, error)) << error;
  EXPECT_EQ(read_docs("docs/vision_fw_registers.md"), out)
      << "regenerate: build/host/regmap vision_fw > docs/vision_fw_registers.md";
}

TEST(Regmap, VisionFwListsItsRegistersAndTheWindow) {
  std::string out, error;
  regmap::vision_markdown(out, error);
  EXPECT_NE(out.find("| 0-1 | `model_number` | 2 | R | EEPROM | 0x5102 |"), std::string::npos);
  EXPECT_NE(out.find("| 3 | `id` | 1 | RW | EEPROM | 200 | 0 | 253 |"), std::string::npos);
  EXPECT_NE(out.find("| 17 | `algorithm` | 1 | RW | RAM | 0 | 0 | 0 |"), std::string::npos);
  EXPECT_NE(out.find("| 24-50 | `results` | 27 | R | RAM |"), std::string::npos);
  EXPECT_NE(out.find("Reserved (read as 0, writes are range errors): 6-15."), std::string::npos);
  EXPECT_EQ(regmap::vision::kRowCount, vision_fw::ControlTable::kRegisterCount);
  const devtab::Device* d = devtab::find_device(vision_fw::kModelNumber);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->max_read, vision_fw::kWindowSize);
  EXPECT_NE(devtab::find_register(*d, "result_count"), nullptr);
}

}  // namespace
