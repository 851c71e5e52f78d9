// walking_models: the models of the thesis's analysis (host/analysis) as
// figures, CSV and a summary: `make sim SCENARIO=frontal|walker|ode_walker`.
//
//   walking_models frontal DIR     fig. 8.3, 8.4, 8.5 (m = 1 kg, l = 0.2 m, T = 0.1 s)
//   walking_models walker DIR      the simplest walker: heel strike losses, the ramp of 7.27
//   walking_models ode_walker DIR  the ODE simulator of 5.2.3, with and without ankle torque
//
// Writes DIR/<figure>.csv, DIR/<figure>.png (gnuplot) and DIR/<scenario>.json.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "host/analysis/frontal_model.hpp"
#include "host/analysis/ode_walker.hpp"
#include "host/analysis/simplest_walker.hpp"
#include "host/sim/report.hpp"

namespace {

using namespace host::analysis;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180 / kPi;

struct Csv {
  std::FILE* file;
  Csv(const std::string& path, const char* header) : file(std::fopen(path.c_str(), "w")) {
    if (file == nullptr) {
      std::fprintf(stderr, "walking_models: cannot write %s\n", path.c_str());
      std::exit(1);
    }
    std::fprintf(file, "%s\n", header);
  }
  ~Csv() { std::fclose(file); }
};

// gnuplot on a script; the data files are CSV with a header row.
void gnuplot(const std::string& dir, const std::string& name, const std::string& body) {
  const std::string script = dir + "/" + name + ".gp";
  std::FILE* f = std::fopen(script.c_str(), "w");
  if (f == nullptr) std::exit(1);
  std::fprintf(f,
               "set datafile separator ','\nset key autotitle columnhead\nset terminal png noenhanced size 1100,500\n"
               "set grid\nset output '%s/%s.png'\n%s\n",
               dir.c_str(), name.c_str(), body.c_str());
  std::fclose(f);
  const std::string command = "gnuplot '" + script + "'";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "walking_models: gnuplot failed on %s\n", script.c_str());
    std::exit(1);
  }
  std::printf("  %s/%s.png\n", dir.c_str(), name.c_str());
}

FrontalParameters frontal(double alpha, double period = 0.1) {
  FrontalParameters p;
  p.opening_rad = alpha;
  p.period_s = period;
  return p;
}

