#include "options.hpp"

#include <cerrno>
#include <cstdlib>
#include <set>

namespace host {

const char* usage() {
  return "usage: robot_sim [options]\n"
         "  --world bench|field       servos with inertial loads on a bench (default), or a robot on\n"
         "                            the kid-size field in ODE (--robot gives the world field)\n"
         "  --robot NAME              fumanoid2009 (60 cm, 22 servos) or bioloid2007 (37 cm, 18 AX-12)\n"
         "  --script NAME             the field's master: scripted (default; squat, lean, one leg),\n"
         "                            stand, or limp (torque never on)\n"
         "  --push T:FX,FY,FZ[:robot][:D]\n"
         "                            an impulse (N s) on the trunk at T s, in the world's frame or\n"
         "                            (:robot) x forward, y left of the trunk's heading; in one\n"
         "                            physics step, or spread over D s (a hand's push); repeatable\n"
         "  --controller script|walk|attacker\n"
         "                            the field's master: --script's sequence (default), the\n"
         "                            walking engine (docs/walking.md), or cm5_os's planner playing\n"
         "                            the Attacker on the camera's view (docs/playing.md)\n"
         "  --match keeper|2v2        several robots, each on its own bus with cm5_os's planner:\n"
         "                            keeper: the attacker (from --seed) against a goalkeeper in the\n"
         "                            yellow goal; 2v2: two teams of two, team messages over loopback\n"
         "                            UDP, a game server's start and stop (docs/playing.md)\n"
         "  --match-blind             the robots' cameras do not see each other\n"
         "  --vx V, --vy V            the walk's speed forward and to the left, m/s\n"
         "  --vyaw W                  the walk's turn rate, rad/s (+ counter-clockwise)\n"
         "  --walk-off LIST           controllers off: sync,ankle,step,stance,frontal or all\n"
         "  --walk-set NAME=V,...     the walking engine's parameters (docs/walking.md)\n"
         "  --start X,Y,YAW           the robot's start on the field, m, m, deg (default the centre\n"
         "                            spot facing the yellow goal; with --controller walk 0,0,45;\n"
         "                            with attacker drawn from --seed)\n"
         "  --ball X,Y                the ball's start, m (default 0.5,0; with attacker from --seed)\n"
         "  --lying SIDE              start lying on the back, front, left or right side (at --start)\n"
         "  --device servo:ID[:KIND]  a servo on the bench's bus; KIND ax12 (default), rx28, rx64; repeatable\n"
         "  --backend host|simavr     firmware compiled for the PC, or the real AVR images in simavr\n"
         "  --avr-dir DIR             where the simavr backend finds <fw>.elf (default build/avr)\n"
         "  --duration S              simulated seconds (default 10)\n"
         "  --camera-exposure MS      the camera's exposure, 0 to 50 ms: the motion blur of its view\n"
         "                            (attacker, match; default 0: none; docs/camera.md)\n"
         "  --seed N                  seed of every random model (default 1)\n"
         "  --baud BPS                bus rate: 2000000/(n+1) for a baud register n (default 1000000)\n"
         "  --pty                     no script: a pseudo-terminal acts as a USB2Dynamixel adapter\n"
         "                            (on the bench's bus, or the robot's in the CM5's place);\n"
         "                            prints 'pty: /dev/pts/N' and runs at wall-clock pace\n"
         "  --summary FILE.json       sim_time_s, wall_time_s, real_time_factor, ...\n"
         "  --log FILE.csv            one row per control step\n"
         "  --plot DIR                PNG plots of the log (gnuplot)\n"
         "  --monitor FILE            every packet on the bus, decoded\n"
         "  --scene FILE              every body and the ball at 50 Hz, for robot_view (field)\n"
         "  --help\n";
}

namespace {

bool parse_number(const std::string& text, double low, double high, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end == text.c_str() || *end != '\0' || !(v >= low && v <= high)) return false;
  out = v;
  return true;
}

bool parse_push(const std::string& text, PushSpec& push, std::string& error) {
  // T:FX,FY,FZ[:robot][:D]
  error = "--push '" + text + "': expected T:FX,FY,FZ[:robot][:D] (seconds, then an impulse in N s, in the world's "
          "frame or with :robot x forward and y left of the robot's heading, then optionally its duration, 0 to 10 s: "
          "0, the default, gives it all in one physics step)";
  std::size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  if (!parse_number(text.substr(0, colon), 0, 86400, push.time_s)) return false;
  std::string rest = text.substr(colon + 1);
  std::size_t field = rest.find(':');
  std::string tail = field == std::string::npos ? std::string() : rest.substr(field + 1);
  if (field != std::string::npos) rest = rest.substr(0, field);
  bool framed = false, timed = false;
  while (field != std::string::npos) {  // :robot and :D, in this order, each at most once
    field = tail.find(':');
    const std::string item = tail.substr(0, field);
    tail = field == std::string::npos ? std::string() : tail.substr(field + 1);
    if (item == "robot" && !framed && !timed) {
      push.robot_frame = framed = true;
    } else if (!timed && parse_number(item, 0, 10, push.duration_s)) {
      timed = true;
    } else {
      return false;
    }
  }
  for (int i = 0; i < 3; ++i) {
    std::size_t comma = rest.find(',');
    if ((i < 2) != (comma != std::string::npos)) return false;
    if (!parse_number(rest.substr(0, comma), -1000, 1000, push.impulse[i])) return false;
    rest = comma == std::string::npos ? std::string() : rest.substr(comma + 1);
  }
  error.clear();
  return true;
}

bool parse_device(const std::string& text, DeviceSpec& device, std::string& error) {
  // servo:ID[:KIND]
  std::size_t colon = text.find(':');
  std::string type = text.substr(0, colon);
  if (type != "servo" || colon == std::string::npos) {
    error = "--device '" + text + "': expected servo:ID[:ax12|rx28|rx64]";
    return false;
  }
  std::string rest = text.substr(colon + 1);
  std::size_t colon2 = rest.find(':');
  std::string id_text = rest.substr(0, colon2);
  double id = 0;
  if (!parse_number(id_text, 0, 253, id) || id != static_cast<int>(id)) {
    error = "--device '" + text + "': ID must be a whole number 0-253";
    return false;
  }
  device.id = static_cast<uint8_t>(id);
  if (colon2 != std::string::npos) {
    std::string kind = rest.substr(colon2 + 1);
    if (kind == "ax12") device.kind = ServoKind::kAx12;
    else if (kind == "rx28") device.kind = ServoKind::kRx28;
    else if (kind == "rx64") device.kind = ServoKind::kRx64;
    else {
      error = "--device '" + text + "': unknown servo kind '" + kind + "' (ax12, rx28, rx64)";
      return false;
    }
  }
  return true;
}

}  // namespace

