// lut_tool: builds vision_fw's 4096-entry colour LUT from labelled example
// images (host/vision/lut_calibration.hpp) and writes it as a 4096-byte
// file for vision_run --lut, and uploads such a file into the module's
// flash over the bus (docs/vision_fw.md, "The LUT upload").
//
//   build/host/lut_tool --out lut.bin [--base default|empty]
//       [--image F.ppm|F.png --mask M.ppm|M.png]... [--colour class:r,g,b[:radius]]...
//       [--min-votes N] [--grow N]
//   build/host/lut_tool upload --port DEV [--id 200] [--baud 1000000] [--timeout MS] FILE
//
// upload: the table must be foldable (both Y of every pair (2k, 2k + 1) one
// class: the module keeps 8 luma levels), else it is refused before a byte
// is sent (exit 2); then its 32 pages, the checksum and lut_status read
// back; prints JSON. No answer, a refused write or a checksum the module's
// flash does not match: exit 1, with what failed.
//
// A mask is an image of the same size whose red channel (a grey PNG: its
// grey) is each pixel's class, vision_fw's object codes (1 orange, 2 yellow,
// 3 blue, 4 green, 5 white, 6 black, 7 cyan, 8 magenta; up to 255), 0 where
// not labelled. --colour picks a colour by hand: every code within radius
// (8-bit YCrCb units, default 16) of it. Prints, as JSON, the codes each
// class got and the share of each mask's labelled pixels the LUT gives
// their label. Bad arguments: exit status 2; unreadable files: 1.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <chrono>

#include "host/vision/image_file.hpp"
#include "host/vision/lut_calibration.hpp"
#include "host/vision/lut_upload.hpp"
#include "tools/bus_tool.hpp"

namespace {

struct Usage {
  std::string error;
};

struct Colour {
  uint8_t rgb[3];
  uint8_t object;
  int radius;
};

struct Options {
  std::string out, base = "default";
  std::vector<std::pair<std::string, std::string>> examples;  // image, mask
  std::vector<Colour> colours;
  unsigned min_votes = 1, grow = 0;
};

int usage(const std::string& error = "") {
  if (!error.empty()) std::fprintf(stderr, "lut_tool: %s\n", error.c_str());
  std::fprintf(stderr,
               "usage: lut_tool --out lut.bin [--base default|empty] [--image F --mask M]...\n"
               "                [--colour class:r,g,b[:radius]]... [--min-votes N] [--grow N]\n"
               "       lut_tool upload --port DEV [--id 200] [--baud 1000000] [--timeout MS] FILE\n");
  return 2;
}

unsigned number(const std::string& option, const std::string& v, unsigned lo, unsigned hi) {
  char* end = nullptr;
  unsigned long n = std::strtoul(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || v[0] == '-' || n < lo || n > hi)
    throw Usage{option + " '" + v + "': a whole number " + std::to_string(lo) + "-" + std::to_string(hi)};
  return static_cast<unsigned>(n);
}

Colour parse_colour(const std::string& v) {
  unsigned object, r, g, b, radius = 16;
  int used = 0;
  int n = std::sscanf(v.c_str(), "%u:%u,%u,%u%n:%u%n", &object, &r, &g, &b, &used, &radius, &used);
  if ((n != 4 && n != 5) || v[used] != '\0' || object < 1 || object > 255 || r > 255 || g > 255 || b > 255 ||
      radius > 255)
    throw Usage{"--colour '" + v + "': class:r,g,b[:radius], class 1-255, 0-255 each, radius 0-255"};
  return Colour{{static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)},
                static_cast<uint8_t>(object), static_cast<int>(radius)};
}

Options parse(int argc, char** argv) {
  Options o;
  std::string pending_image;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") throw Usage{};
    if (i + 1 >= argc) throw Usage{a + " needs a value"};
    std::string v = argv[++i];
    if (a == "--out") o.out = v;
    else if (a == "--base") {
      if (v != "default" && v != "empty") throw Usage{"--base '" + v + "': default or empty"};
      o.base = v;
    } else if (a == "--image") {
      if (!pending_image.empty()) throw Usage{"--image " + pending_image + " has no --mask"};
      pending_image = v;
    } else if (a == "--mask") {
      if (pending_image.empty()) throw Usage{"--mask " + v + " follows no --image"};
      o.examples.emplace_back(pending_image, v);
      pending_image.clear();
    } else if (a == "--colour") o.colours.push_back(parse_colour(v));
    else if (a == "--min-votes") o.min_votes = number(a, v, 1, 1000000);
    else if (a == "--grow") o.grow = number(a, v, 0, 15);
    else throw Usage{"unknown option '" + a + "'"};
  }
  if (!pending_image.empty()) throw Usage{"--image " + pending_image + " has no --mask"};
  if (o.out.empty()) throw Usage{"--out is needed"};
  if (o.examples.empty() && o.colours.empty()) throw Usage{"nothing to learn from: give --image/--mask or --colour"};
  return o;
}

