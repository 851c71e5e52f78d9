#include "match_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "host/sim/field_picture.hpp"
#include "host/sim/goal_detector.hpp"
#include "host/sim/match_radio.hpp"
#include "host/sim/play_start.hpp"
#include "host/sim/player_motion.hpp"
#include "host/sim/report.hpp"
#include "host/sim/robot_rig.hpp"
#include "host/sim/robot_script.hpp"
#include "host/sim/turns.hpp"
#include "host/sim/walk_motion.hpp"
#include "vision_fw/colour_lut.hpp"

namespace host {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

// Who plays: a name, the team and player number, where it starts, its
// colour in the field picture.
struct Lineup {
  std::string name;
  uint8_t team, player;
  double start[3];  // m, m, deg
  const char* colour;
};

// The keeper stands on its goal line's middle, 0.25 m into the field
// (role_layer.cpp's goal_keeper spot), facing the field.
std::vector<Lineup> lineup_of(const Options& o) {
  const PlayStart drawn = play_start(o.seed);
  Lineup attacker{"attacker", 0, 3, {drawn.robot[0], drawn.robot[1], drawn.robot[2]}, "#00b0d0"};
  if (o.start_given)
    for (int i = 0; i < 3; ++i) attacker.start[i] = o.start[i];
  if (o.match == "keeper") return {attacker, {"keeper", 1, 1, {2.75, 0.0, 180.0}, "#d000c0"}};
  if (o.match != "2v2") return {};
  // Two teams in their colours (the team markers of thesis table 10.2):
  // each a keeper on its goal line and a field player 1.2 m from the
  // centre line, on either side of the ball as the seed draws it.
  const double y = 0.4 + 0.3 * drawn.ball[1];
  return {{"cyan1", 0, 1, {-2.75, 0.0, 0.0}, "#00b0d0"},
          {"cyan3", 0, 3, {-1.2, -y, 0.0}, "#0070a0"},
          {"magenta1", 1, 1, {2.75, 0.0, 180.0}, "#d000c0"},
          {"magenta3", 1, 3, {1.2, y, 180.0}, "#900090"}};
}

// One robot's run: its master, script and brain, and what is measured.
struct Member {
  Member(Scheduler& scheduler, BusMaster& port, const world::RobotModel& model, PlayerMotion& motion)
      : master(port), script(scheduler, master, model, motion) {}
  Master master;
  RobotScript script;
  std::unique_ptr<PlayerMotion> player;
  MatchRobotResult r;
  std::vector<PathPoint> path;
  double walked_from[2] = {0, 0};
  bool down = false, touching = false, diving = false;
  double stop_pose[2] = {0, 0};
  bool stop_pose_taken = false;
  uint32_t periods = 0, in_goal_area = 0, side_periods = 0, on_ball_side = 0;
};

double own_goal_x(const world::FieldGeometry& g, uint8_t team) { return team == 0 ? -g.length / 2 : g.length / 2; }

// A period's figures of member m (called after its packets).
void measure(Member& m, world::Robot& robot, world::Field& field, double t) {
  const world::FieldGeometry& g = field.geometry();
  const world::Pose trunk = robot.trunk_pose();
  double ball[3];
  field.ball_position(ball);
  const long period = std::lround(t / RobotScript::kPeriodS);
  if (period % 50 == 0) {
    m.r.distance_walked_m += std::hypot(trunk.position[0] - m.walked_from[0], trunk.position[1] - m.walked_from[1]);
    m.walked_from[0] = trunk.position[0], m.walked_from[1] = trunk.position[1];
  }
  if (period % 10 == 0) {
    const ::world::Pose2& e = m.player->world_model().pose.mean;
    m.path.push_back({t, trunk.position[0], trunk.position[1], e.x, e.y, ball[0], ball[1]});
  }
  const double tilt = robot.trunk_tilt_from_vertical() * kDeg;
  if (!m.down && tilt > 45.0) {
    m.down = true;
    ++m.r.falls;
  } else if (m.down && tilt < 20.0) {
    m.down = false;
  }
  const double goal_x = own_goal_x(g, m.r.team);
  // The ball's distance from the nearer foot (what kicks and blocks it) or the trunk.
  double to_ball = std::hypot(ball[0] - trunk.position[0], ball[1] - trunk.position[1]) - (kTouchM - kFootTouchM);
  for (const world::FootSpec& f : robot.model().feet) {
    const world::Pose p = robot.body_pose(static_cast<std::size_t>(f.body));
    to_ball = std::min(to_ball, std::hypot(ball[0] - p.position[0], ball[1] - p.position[1]));
  }
  to_ball += kTouchM - kFootTouchM;  // against kTouchM: the trunk's reach
  if (!m.touching && to_ball < kTouchM) {  // the foot within kFootTouchM, or the trunk within kTouchM
    ++m.r.ball_touches;
    if (std::fabs(ball[0] - goal_x) < kSaveZoneM) ++m.r.saves;
    m.touching = true;
  } else if (m.touching && to_ball > kTouchM + 0.05) {  // a little hysteresis
    m.touching = false;
  }
  ++m.periods;
  const double slack = 0.3;
  if (std::fabs(trunk.position[0] - goal_x) < g.goal_area_depth + slack &&
      std::fabs(trunk.position[1]) < g.goal_area_width / 2 + slack)
    ++m.in_goal_area;
  m.r.max_goal_distance_m = std::max(m.r.max_goal_distance_m, std::hypot(trunk.position[0] - goal_x, trunk.position[1]));
  if (ball[0] * goal_x > 0 && std::fabs(ball[1]) > 0.3) {
    ++m.side_periods;
    if (trunk.position[1] * ball[1] > 0) ++m.on_ball_side;
  }
  const uint8_t motion = static_cast<uint8_t>(csbp::motion_status(m.player->planner().motion).scenario);
  const bool diving = motion == csbp::kMotionDiveLeft || motion == csbp::kMotionDiveRight;
  if (diving && !m.diving) ++m.r.dives;
  m.diving = diving;
  const uint8_t role = static_cast<uint8_t>(csbp::role_status(m.player->planner().role).scenario);
  if (m.r.roles.empty() || m.r.roles.back() != role) m.r.roles.push_back(role);
}

}  // namespace

