// Results on disk: the per-operating-point time series and summary.csv
// (documented in docs/results.md). Numbers are written with the shortest text
// that reads back as the same double.
#pragma once

#include <string>
#include <vector>

#include "beltc/runtime/files.hpp"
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

// A CSV file written row by row under a temporary name (files.hpp) and
// renamed into place by commit(): complete, or not there at all. A write
// that fails (a full disk) is kept in error() and fails the commit.
class CsvWriter {
 public:
  // Creates the file's temporary and writes the header; false, with error(),
  // if it cannot be created.
  bool open(const std::string& path, const std::vector<std::string>& header);
  bool isOpen() const { return file_.isOpen(); }
  void row(const double* values, std::size_t count);
  void rawRow(const std::vector<std::string>& cells);
  // Writes what is buffered and renames the file into place; false, with
  // error(), if anything could not be written.
  bool commit();
  // Drops the file: nothing appears at its path.
  void abandon() { file_.abandon(); }
  // "cannot write PATH: REASON", or empty.
  const std::string& error() const { return file_.error(); }

 private:
  void flush();
  AtomicFile file_;
  std::string buffer_;
};

std::string csvEscape(const std::string& cell);
// A number with at most three decimals, trailing zeros dropped ("2", "0.5").
std::string decimalLabel(double value);
// A file name's stem made safe as the name of a results directory: any
// character but letters, digits, `_`, `+`, `-` and `.` becomes `_`, and so do
// leading dots (`...belt` would escape results/), and an empty one is `drive`.
std::string resultsName(std::string_view stem);
// "800" for 800 rpm, "812.5" for 812.5 rpm.
std::string speedLabel(double crankSpeed);

// A column of summary.csv (after analysis, speed and status): its element
// and quantity (an output column's name, "Crank->Alt.force", split at its
// first dot), statistic ("min", ...; empty for "speed_irregularity") and unit.
struct SummaryColumn {
  std::string element, quantity, statistic, unit;
  // "Crank->Alt.force.min", "Alt.speed_irregularity"
  std::string name() const;
};
// An output column's element and quantity, statistic empty.
SummaryColumn seriesColumn(const OutputColumn& column);
// The summary's columns for these output columns, in summary.csv's order.
std::vector<SummaryColumn> summaryColumns(const std::vector<OutputColumn>& columns);
// The header of summary.csv for these output columns ("name [unit]").
std::vector<std::string> summaryHeader(const std::vector<OutputColumn>& columns);
// The summary cells (after analysis, speed and status) from the statistics.
std::vector<std::string> summaryCells(const std::vector<OutputColumn>& columns,
                                      const std::vector<ColumnStatistics>& statistics);
// Empty summary cells for an operating point that failed.
std::vector<std::string> emptySummaryCells(const std::vector<OutputColumn>& columns);

}  // namespace beltc::rt
