// A static motion on the PC: a text file of cm5_os's keyframe lines
// (cm5_os/csbp/keyframe.hpp: "K <ms> <goal of id 1> ... <goal of id 22>",
// '-' leaves a joint where it is), with '#' comments and blank lines. The
// lines are parsed and printed by cm5_os's own keyframe_parse and
// keyframe_format, so a file and the CM5's serial terminal cannot disagree.
// tools/motion_edit records, plays, edits and exports such files
// (docs/tools.md); the tests include this header.
#pragma once
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cm5_os/csbp/keyframe.hpp"

namespace motion {

constexpr std::size_t kMaxFrames = 255;  // csbp::Clip counts in a byte

struct Frame {
  csbp::Keyframe keyframe;
  std::size_t line;  // 1-based, in the file
};

// The file as its lines (kept verbatim for edits) and the frames among them.
struct File {
  std::vector<std::string> lines;
  std::vector<Frame> frames;
};

// The header a new file starts with.
inline const char* file_header() {
  return "# FUmanoid static motion (tools/motion_edit, docs/tools.md)\n"
         "# K <ms from the previous frame> <goal of id 1> ... <goal of id 22>; '-' keeps the joint\n";
}

// Parses `text`; false with "LINE: reason" in `error`.
inline bool parse(const std::string& text, File& file, std::string& error) {
  File parsed;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    parsed.lines.push_back(line);
    const std::size_t number = parsed.lines.size();
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    Frame frame{};
    frame.line = number;
    const csbp::ParseError e = csbp::keyframe_parse(line.c_str(), frame.keyframe);
    if (e != csbp::ParseError::kNone) {
      error = std::to_string(number) + ": " + csbp::parse_error_name(e);
      return false;
    }
    if (parsed.frames.size() == kMaxFrames) {
      error = std::to_string(number) + ": more than " + std::to_string(kMaxFrames) + " frames";
      return false;
    }
    parsed.frames.push_back(frame);
  }
  file = parsed;
  return true;
}

// Reads and parses `path`; false with "PATH: why" or "PATH:LINE: why".
// A file that does not exist is an empty motion when `missing_is_empty`.
inline bool load(const std::string& path, File& file, std::string& error, bool missing_is_empty = false) {
  struct stat info;
  if (missing_is_empty && stat(path.c_str(), &info) != 0 && errno == ENOENT) {
    file = File{};
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot read it";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (!parse(text.str(), file, error)) {
    error = path + ":" + error;
    return false;
  }
  return true;
}

inline std::string text_of(const File& file) {
  std::string text;
  for (const std::string& line : file.lines) text += line + "\n";
  return text;
}

// Writes the file whole or not at all: a temporary beside it, then renamed.
inline bool save(const std::string& path, const File& file, std::string& error) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text_of(file);
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      error = path + ": cannot write it";
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    error = path + ": cannot replace it";
    return false;
  }
  return true;
}

// The frame as cm5_os's terminal prints it, without the newline.
inline std::string line_of(const csbp::Keyframe& frame) {
  char buffer[csbp::kKeyframeLineBytes];
  csbp::keyframe_format(frame, buffer);
  std::string line = buffer;
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

// Appends a frame at the end (a new file gets the header first).
inline void append(File& file, const csbp::Keyframe& frame) {
  if (file.lines.empty()) {
    std::istringstream header(file_header());
    std::string line;
    while (std::getline(header, line)) file.lines.push_back(line);
  }
  file.lines.push_back(line_of(frame));
  file.frames.push_back(Frame{frame, file.lines.size()});
}

// Removes frame `index` (0-based) and its line; the other lines stay as they were.
inline void erase(File& file, std::size_t index) {
  const std::size_t line = file.frames[index].line;
  file.lines.erase(file.lines.begin() + static_cast<long>(line - 1));
  file.frames.erase(file.frames.begin() + static_cast<long>(index));
  for (Frame& f : file.frames)
    if (f.line > line) --f.line;
}

inline bool is_identifier(const std::string& name) {
  if (name.empty() || (name[0] >= '0' && name[0] <= '9')) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

// The frames as a C++14 initialiser cm5_os compiles (a clip for motions.cpp).
inline std::string c_array(const File& file, const std::string& name, const std::string& source) {
  std::ostringstream out;
  out << "// " << source << ": " << file.frames.size() << " keyframes (tools/motion_edit export).\n"
      << "// Slot i is the goal of id i + 1; 0xFFFF (csbp::kKeepJoint) leaves the joint where it is.\n"
      << "const csbp::Keyframe " << name << "[] MCU_FLASH = {\n";
  for (const Frame& f : file.frames) {
    out << "    {" << f.keyframe.duration_ms << ", {";
    for (uint8_t j = 0; j < csbp::kMotionJoints; ++j) {
      if (j) out << ", ";
      if (f.keyframe.goal[j] == csbp::kKeepJoint) out << "0xFFFF";
      else out << f.keyframe.goal[j];
    }
    out << "}},\n";
  }
  out << "};\n";
  return out.str();
}

// Joint slots that some frame moves (the others are never written).
inline std::vector<uint8_t> used_slots(const File& file) {
  std::vector<uint8_t> slots;
  for (uint8_t j = 0; j < csbp::kMotionJoints; ++j)
    for (const Frame& f : file.frames)
      if (f.keyframe.goal[j] != csbp::kKeepJoint) {
        slots.push_back(j);
        break;
      }
  return slots;
}

}  // namespace motion
