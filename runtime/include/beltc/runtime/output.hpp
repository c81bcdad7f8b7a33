// Results on disk: the per-operating-point time series and summary.csv
// (documented in docs/results.md). Numbers are written with the shortest text
// that reads back as the same double.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "beltc/runtime/model.hpp"

namespace beltc::rt {

// Running statistics of one output column over the recording window.
struct ColumnStatistics {
  double min = 0, max = 0;
  double integral = 0;  // trapezoidal rule
  double firstTime = 0, lastTime = 0, lastValue = 0;
  long samples = 0;

  void add(double t, double value);
  double mean() const;
};

// A CSV file written row by row; rows reach the disk as they are completed,
// so that a failure later leaves everything written before it intact.
class CsvWriter {
 public:
  CsvWriter() = default;
  // Opens (truncates) the file; false if it cannot be created.
  bool open(const std::string& path);
  // Opens DIRECTORY/FILE (creating the directory) and writes the header; if
  // that fails, returns false and says so on stderr, or in *error if given.
  bool openResults(const std::string& directory, const std::string& file,
                   const std::vector<std::string>& header, std::string* error = nullptr);
  bool isOpen() const { return file_ != nullptr; }
  void header(const std::vector<std::string>& names);
  void row(const double* values, std::size_t count);
  void rawRow(const std::vector<std::string>& cells);
  void flush();

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file_;
  std::string buffer_;
};

std::string csvEscape(const std::string& cell);
// A number with at most three decimals, trailing zeros dropped ("2", "0.5").
std::string decimalLabel(double value);
// "800" for 800 rpm, "812.5" for 812.5 rpm.
std::string speedLabel(double crankSpeed);

// The header of summary.csv for these output columns.
std::vector<std::string> summaryHeader(const std::vector<OutputColumn>& columns);
// The summary cells (after analysis, speed and status) from the statistics.
std::vector<std::string> summaryCells(const std::vector<OutputColumn>& columns,
                                      const std::vector<ColumnStatistics>& statistics);
// Empty summary cells for an operating point that failed.
std::vector<std::string> emptySummaryCells(const std::vector<OutputColumn>& columns);

}  // namespace beltc::rt