int run(const Options& o) {
  host::vision::LutBuilder builder;
  struct Example {
    std::string image;
    std::vector<uint8_t> stream, classes;
  };
  std::vector<Example> examples;
  for (const auto& [image_path, mask_path] : o.examples) {
    host::vision::RgbImage image = host::vision::read_image(image_path);
    host::vision::RgbImage mask = host::vision::read_image(mask_path);
    builder.add_mask(image, mask, image_path);
    examples.push_back({image_path, host::vision::stream_of_image(host::vision::fit_to_camera(image, image_path)),
                        host::vision::mask_classes(image, mask, image_path)});
  }
  for (const Colour& c : o.colours) builder.add_colour(c.rgb, c.object, c.radius);
  vision_fw::Lut base = o.base == "empty" ? host::vision::empty_lut() : vision_fw::kDefaultLut;
  vision_fw::Lut lut = builder.build(base, o.min_votes, static_cast<int>(o.grow));
  host::vision::write_lut(o.out, lut);
  unsigned codes[256] = {};
  for (uint8_t c : lut.entry) ++codes[c];
  std::printf("{\"out\": \"%s\", \"labelled_pixels\": %llu, \"codes\": {", o.out.c_str(),
              static_cast<unsigned long long>(builder.labelled_pixels()));
  bool first = true;
  for (int c = 0; c < 256; ++c)
    if (codes[c]) std::printf("%s\"%d\": %u", first ? "" : ", ", c, codes[c]), first = false;
  std::printf("}, \"accuracy\": [");
  for (size_t i = 0; i < examples.size(); ++i)
    std::printf("%s{\"image\": \"%s\", \"labelled_right\": %.4f}", i ? ", " : "", examples[i].image.c_str(),
                host::vision::label_accuracy(lut, examples[i].stream, examples[i].classes));
  std::printf("]}\n");
  return 0;
}

}  // namespace

// lut_tool upload ...
int upload(int argc, char** argv) {
  tool::PortOptions port_options;
  port_options.retries = 3;
  long id = 200;
  std::string file;
  auto bad = [](const std::string& e) {
    std::fprintf(stderr, "lut_tool upload: %s\n"
                         "usage: lut_tool upload --port DEV [--id 200] [--baud 1000000] [--timeout MS] FILE\n",
                 e.c_str());
    return tool::kExitUsage;
  };
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--port" || a == "--id" || a == "--baud" || a == "--timeout") {
      if (!v) return bad(a + " needs a value");
      ++i;
      if (a == "--port") port_options.port = v;
      else if (a == "--id" && !tool::number(v, 0, 253, id)) return bad(std::string("--id '") + v + "': 0-253");
      else if (a == "--baud" && !tool::number(v, 1, 3000000, port_options.baud)) return bad(std::string("--baud '") + v + "'");
      else if (a == "--timeout" && !tool::number(v, 1, 10000, port_options.timeout_ms))
        return bad(std::string("--timeout '") + v + "': 1-10000 ms a status byte");
    } else if (!a.empty() && a[0] == '-') {
      return bad("unknown option '" + a + "'");
    } else if (file.empty()) {
      file = a;
    } else {
      return bad("one LUT file, not '" + file + "' and '" + a + "'");
    }
  }
  if (port_options.port.empty()) return bad("no --port given");
  if (file.empty()) return bad("no LUT file given");
  vision_fw::Lut lut;
  try {
    lut = host::vision::read_lut(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lut_tool upload: %s\n", e.what());
    return tool::kExitUsage;
  }
  if (!vision_fw::lut_is_foldable(lut)) {
    std::fprintf(stderr,
                 "lut_tool upload: %s is not foldable: some Y pair (2k, 2k + 1) has two classes, and the module keeps "
                 "8 luma levels (docs/vision_fw.md); nothing sent\n",
                 file.c_str());
    return tool::kExitUsage;
  }
  host::SerialPort port;
  host::PortMaster master(port);
  std::string error;
  if (!tool::open_port(port_options, port, master, error)) {
    std::fprintf(stderr, "lut_tool upload: %s\n", error.c_str());
    return tool::kExitUsage;
  }
  const auto start = std::chrono::steady_clock::now();
  host::vision::LutUploadResult up = host::vision::upload_lut(master, static_cast<uint8_t>(id), host::vision::fold_lut(lut));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!up.error.empty()) {
    std::fprintf(stderr, "lut_tool upload: module %ld: %s (%zu of 2048 entries sent)\n", id, up.error.c_str(), up.entries_sent);
    return tool::kExitDevice;
  }
  std::printf("{\"uploaded\": \"%s\", \"id\": %ld, \"entries\": %zu, \"pages\": %d, \"checksum\": \"0x%04X\", "
              "\"lut_status\": %u, \"ms\": %.1f}\n",
              file.c_str(), id, up.entries_sent, vision_fw::kLutPages, up.checksum, up.status, ms);
  return tool::kExitOk;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "upload") return upload(argc, argv);
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const Usage& u) {
    return usage(u.error);
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lut_tool: %s\n", e.what());
    return 1;
  }
}