bool parse_options(int argc, const char* const* argv, Options& o, bool& help, std::string& error) {
  help = false;
  bool world_given = false;
  std::set<int> ids;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = arg + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    double n = 0;
    if (arg == "--help" || arg == "-h") {
      help = true;
      return true;
    } else if (arg == "--world") {
      if (!value(v)) return false;
      world_given = true;
      if (v != "bench" && v != "field") {
        error = "--world '" + v + "': bench or field";
        return false;
      }
      o.world = v;
    } else if (arg == "--robot") {
      if (!value(v)) return false;
      if (v != "fumanoid2009" && v != "bioloid2007") {
        error = "--robot '" + v + "': fumanoid2009 or bioloid2007";
        return false;
      }
      o.robot = v;
    } else if (arg == "--script") {
      if (!value(v)) return false;
      if (v != "scripted" && v != "stand" && v != "limp") {
        error = "--script '" + v + "': scripted, stand or limp";
        return false;
      }
      o.script = v;
    } else if (arg == "--push") {
      if (!value(v)) return false;
      PushSpec p;
      if (!parse_push(v, p, error)) return false;
      o.pushes.push_back(p);
    } else if (arg == "--controller") {
      if (!value(v)) return false;
      if (v != "script" && v != "walk" && v != "attacker") {
        error = "--controller '" + v + "': script, walk or attacker";
        return false;
      }
      o.controller = v;
    } else if (arg == "--match") {
      if (!value(v)) return false;
      if (v != "keeper" && v != "2v2") {
        error = "--match '" + v + "': keeper or 2v2";
        return false;
      }
      o.match = v;
    } else if (arg == "--match-blind") {
      o.match_blind = true;
    } else if (arg == "--vx" || arg == "--vy" || arg == "--vyaw") {
      if (!value(v)) return false;
      double limit = arg == "--vyaw" ? 5.0 : 2.0;
      if (!parse_number(v, -limit, limit, n)) {
        error = arg + " '" + v + (arg == "--vyaw" ? "': rad/s, -5 to 5" : "': m/s, -2 to 2");
        return false;
      }
      (arg == "--vx" ? o.vx : arg == "--vy" ? o.vy : o.vyaw) = n;
    } else if (arg == "--start") {
      if (!value(v)) return false;
      std::string rest = v;
      for (int k = 0; k < 3; ++k) {
        std::size_t comma = rest.find(',');
        if ((k < 2) != (comma != std::string::npos) ||
            !parse_number(rest.substr(0, comma), k < 2 ? -20.0 : -360.0, k < 2 ? 20.0 : 360.0, o.start[k])) {
          error = "--start '" + v + "': expected X,Y,YAW (m within 20 of the centre spot, deg)";
          return false;
        }
        rest = comma == std::string::npos ? std::string() : rest.substr(comma + 1);
      }
      o.start_given = true;
    } else if (arg == "--ball") {
      if (!value(v)) return false;
      std::size_t comma = v.find(',');
      if (comma == std::string::npos || !parse_number(v.substr(0, comma), -3.7, 3.7, o.ball[0]) ||
          !parse_number(v.substr(comma + 1), -2.7, 2.7, o.ball[1])) {
        error = "--ball '" + v + "': expected X,Y in m, on the carpet (|X| <= 3.7, |Y| <= 2.7)";
        return false;
      }
      o.ball_given = true;
    } else if (arg == "--lying") {
      if (!value(o.lying)) return false;
      if (o.lying != "back" && o.lying != "front" && o.lying != "left" && o.lying != "right") {
        error = "--lying '" + o.lying + "': back, front, left or right";
        return false;
      }
    } else if (arg == "--walk-off") {
      if (!value(o.walk_off)) return false;
    } else if (arg == "--walk-set") {
      if (!value(o.walk_set)) return false;
    } else if (arg == "--device") {
      if (!value(v)) return false;
      DeviceSpec d;
      if (!parse_device(v, d, error)) return false;
      if (!ids.insert(d.id).second) {
        error = "--device '" + v + "': ID " + std::to_string(d.id) + " is on the bus already";
        return false;
      }
      o.devices.push_back(d);
    } else if (arg == "--backend") {
      if (!value(v)) return false;
      if (v == "host") o.backend = Backend::kHost;
      else if (v == "simavr") o.backend = Backend::kSimavr;
      else {
        error = "--backend '" + v + "': host or simavr";
        return false;
      }
    } else if (arg == "--avr-dir") {
      if (!value(o.avr_dir)) return false;
    } else if (arg == "--duration") {
      if (!value(v)) return false;
      if (!parse_number(v, 0.001, 86400, n)) {
        error = "--duration '" + v + "': seconds, 0.001 to 86400";
        return false;
      }
      o.duration_s = n;
    } else if (arg == "--camera-exposure") {
      if (!value(v)) return false;
      if (!parse_number(v, 0, 50, n)) {
        error = "--camera-exposure '" + v + "': milliseconds, 0 to 50";
        return false;
      }
      o.camera_exposure_ms = n;
      o.camera_exposure_given = true;
    } else if (arg == "--seed") {
      if (!value(v)) return false;
      if (!parse_number(v, 0, 4294967295.0, n) || n != static_cast<double>(static_cast<uint64_t>(n))) {
        error = "--seed '" + v + "': a whole number 0-4294967295";
        return false;
      }
      o.seed = static_cast<uint64_t>(n);
    } else if (arg == "--baud") {
      if (!value(v)) return false;
      if (!parse_number(v, 7843, 2000000, n)) {
        error = "--baud '" + v + "': 7843 to 2000000 bps";
        return false;
      }
      double reg = 2000000.0 / n - 1.0;
      long rounded = static_cast<long>(reg + 0.5);
      if (rounded < 0 || rounded > 254 || std::abs(2000000.0 / (rounded + 1) - n) > n * 0.03) {
        error = "--baud '" + v + "': not a Dynamixel rate (2000000/(n+1) for n = 0..254)";
        return false;
      }
      o.baud_register = static_cast<uint8_t>(rounded);
    } else if (arg == "--pty") {
      o.pty = true;
    } else if (arg == "--summary") {
      if (!value(o.summary_path)) return false;
    } else if (arg == "--log") {
      if (!value(o.log_path)) return false;
    } else if (arg == "--plot") {
      if (!value(o.plot_dir)) return false;
    } else if (arg == "--monitor") {
      if (!value(o.monitor_path)) return false;
    } else if (arg == "--scene") {
      if (!value(o.scene_path)) return false;
    } else {
      error = "unknown option '" + arg + "'";
      return false;
    }
  }
  if (o.camera_exposure_given && o.controller != "attacker" && o.match.empty()) {
    error = "--camera-exposure needs --controller attacker or --match (the robots that have a camera)";
    return false;
  }
  if (o.match_blind && o.match.empty()) {
    error = "--match-blind needs --match";
    return false;
  }
  if (!o.match.empty()) {
    if (o.controller == "script") o.controller = "attacker";  // every robot plays
    if (o.controller != "attacker") {
      error = "--match needs --controller attacker (each robot's brain)";
      return false;
    }
    if (o.pty || !o.lying.empty() || !o.log_path.empty() || !o.monitor_path.empty() || !o.scene_path.empty()) {
      error = "--match has no --pty, --lying, --log, --monitor or --scene (one robot's)";
      return false;
    }
  }
  if (o.controller == "attacker" && o.world == "bench" && !world_given) o.world = "field";  // it plays on the field
  if (!o.robot.empty() && o.world == "bench") {
    if (world_given) {
      error = "--robot needs --world field (the bench has no robot)";
      return false;
    }
    o.world = "field";
  }
  bool walk_given = o.vx != 0 || o.vy != 0 || o.vyaw != 0 || !o.walk_off.empty() || !o.walk_set.empty();
  if ((o.vx != 0 || o.vy != 0 || o.vyaw != 0) && o.controller != "walk") {
    error = "--vx, --vy and --vyaw need --controller walk";
    return false;
  }
  if (walk_given && o.controller != "walk" && o.controller != "attacker") {
    error = "--walk-off and --walk-set need --controller walk or attacker";
    return false;
  }
  if (o.world == "field") {
    if (o.robot.empty()) o.robot = "fumanoid2009";
    if (o.controller == "attacker" && o.robot != "fumanoid2009") {
      error = "--controller attacker needs --robot fumanoid2009 (the walking engine's legs of 7 servos)";
      return false;
    }
    if (o.controller == "walk" && !o.start_given) o.start[2] = 45.0;
    if (!o.devices.empty()) {
      error = "--device is for the bench: on the field the robot brings its own servos";
      return false;
    }
    return true;
  }
  if (o.controller != "script" || o.start_given || o.ball_given) {
    error = "--controller, --start and --ball need a robot (--world field)";
    return false;
  }
  if (!o.pushes.empty() || !o.lying.empty()) {
    error = "--push and --lying need a robot (--world field)";
    return false;
  }
  if (!o.scene_path.empty()) {
    error = "--scene needs a robot (--world field)";
    return false;
  }
  if (o.devices.empty()) {
    DeviceSpec d;  // a bench with nothing on it is no bench: one AX-12 at ID 1
    o.devices.push_back(d);
  }
  return true;
}

}  // namespace host
