#include "report.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <sys/stat.h>
#include <sys/wait.h>

namespace host {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}
}  // namespace

void Summary::number(const std::string& key, double value) {
  char buf[64];
  if (!std::isfinite(value)) std::snprintf(buf, sizeof buf, "null");
  else std::snprintf(buf, sizeof buf, "%.9g", value);
  fields_.emplace_back(key, buf);
}
void Summary::boolean(const std::string& key, bool value) { fields_.emplace_back(key, value ? "true" : "false"); }
void Summary::text(const std::string& key, const std::string& value) { fields_.emplace_back(key, quoted(value)); }

std::string Summary::json() const {
  std::string out = "{";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    out += i ? ",\n  " : "\n  ";
    out += quoted(fields_[i].first) + ": " + fields_[i].second;
  }
  return out + "\n}\n";
}

bool Summary::write(const std::string& path, std::string& error) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  std::string text = json();
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) error = "cannot write " + path;
  return ok;
}

CsvLog::~CsvLog() { close(); }

void CsvLog::close() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

bool CsvLog::open(const std::string& path, const std::vector<std::string>& columns, std::string& error) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  columns_ = columns.size();
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', file_);
  return true;
}

void CsvLog::row(const std::vector<double>& values) {
  if (file_ == nullptr) return;
  for (std::size_t i = 0; i < values.size() && i < columns_; ++i)
    std::fprintf(file_, "%s%.6g", i ? "," : "", values[i]);
  std::fputc('\n', file_);
}

bool make_directories(const std::string& dir, std::string& error) {
  std::string path;
  for (std::size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!path.empty() && mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) {
        error = "cannot create " + path + ": " + std::strerror(errno);
        return false;
      }
    }
    if (i < dir.size()) path += dir[i];
  }
  return true;
}

std::string gnuplot_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

namespace {
// A POSIX shell single-quoted word: a quote inside becomes '\''.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

bool run_gnuplot(const std::string& script, std::string& error) {
  std::string command = "gnuplot " + shell_quoted(script) + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    error = "cannot run gnuplot";
    return false;
  }
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) output += buf;
  if (pclose(pipe) != 0) {
    error = "gnuplot failed: " + output;
    return false;
  }
  return true;
}

bool plot_csv(const std::string& csv, const std::string& dir, const std::vector<Plot>& plots, std::string& error) {
  if (!make_directories(dir, error)) return false;
  std::string script = dir + "/plots.gp";
  std::FILE* f = std::fopen(script.c_str(), "w");
  if (f == nullptr) {
    error = "cannot write " + script;
    return false;
  }
  std::fprintf(f, "set datafile separator ','\nset terminal png noenhanced size 1000,500\nset grid\nset key outside right\n");
  std::fprintf(f, "set xlabel 'time [s]'\n");
  const std::string data = gnuplot_quoted(csv);
  for (const Plot& p : plots) {
    if (p.series.empty()) continue;  // "plot" with nothing is an error
    std::fprintf(f, "set output %s\nset title %s\nset ylabel %s\n",
                 gnuplot_quoted(dir + "/" + p.name + ".png").c_str(), gnuplot_quoted(p.title).c_str(),
                 gnuplot_quoted(p.ylabel).c_str());
    if (p.to_s > p.from_s)
      std::fprintf(f, "set xrange [%g:%g]\n", p.from_s, p.to_s);
    else
      std::fprintf(f, "set xrange [*:*]\n");
    std::fprintf(f, "plot ");
    for (std::size_t i = 0; i < p.series.size(); ++i) {
      const Plot::Series& s = p.series[i];
      if (s.scale == 1)
        std::fprintf(f, "%s%s using 1:%d with lines title %s", i ? ", " : "", data.c_str(), s.column,
                     gnuplot_quoted(s.legend).c_str());
      else
        std::fprintf(f, "%s%s using 1:($%d*%g) with lines title %s", i ? ", " : "", data.c_str(), s.column, s.scale,
                     gnuplot_quoted(s.legend).c_str());
    }
    std::fprintf(f, "\n");
  }
  std::fclose(f);
  return run_gnuplot(script, error);
}

}  // namespace host