int run_match(const Options& options, MatchResult* result) {
  Options o = options;
  const std::vector<Lineup> lineup = lineup_of(o);
  if (lineup.size() < 2) {
    std::fprintf(stderr, "robot_sim: no match '%s' (keeper or 2v2)\n", o.match.c_str());
    return 1;
  }
  if (!o.ball_given) {
    const PlayStart drawn = play_start(o.seed);
    o.ball[0] = drawn.ball[0], o.ball[1] = drawn.ball[1];
    if (o.match == "2v2") o.ball[0] = 0, o.ball[1] = 0.2 * drawn.ball[1];  // the kick-off near the centre spot
  }
  std::vector<world::StartPose> starts;
  for (const Lineup& l : lineup) starts.push_back({l.start[0], l.start[1], l.start[2] / kDeg});
  std::unique_ptr<RobotRig> rig;
  try {
    rig = std::make_unique<RobotRig>(o, starts);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
  world::RobotWorld& world = rig->world();
  world::Field& field = world.field();
  field.place_ball(o.ball[0], o.ball[1]);
  world.start();

  walk::WalkParameters<double> parameters;
  std::string error;
  if (!walk_parameters(o.walk_off, o.walk_set, parameters, error)) {
    std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
    return 1;
  }
  std::vector<std::unique_ptr<Member>> members;
  for (std::size_t k = 0; k < lineup.size(); ++k) {
    const Lineup& l = lineup[k];
    PlayerSettings settings;
    settings.seed = o.seed + 1000 * k;  // robot 0's camera noise is the lone attacker's
    settings.camera_exposure_s = o.camera_exposure_ms / 1000.0;
    settings.start_x = l.start[0];
    settings.start_y = l.start[1];
    settings.start_yaw = l.start[2] / kDeg;
    settings.team = l.team;
    settings.player = l.player;
    settings.playing = o.match != "2v2";  // 2v2: until the game server's start
    std::unique_ptr<PlayerMotion> player;
    try {
      player = std::make_unique<PlayerMotion>(rig->robot(k), field, parameters, settings);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "robot_sim: %s\n", e.what());
      return 1;
    }
    RobotRig* robots = rig.get();
    player->set_vision([robots, k](const std::vector<uint8_t>& stream) { robots->show_camera(stream, k); },
                       robots->vision_frame_s(), RobotRig::kVisionId);
    members.push_back(std::make_unique<Member>(rig->scheduler(), rig->port(k), rig->model(), *player));
    Member& m = *members.back();
    m.player = std::move(player);
    m.r.name = l.name;
    m.r.team = l.team;
    m.r.player = l.player;
    for (int i = 0; i < 3; ++i) m.r.start[i] = l.start[i];
    m.walked_from[0] = l.start[0], m.walked_from[1] = l.start[1];
  }

  // Each robot's camera sees the others (their bodies black, the trunk in
  // the team's colour), unless --match-blind.
  for (std::size_t k = 0; k < members.size(); ++k) {
    std::vector<PlayerMotion::Other> others;
    for (std::size_t j = 0; j < members.size(); ++j)
      if (j != k)
        others.push_back({&rig->robot(j), lineup[j].team == 0 ? uint8_t(vision_fw::kCyan) : uint8_t(vision_fw::kMagenta)});
    if (!o.match_blind) members[k]->player->set_others(others);
  }
  MatchResult res;
  res.match = o.match;
  auto wall_start = std::chrono::steady_clock::now();
  std::unique_ptr<MatchRadio> radio;
  if (o.match == "2v2") {
    std::vector<uint8_t> teams, ids;
    for (const Lineup& l : lineup) teams.push_back(l.team), ids.push_back(l.player);
    try {
      radio = std::make_unique<MatchRadio>(teams, ids);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "robot_sim: %s\n", e.what());
      return 1;
    }
  }
  double stop_at = radio ? o.duration_s - kAfterStopS : -1;  // the server's stop
  // Every robot's master at once (turns.hpp), the referee on robot 0's
  // periods: a goal ends the match for all (2v2: the server stops the game,
  // kAfterStopS later the match ends).
  Turns turns(rig->scheduler(), members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    rig->port(k).set_clock(&turns.clock(k));
    members[k]->script.set_clock(&turns.clock(k));
  }
  auto stop_all = [&] {
    for (auto& m : members) m->script.stop();
  };
  auto referee = [&](double t) {
    double ball[3];
    field.ball_position(ball);
    const GoalSide goal = ball_in_goal(field.geometry(), ball);
    if (goal != GoalSide::kNone) {
      if (res.scored || res.own_goal) return;  // 2v2: the ball lies in the goal until the end
      res.scored = goal == GoalSide::kYellow;
      res.own_goal = goal == GoalSide::kBlue;
      ++res.goals[goal == GoalSide::kYellow ? 0 : 1];
      res.time_to_score_s = t;
      if (!radio) stop_all();
      else if (res.stop_sent_s < 0) stop_at = t;
      return;
    }
    double at[2] = {ball[0], ball[1]};
    if (ball_back_in(field.geometry(), at)) {
      field.place_ball(at[0], at[1]);
      ++res.ball_outs;
    }
  };
  // The game server (2v2), on robot 0's periods.
  auto server = [&](double t) {
    if (res.start_sent_s < 0 && t >= kGameStartS) {
      radio->server_send(::comm::ServerCommand::kGameStart);
      res.start_sent_s = t;
    }
    if (res.stop_sent_s < 0 && t >= stop_at) {
      radio->server_send(::comm::ServerCommand::kGameStop);
      res.stop_sent_s = t;
    }
    if (res.stop_sent_s >= 0 && t >= res.stop_sent_s + kAfterStopS) stop_all();
    radio->server_poll();
  };
  // Robot k's team messages, and when its world model took the start and the stop.
  auto talk = [&](std::size_t k, Member& m, const world::Robot& robot, double t) {
    const csbp::Planner& p = m.player->planner();
    const ::comm::Decision decision{static_cast<uint8_t>(csbp::role_status(p.role).scenario),
                                    static_cast<uint8_t>(csbp::behaviour_status(p.behaviour).scenario),
                                    static_cast<uint8_t>(csbp::motion_status(p.motion).scenario)};
    ::world::WorldModel& w = m.player->world_model();
    radio->robot_period(k, w, decision, static_cast<uint32_t>(std::lround(t * 1000.0)));
    const world::Pose trunk = robot.trunk_pose();
    const double from_start = std::hypot(trunk.position[0] - m.r.start[0], trunk.position[1] - m.r.start[1]);
    if (m.r.started_at_s < 0) {
      m.r.moved_before_start_m = std::max(m.r.moved_before_start_m, from_start);
      if (w.game.phase == ::world::GamePhase::kPlaying) m.r.started_at_s = t;
    }
    if (m.r.stopped_at_s < 0 && w.game.phase == ::world::GamePhase::kStopped) m.r.stopped_at_s = t;
    if (m.r.stopped_at_s >= 0 && t >= m.r.stopped_at_s + 1.0) {
      if (!m.stop_pose_taken) m.stop_pose[0] = trunk.position[0], m.stop_pose[1] = trunk.position[1];
      m.stop_pose_taken = true;
      m.r.moved_after_stop_m = std::max(m.r.moved_after_stop_m, std::hypot(trunk.position[0] - m.stop_pose[0],
                                                                            trunk.position[1] - m.stop_pose[1]));
    }
  };
  try {
    turns.run([&](std::size_t k) {
      Member& m = *members[k];
      world::Robot& robot = rig->robot(k);
      m.script.run(o.duration_s, [&](double t, const RobotReading&) {
        measure(m, robot, field, t);
        if (k == 0) referee(t);
        if (radio && k == 0) server(t);
        if (radio) talk(k, m, robot, t);
      });
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_sim: %s\n", e.what());
    return 1;
  }
  for (std::size_t k = 0; k < members.size(); ++k) rig->port(k).set_clock(nullptr);
  res.handovers = turns.handovers();
  auto wall_end = std::chrono::steady_clock::now();
  res.sim_time_s = mcu::host::seconds(rig->scheduler().now());
  res.wall_time_s = std::chrono::duration<double>(wall_end - wall_start).count();
  bool clean = true;
  for (std::size_t k = 0; k < members.size(); ++k) {
    Member& m = *members[k];
    m.r.failed_transactions = m.script.failed_transactions();
    m.r.bus_bytes = rig->bus(k).bytes();
    m.r.bus_errors = rig->bus(k).collisions() + rig->bus(k).framing_errors();
    const PlayerMotion::VisionBusStats& v = m.player->vision_bus();
    m.r.vision_frames = m.player->frames();
    m.r.vision_renders = v.renders;
    m.r.vision_unanswered = v.unanswered;
    m.r.vision_torn = v.torn;
    if (!v.set_up) ++m.r.failed_transactions;  // its vision module never answered
    const world::Pose end = rig->robot(k).trunk_pose();
    m.r.end[0] = end.position[0], m.r.end[1] = end.position[1];
    if (m.periods > 0) m.r.in_goal_area_pct = 100.0 * m.in_goal_area / m.periods;
    if (m.side_periods > 0) m.r.ball_side_pct = 100.0 * m.on_ball_side / m.side_periods;
    clean = clean && m.r.failed_transactions == 0 && m.r.bus_errors == 0;
    if (radio) {
      const MatchRadio::Figures f = radio->figures(k);
      m.r.datagrams_sent = f.datagrams_sent;
      m.r.datagrams_received = f.datagrams_received;
      m.r.packets_accepted = f.accepted;
      m.r.packets_rejected = f.rejected;
    }
    res.robots.push_back(m.r);
  }
  if (radio) res.server_sent = radio->server_sent(), res.server_received = radio->server_received();
  const double rtf = res.wall_time_s > 0 ? res.sim_time_s / res.wall_time_s : 0.0;

  std::printf("robot_sim: match %s, %zu robots, %.2f s simulated in %.2f s (%.2fx); ball from (%.2f, %.2f): %s",
              o.match.c_str(), members.size(), res.sim_time_s, res.wall_time_s, rtf, o.ball[0], o.ball[1],
              res.scored ? "scored (yellow goal) at " : res.own_goal ? "blue goal at " : "no goal in ");
  std::printf("%.1f s, %u outs\n", res.scored || res.own_goal ? res.time_to_score_s : o.duration_s, res.ball_outs);
  if (radio)
    std::printf("robot_sim:   game server: start at %.2f s, stop at %.2f s, %d datagrams sent, %d statuses received; "
                "goals %d:%d (cyan:magenta)\n",
                res.start_sent_s, res.stop_sent_s, res.server_sent, res.server_received, res.goals[0], res.goals[1]);
  for (const MatchRobotResult& r : res.robots)
    std::printf("robot_sim:   %-8s team %u player %u from (%.2f, %.2f, %.0f deg): walked %.2f m, %u falls, "
                "%u touches, %u saves, %u dives, in its goal area %.0f %%, on the ball's side %.0f %%, %llu bus bytes, "
                "%llu failed, %u of %u renders seen over the bus\n",
                r.name.c_str(), r.team, r.player, r.start[0], r.start[1], r.start[2], r.distance_walked_m, r.falls,
                r.ball_touches, r.saves, r.dives, r.in_goal_area_pct, r.ball_side_pct,
                static_cast<unsigned long long>(r.bus_bytes),
                static_cast<unsigned long long>(r.failed_transactions + r.bus_errors), r.vision_frames, r.vision_renders);
  if (radio)
    for (const MatchRobotResult& r : res.robots) {
      std::string roles;
      for (uint8_t role : r.roles) roles += (roles.empty() ? "" : ",") + std::string(csbp::role_name(role));
      std::printf("robot_sim:   %-8s %d datagrams out, %d in (%u accepted, %u rejected); started at %.2f s "
                  "(moved %.2f m before), stopped at %.2f s (moved %.2f m from 1 s after); roles %s\n",
                  r.name.c_str(), r.datagrams_sent, r.datagrams_received, r.packets_accepted, r.packets_rejected,
                  r.started_at_s, r.moved_before_start_m, r.stopped_at_s, r.moved_after_stop_m, roles.c_str());
    }

  if (!o.plot_dir.empty()) {
    if (!make_directories(o.plot_dir, error)) {
      std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
      return 1;
    }
    std::vector<RobotPath> paths;
    for (std::size_t k = 0; k < members.size(); ++k)
      paths.push_back({members[k]->r.name, lineup[k].colour, members[k]->path});
    char title[160];
    std::snprintf(title, sizeof title, "%s, seed %llu: %s", o.match.c_str(), static_cast<unsigned long long>(o.seed),
                  res.scored ? ("scored at " + std::to_string(res.time_to_score_s).substr(0, 5) + " s").c_str()
                             : "no goal");
    if (!write_field_picture(field.geometry(), paths, o.plot_dir, title, error))
      std::fprintf(stderr, "robot_sim: --plot: %s\n", error.c_str());
  }
  if (!o.summary_path.empty()) {
    Summary s;
    s.text("match", o.match);
    s.number("seed", static_cast<double>(o.seed));
    s.number("sim_time_s", res.sim_time_s);
    s.number("wall_time_s", res.wall_time_s);
    s.number("real_time_factor", rtf);
    s.number("robots", static_cast<double>(members.size()));
    s.number("thread_handovers", static_cast<double>(res.handovers));
    s.boolean("scored", res.scored);
    s.number("time_to_score_s", res.scored ? res.time_to_score_s : NAN);
    s.boolean("own_goal", res.own_goal);
    s.number("goals_team0", res.goals[0]);
    s.number("goals_team1", res.goals[1]);
    s.number("ball_outs", res.ball_outs);
    if (radio) {
      s.number("game_start_sent_s", res.start_sent_s);
      s.number("game_stop_sent_s", res.stop_sent_s);
      s.number("server_datagrams_sent", res.server_sent);
      s.number("server_statuses_received", res.server_received);
    }
    s.number("ball_start_x_m", o.ball[0]);
    s.number("ball_start_y_m", o.ball[1]);
    for (const MatchRobotResult& r : res.robots) {
      const std::string k = r.name + "_";
      s.number(k + "team", r.team);
      s.number(k + "player", r.player);
      s.number(k + "start_x_m", r.start[0]);
      s.number(k + "start_y_m", r.start[1]);
      s.number(k + "start_yaw_deg", r.start[2]);
      s.number(k + "end_x_m", r.end[0]);
      s.number(k + "end_y_m", r.end[1]);
      s.number(k + "distance_walked_m", r.distance_walked_m);
      s.number(k + "falls", r.falls);
      s.number(k + "ball_touches", r.ball_touches);
      s.number(k + "saves", r.saves);
      s.number(k + "dives", r.dives);
      s.number(k + "in_goal_area_pct", r.in_goal_area_pct);
      s.number(k + "max_goal_distance_m", r.max_goal_distance_m);
      s.number(k + "ball_side_pct", r.ball_side_pct);
      s.number(k + "bus_bytes", static_cast<double>(r.bus_bytes));
      s.number(k + "bus_errors", static_cast<double>(r.bus_errors));
      s.number(k + "failed_transactions", static_cast<double>(r.failed_transactions));
      s.number(k + "vision_frames", r.vision_frames);
      s.number(k + "vision_renders", r.vision_renders);
      s.number(k + "vision_polls_unanswered", r.vision_unanswered);
      s.number(k + "vision_frames_torn", r.vision_torn);
      std::string roles;
      for (uint8_t role : r.roles) roles += (roles.empty() ? "" : ",") + std::to_string(role);
      s.text(k + "roles", roles);
      if (radio) {
        s.number(k + "datagrams_sent", r.datagrams_sent);
        s.number(k + "datagrams_received", r.datagrams_received);
        s.number(k + "packets_accepted", r.packets_accepted);
        s.number(k + "packets_rejected", r.packets_rejected);
        s.number(k + "started_at_s", r.started_at_s);
        s.number(k + "stopped_at_s", r.stopped_at_s);
        s.number(k + "moved_before_start_m", r.moved_before_start_m);
        s.number(k + "moved_after_stop_m", r.moved_after_stop_m);
      }
    }
    if (!s.write(o.summary_path, error)) {
      std::fprintf(stderr, "robot_sim: %s\n", error.c_str());
      return 1;
    }
  }
  if (result) *result = res;
  return clean ? 0 : 1;
}

}  // namespace host