void run_frontal(const std::string& dir) {
  host::Summary summary;
  // Fig. 8.3: flights from beta0 for rising energies; beta_hs(E).
  {
    FrontalParameters p = frontal(kPi / 4);
    Csv flights(dir + "/fig8_3_flights.csv", "t_s,v=0,v=0.1,v=0.2,v=0.3,v=0.4");
    std::vector<FrontalTrace> traces;
    for (double v = 0; v < 0.45; v += 0.1) {
      FrontalParameters one = p;
      one.swing_leg_m = 0;  // no premature strike: the free flight of 8.1.1
      traces.push_back(simulate_frontal(one, 1, v));
    }
    for (std::size_t i = 0; i < traces[0].time_s.size(); ++i) {
      std::fprintf(flights.file, "%.4f", traces[0].time_s[i]);
      for (const FrontalTrace& t : traces) std::fprintf(flights.file, ",%.4f", i < t.beta_rad.size() ? t.beta_rad[i] * kDeg : NAN);
      std::fprintf(flights.file, "\n");
    }
  }
  {
    Csv map(dir + "/fig8_3_map.csv", "E_J,beta_hs_deg");
    FrontalParameters p = frontal(kPi / 4);
    for (double v = 0; v < 0.6; v += 0.01) {
      const double e = frontal_energy(p, v);
      std::fprintf(map.file, "%.5f,%.4f\n", e, flight_heel_strike_angle(p, e) * kDeg);
    }
  }
  gnuplot(dir, "fig8_3",
          "set multiplot layout 1,2\nset xlabel 'time [s]'\nset ylabel 'beta [deg]'\nset title 'flights from beta0 (alpha = pi/4)'\n"
          "plot for [c=2:6] '" + dir + "/fig8_3_flights.csv' using 1:c with lines lw 2\n"
          "set xlabel 'E [J]'\nset ylabel 'beta_hs [deg]'\nset title 'heel strike angle after T = 0.1 s'\n"
          "plot '" + dir + "/fig8_3_map.csv' using 1:2 with lines lw 2\nunset multiplot");

  // Fig. 8.4: eq. 8.7 (dashed) against the flight map (solid) for two T.
  {
    Csv curves(dir + "/fig8_4.csv", "beta_hs_deg,eq. 8.7,flight T=0.1 s,flight T=0.12 s");
    FrontalParameters a = frontal(kPi / 4, 0.1), b = frontal(kPi / 4, 0.12);
    for (double v = 0; v < 0.5; v += 0.005) {
      const double e = frontal_energy(a, v);
      std::fprintf(curves.file, "%.4f,,%.5f,\n", flight_heel_strike_angle(a, e) * kDeg, e);
      std::fprintf(curves.file, "%.4f,,,%.5f\n", flight_heel_strike_angle(b, e) * kDeg, e);
    }
    for (double beta = 50; beta <= 75; beta += 0.25)
      std::fprintf(curves.file, "%.4f,%.5f,,\n", beta, steady_state_energy(a, beta / kDeg));
    for (double period : {0.1, 0.12}) {
      WorkingPoint w = working_point(frontal(kPi / 4, period));
      const std::string key = period == 0.1 ? "fig8_4_T0.1" : "fig8_4_T0.12";
      summary.number(key + "_energy_j", w.energy_j);
      summary.number(key + "_beta_hs_deg", w.beta_hs_rad * kDeg);
    }
  }
  gnuplot(dir, "fig8_4",
          "set xlabel 'beta_hs [deg]'\nset ylabel 'E [J]'\nset title 'steady state working point (alpha = pi/4, m = 1 kg, l = 0.2 m)'\n"
          "set xrange [50:75]\nset yrange [1.80:1.86]\n"
          "plot '" + dir + "/fig8_4.csv' using 1:2 with lines dt 2 lw 2, '' using 1:3 with lines lw 2, '' using 1:4 with lines lw 2");

  // Fig. 8.5: steps from rest for pi/4 and pi/3.
  for (double alpha : {kPi / 4, kPi / 3}) {
    const std::string tag = alpha < 0.9 ? "pi4" : "pi3";
    FrontalParameters p = frontal(alpha);
    FrontalTrace t = simulate_frontal(p, 40);
    WorkingPoint w = working_point(p);
    {
      Csv beta(dir + "/fig8_5_" + tag + "_beta.csv", "t_s,beta_deg");
      for (std::size_t i = 0; i < t.time_s.size(); ++i) std::fprintf(beta.file, "%.4f,%.4f\n", t.time_s[i], t.beta_rad[i] * kDeg);
      Csv steps(dir + "/fig8_5_" + tag + "_steps.csv", "step,beta_hs_deg,working point,E_J");
      for (std::size_t i = 0; i < t.steps.size(); ++i)
        std::fprintf(steps.file, "%zu,%.4f,%.4f,%.5f\n", i, t.steps[i].beta_hs_rad * kDeg, w.beta_hs_rad * kDeg, t.steps[i].energy_j);
    }
    summary.number("fig8_5_" + tag + "_working_point_energy_j", w.energy_j);
    summary.number("fig8_5_" + tag + "_working_point_beta_hs_deg", w.beta_hs_rad * kDeg);
    summary.number("fig8_5_" + tag + "_last_step_energy_j", t.steps.back().energy_j);
    summary.number("fig8_5_" + tag + "_last_step_beta_hs_deg", t.steps.back().beta_hs_rad * kDeg);
  }
  gnuplot(dir, "fig8_5",
          "set multiplot layout 2,2\n"
          "set xlabel 'time [s]'\nset ylabel 'beta [deg]'\nset title 'stance angle, alpha = pi/4'\nplot '" + dir + "/fig8_5_pi4_beta.csv' using 1:2 with lines\n"
          "set xlabel 'step'\nset ylabel 'beta_hs [deg]'\nset title 'heel strike angle, alpha = pi/4'\nplot '" + dir + "/fig8_5_pi4_steps.csv' using 1:2 with linespoints, '' using 1:3 with lines dt 2\n"
          "set xlabel 'time [s]'\nset ylabel 'beta [deg]'\nset title 'stance angle, alpha = pi/3'\nplot '" + dir + "/fig8_5_pi3_beta.csv' using 1:2 with lines\n"
          "set xlabel 'step'\nset ylabel 'beta_hs [deg]'\nset title 'heel strike angle, alpha = pi/3'\nplot '" + dir + "/fig8_5_pi3_steps.csv' using 1:2 with linespoints, '' using 1:3 with lines dt 2\n"
          "unset multiplot");
  std::string error;
  if (!summary.write(dir + "/frontal.json", error)) std::fprintf(stderr, "walking_models: %s\n", error.c_str());
}

