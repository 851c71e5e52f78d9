// The run's report: summary JSON, CSV log, gnuplot PNGs.
#pragma once
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace host {

// A flat JSON object of numbers, booleans and strings, in insertion order.
class Summary {
 public:
  void number(const std::string& key, double value);
  void boolean(const std::string& key, bool value);
  void text(const std::string& key, const std::string& value);
  std::string json() const;
  bool write(const std::string& path, std::string& error) const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;
};

// A CSV file with a header row; rows of numbers.
class CsvLog {
 public:
  CsvLog() = default;
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  bool open(const std::string& path, const std::vector<std::string>& columns, std::string& error);
  void row(const std::vector<double>& values);
  void close();  // flushes: the file is complete from here on
  bool is_open() const { return file_ != nullptr; }

 private:
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
};

// One PNG per plot: columns (1-based, against column 1) of `csv` into
// `dir`/`name`.png through gnuplot. False with `error` when gnuplot fails.
struct Plot {
  struct Series {
    int column;
    std::string legend;
    double scale = 1;  // the column's values times this
  };
  std::string name;
  std::string title;
  std::string ylabel;
  std::vector<Series> series;
  double from_s = 0, to_s = 0;  // the time axis's range; both 0: the whole run
};
// A gnuplot single-quoted string: a quote inside is doubled.
std::string gnuplot_quoted(const std::string& text);
// Runs gnuplot on a script; false with its output in `error` when it fails.
bool run_gnuplot(const std::string& script, std::string& error);
bool plot_csv(const std::string& csv, const std::string& dir, const std::vector<Plot>& plots, std::string& error);

// Creates a directory and its parents; false with `error` if that fails.
bool make_directories(const std::string& dir, std::string& error);

}  // namespace host
