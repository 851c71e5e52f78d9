#include "field_picture.hpp"

#include <cmath>
#include <cstdio>

#include "report.hpp"

namespace host {

namespace {

bool write_path_csv(const std::string& csv, const std::vector<PathPoint>& path, std::string& error) {
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (f == nullptr) {
    error = "cannot write " + csv;
    return false;
  }
  std::fprintf(f, "time_s,robot_x_m,robot_y_m,estimate_x_m,estimate_y_m,ball_x_m,ball_y_m\n");
  for (const PathPoint& p : path)
    std::fprintf(f, "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", p.t, p.robot_x, p.robot_y, p.estimate_x, p.estimate_y,
                 p.ball_x, p.ball_y);
  std::fclose(f);
  return true;
}

// The field's part of the script: terminal, ranges, carpet, lines, goals, poles.
void write_field(std::FILE* f, const world::FieldGeometry& g, const std::string& png, const std::string& title) {
  const double hx = g.length / 2 + g.carpet_margin, hy = g.width / 2 + g.carpet_margin;
  std::fprintf(f, "set terminal png noenhanced size 1000,740\nset output %s\nset title %s\n", gnuplot_quoted(png).c_str(),
               gnuplot_quoted(title).c_str());
  std::fprintf(f, "set datafile separator ','\nset size ratio -1\nset xrange [%g:%g]\nset yrange [%g:%g]\n", -hx, hx,
               -hy, hy);
  std::fprintf(f, "set xlabel 'x [m] (towards the yellow goal)'\nset ylabel 'y [m]'\nset key outside below horizontal\n");
  std::fprintf(f, "set object 1 rect from %g,%g to %g,%g behind fillcolor rgb '#2e8b3a' fillstyle solid noborder\n",
               -hx, -hy, hx, hy);
  int n = 2;
  for (const world::LineSegment& l : g.lines())
    std::fprintf(f, "set arrow %d from %g,%g to %g,%g nohead lw 2 lc rgb 'white' back\n", n++, l.x0, l.y0, l.x1, l.y1);
  std::fprintf(f, "set object %d circle at 0,0 size %g fillstyle empty border lc rgb 'white' lw 2 back\n", n++,
               g.centre_circle_diameter / 2);
  for (const world::FieldGeometry::Box& b : g.goal_boxes())
    std::fprintf(f, "set object %d rect center %g,%g size %g,%g front fillcolor rgb '%s' fillstyle solid noborder\n", n++,
                 b.centre[0], b.centre[1], b.size[0], b.size[1], b.yellow ? "#f0d000" : "#0050d0");
  for (double s : {1.0, -1.0})
    std::fprintf(f, "set object %d circle at 0,%g size %g front fillcolor rgb '%s' fillstyle solid noborder\n", n++,
                 s * (g.width / 2 + g.pole_offset), g.pole_diameter / 2, s > 0 ? "#f0d000" : "#0050d0");
}

}  // namespace

bool write_field_picture(const world::FieldGeometry& g, const std::vector<PathPoint>& path, const std::string& dir,
                         const std::string& title, std::string& error) {
  const std::string csv = dir + "/paths.csv", script = dir + "/field.gp", png = dir + "/field.png";
  if (!write_path_csv(csv, path, error)) return false;
  std::FILE* f = std::fopen(script.c_str(), "w");
  if (f == nullptr) {
    error = "cannot write " + script;
    return false;
  }
  write_field(f, g, png, title);
  const std::string data = gnuplot_quoted(csv);
  std::fprintf(f,
               "plot %s using 2:3 with lines lw 2 lc rgb 'black' title 'robot (true trunk)', "
               "%s using 4:5 with lines lw 1 dt 2 lc rgb '#404040' title 'robot (world model)', "
               "%s using 6:7 with lines lw 2 lc rgb '#ff6e00' title 'ball', "
               "%s every ::0::0 using 2:3 with points pt 7 ps 1.5 lc rgb 'black' title 'robot start', "
               "%s every ::0::0 using 6:7 with points pt 7 ps 1.5 lc rgb '#ff6e00' title 'ball start'\n",
               data.c_str(), data.c_str(), data.c_str(), data.c_str(), data.c_str());
  std::fclose(f);
  return run_gnuplot(script, error);
}

bool write_field_picture(const world::FieldGeometry& g, const std::vector<RobotPath>& paths, const std::string& dir,
                         const std::string& title, std::string& error) {
  if (paths.empty()) {
    error = "no path to draw";
    return false;
  }
  const std::string script = dir + "/field.gp", png = dir + "/field.png";
  std::vector<std::string> data;
  for (const RobotPath& p : paths) {
    const std::string csv = dir + "/paths_" + p.name + ".csv";
    if (!write_path_csv(csv, p.points, error)) return false;
    data.push_back(gnuplot_quoted(csv));
  }
  std::FILE* f = std::fopen(script.c_str(), "w");
  if (f == nullptr) {
    error = "cannot write " + script;
    return false;
  }
  write_field(f, g, png, title);
  std::string plot = "plot " + data[0] + " using 6:7 with lines lw 2 lc rgb '#ff6e00' title 'ball', " + data[0] +
                     " every ::0::0 using 6:7 with points pt 7 ps 1.5 lc rgb '#ff6e00' title 'ball start'";
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string colour = gnuplot_quoted(paths[i].colour), name = gnuplot_quoted(paths[i].name);
    plot += ", " + data[i] + " using 2:3 with lines lw 2 lc rgb " + colour + " title " + name + ", " + data[i] +
            " every ::0::0 using 2:3 with points pt 7 ps 1.5 lc rgb " + colour + " notitle";
  }
  std::fprintf(f, "%s\n", plot.c_str());
  std::fclose(f);
  return run_gnuplot(script, error);
}

}  // namespace host