void run_walker(const std::string& dir) {
  host::Summary summary;
  {
    Csv energies(dir + "/walker_steps.csv", "step,flat (alpha 0.5),cos^(2n) alpha,ramp 0.06 rad (alpha 0.6),eq. 7.24");
    WalkerParameters flat;
    flat.opening_rad = 0.5;
    WalkerParameters ramp;
    ramp.opening_rad = 0.6;
    ramp.slope_rad = 0.06;
    std::vector<double> a = simulate_walk(flat, 0.8, 40), b = simulate_walk(ramp, 0.5, 40);
    const double c2 = std::cos(0.5) * std::cos(0.5), e0 = ramp_steady_energy(ramp, false);
    for (std::size_t i = 0; i < 40; ++i)
      std::fprintf(energies.file, "%zu,%s,%.6f,%s,%.6f\n", i + 1, i < a.size() ? std::to_string(a[i]).c_str() : "",
                   0.8 * std::pow(c2, i + 1), i < b.size() ? std::to_string(b[i]).c_str() : "", e0);
    summary.number("flat_steps_from_0.8J", static_cast<double>(a.size()));
    summary.number("ramp_steady_energy_simulated_j", b.back());
    summary.number("ramp_steady_energy_eq7_24_j", e0);
    summary.number("ramp_steady_energy_eq7_24_printed_j", ramp_steady_energy(ramp, true));
  }
  {
    Csv threshold(dir + "/walker_ramp.csv", "alpha_rad,eq. 7.27 (chord),eq. 7.27 as printed");
    for (double alpha = 0.1; alpha <= 1.2001; alpha += 0.05)
      std::fprintf(threshold.file, "%.3f,%.5f,%.5f\n", alpha, ramp_threshold_slope(alpha, false), ramp_threshold_slope(alpha, true));
  }
  gnuplot(dir, "walker",
          "set multiplot layout 1,2\nset xlabel 'step'\nset ylabel 'kinetic energy after heel strike [J]'\nset title 'simplest walker: heel strikes (7.7) and a ramp (7.24)'\n"
          "plot for [c=2:5] '" + dir + "/walker_steps.csv' using 1:c with linespoints\n"
          "set xlabel 'opening alpha [rad]'\nset ylabel 'slope gamma [rad]'\nset title 'least slope that walks on (7.27)'\n"
          "plot for [c=2:3] '" + dir + "/walker_ramp.csv' using 1:c with lines lw 2\nunset multiplot");
  std::string error;
  if (!summary.write(dir + "/walker.json", error)) std::fprintf(stderr, "walking_models: %s\n", error.c_str());
}

void run_ode_walker_scenario(const std::string& dir) {
  host::Summary summary;
  OdeWalkerParameters passive, driven;
  driven.ankle_torque_nm = 0.1;
  OdeWalkerRun a = run_ode_walker(passive, 10), b = run_ode_walker(driven, 10);
  {
    Csv log(dir + "/ode_walker.csv", "t_s,hip x tau=0,hip x tau=0.1,energy tau=0,energy tau=0.1,stance angle tau=0.1");
    for (std::size_t i = 0; i < b.time_s.size(); ++i)
      std::fprintf(log.file, "%.4f,%s,%.4f,%s,%.4f,%.4f\n", b.time_s[i],
                   i < a.hip_x.size() ? std::to_string(a.hip_x[i]).c_str() : "", b.hip_x[i],
                   i < a.energy_j.size() ? std::to_string(a.energy_j[i]).c_str() : "", b.energy_j[i],
                   b.stance_angle_rad[i] * kDeg);
  }
  summary.number("passive_walked_m", a.walked_m);
  summary.boolean("passive_stopped", a.stopped);
  summary.number("driven_walked_m", b.walked_m);
  summary.number("driven_mean_speed_mps", b.walked_m / b.duration_s);
  summary.boolean("driven_fell", b.fell);
  summary.number("driven_steps", static_cast<double>(b.strikes.size()));
  gnuplot(dir, "ode_walker",
          "set multiplot layout 1,3\nset xlabel 'time [s]'\nset ylabel 'hip x [m]'\nset title 'ODE walker of 5.2.3'\n"
          "plot '" + dir + "/ode_walker.csv' using 1:2 with lines lw 2, '' using 1:3 with lines lw 2\n"
          "set ylabel 'energy [J]'\nset title 'mechanical energy'\nset xrange [0:2]\nplot '" + dir + "/ode_walker.csv' using 1:4 with lines, '' using 1:5 with lines\n"
          "set ylabel 'stance angle [deg]'\nset title 'stance angle, tau = 0.1 N m'\nplot '" + dir + "/ode_walker.csv' using 1:6 with lines\nunset multiplot");
  std::string error;
  if (!summary.write(dir + "/ode_walker.json", error)) std::fprintf(stderr, "walking_models: %s\n", error.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: walking_models frontal|walker|ode_walker|all DIR\n");
    return 2;
  }
  const std::string scenario = argv[1], dir = argv[2];
  std::string error;
  if (!host::make_directories(dir, error)) {
    std::fprintf(stderr, "walking_models: %s\n", error.c_str());
    return 1;
  }
  const bool all = scenario == "all";
  if (!all && scenario != "frontal" && scenario != "walker" && scenario != "ode_walker") {
    std::fprintf(stderr, "walking_models: no scenario '%s' (frontal, walker, ode_walker, all)\n", scenario.c_str());
    return 2;
  }
  if (all || scenario == "frontal") run_frontal(dir);
  if (all || scenario == "walker") run_walker(dir);
  if (all || scenario == "ode_walker") run_ode_walker_scenario(dir);
  return 0;
}
