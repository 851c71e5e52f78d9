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
  EXPECT_NE(out.find("| 17 | `algorithm` | 1 | RW | EEPROM | 0 | 0 | 1 |"), std::string::npos);
  EXPECT_NE(out.find("| 36-67 | `results` | 32 | R | RAM |"), std::string::npos);
  EXPECT_NE(out.find("Reserved (read as 0, writes are range errors): 6-15."), std::string::npos);
  EXPECT_EQ(regmap::vision::kRowCount, vision_fw::ControlTable::kRegisterCount);
  const devtab::Device* d = devtab::find_device(vision_fw::kModelNumber);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->max_read, vision_fw::kWindowSize);
  EXPECT_NE(devtab::find_register(*d, "result_count"), nullptr);
}

}  // namespace

namespace display {

// The register map's meanings of a device's own table.
const std::map<std::string, std::string>& meanings_of(const devtab::Device& d) {
  if (d.model == io_fw::kModelNumber) return regmap::io_meanings();
  if (d.model == vision_fw::kModelNumber) return regmap::vision_meanings();
  return regmap::meanings();
}

// The tools' display formats (devtab::Format) name registers of the device's
// table and say what the register map's meaning says.
TEST(DeviceTables, EveryDisplayFormatIsARegisterAndAgreesWithItsMeaning) {
  for (const devtab::Device& d : devtab::kDevices) {
    const auto& meanings = meanings_of(d);
    for (size_t i = 0; i < d.format_count; ++i) {
      const devtab::Format& f = d.formats[i];
      SCOPED_TRACE(std::string(d.name) + " " + f.name);
      const devtab::Row* r = devtab::find_register(d, f.name);
      ASSERT_NE(r, nullptr);
      const std::string& meaning = meanings.at(f.name);
      if (f.kind == devtab::Kind::kInt16) {
        EXPECT_EQ(r->size, 2u);
        EXPECT_NE(meaning.find("int16"), std::string::npos) << meaning;
      }
      if (f.kind == devtab::Kind::kDirectionBit) {
        EXPECT_EQ(r->size, 2u);
        EXPECT_NE(meaning.find("bit 10 = CW"), std::string::npos) << meaning;
      }
      EXPECT_GT(f.scale, 0);
    }
  }
  // Every int16 of the map has its format: none is shown unsigned.
  for (const devtab::Device& d : devtab::kDevices) {
    const auto& meanings = meanings_of(d);
    for (const auto& m : meanings) {
      if (m.second.find("int16") == std::string::npos && m.second.find("bit 10 = CW") == std::string::npos) continue;
      if (m.first == "moving_speed") continue;  // joint mode: a plain speed limit; bit 10 only in wheel mode
      const devtab::Format* f = devtab::find_format(d, m.first.c_str());
      EXPECT_TRUE(f && f->kind != devtab::Kind::kUnsigned) << d.name << " " << m.first;
    }
  }
}

TEST(DeviceTables, ValuesReadSignedAndInTheirUnits) {
  const devtab::Device& io = *devtab::find_device(io_fw::kModelNumber);
  const devtab::Device& ax12 = *devtab::find_device(12);
  struct Case {
    const devtab::Device& device;
    const char* name;
    uint8_t low, high;
    long value;
    const char* text;
  } cases[] = {
      {io, "pitch", 0xB8, 0xDC, -9032, "-90.32 deg"},  // 0xDCB8, a robot on its back
      {io, "roll", 0xF1, 0x09, 2545, "25.45 deg"},
      {io, "pitch_rate", 0xF6, 0xFF, -10, "-1.0 deg/s"},
      {io, "accel_x", 0x66, 0x02, 614, ""},
      {ax12, "present_load", 0xFE, 0x07, -1022, "99.9 % CW, raw 2046"},
      {ax12, "present_load", 0x2C, 0x01, 300, "29.3 % CCW, raw 300"},
      {ax12, "present_speed", 0x98, 0x04, -152, "16.9 rpm CW, raw 1176"},
      {ax12, "present_voltage", 120, 0, 120, "12.0 V"},
      {ax12, "goal_position", 0x00, 0x02, 512, "150.1 deg"},
      {ax12, "return_delay_time", 250, 0, 250, "500 us"},
      {ax12, "model_number", 12, 0, 12, ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const devtab::Row* r = devtab::find_register(c.device, c.name);
    ASSERT_NE(r, nullptr);
    const uint8_t bytes[2] = {c.low, c.high};
    EXPECT_EQ(devtab::value_of(c.device, *r, bytes), c.value);
    EXPECT_EQ(devtab::unit_text(c.device, *r, bytes), c.text);
  }
}

}  // namespace display
