#include "beltc/runtime/analysis.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "beltc/runtime/parallel.hpp"

namespace beltc::rt {

namespace {

struct OperatingPoint {
  const AnalysisSpec* analysis;
  double speed;  // rpm
};

struct Outcome {
  std::string writeError;  // the time series file could not be opened: the run stops
  OperatingPointResult result;
};

// Opens the point's time series (when asked for) and simulates it. Nothing
// is printed here (the caller prints, in order); an exception (out of
// memory, say) becomes a failed operating point.
Outcome simulatePoint(const OperatingPoint& p, const RunOptions& options,
                      const std::vector<std::string>& seriesHeader,
                      const OperatingPointRunner& run) noexcept {
  Outcome o;
  try {
    CsvWriter series;
    if (options.writeSeries &&
        !series.openResults(options.outputDirectory,
                            p.analysis->name + "-" + speedLabel(p.speed) + "rpm.csv",
                            seriesHeader, &o.writeError))
      return o;
    o.result = run(*p.analysis, p.speed, options.writeSeries ? &series : nullptr);
  } catch (...) {
    o.result = {};
    o.result.ok = false;
    o.result.message = internalError();
  }
  return o;
}

}  // namespace

int runAnalyses(std::string_view modelName, const std::vector<OutputColumn>& columns,
                const std::vector<AnalysisSpec>& analyses, const RunOptions& options,
                const RunnerFactory& makeRunner, int maxWorkers) {
  CsvWriter summary;
  if (!summary.openResults(options.outputDirectory, "summary.csv", summaryHeader(columns)))
    return 1;
  std::vector<std::string> seriesHeader = {"time [s]"};
  for (const OutputColumn& c : columns) seriesHeader.push_back(c.name + " [" + c.unit + "]");
  std::vector<OperatingPoint> points;
  for (const AnalysisSpec& analysis : analyses) {
    if (!options.onlyAnalysis.empty() && analysis.name != options.onlyAnalysis) continue;
    for (const double speed : analysis.speeds) points.push_back({&analysis, speed});
  }

  int failures = 0;
  // The summary row, and the error or progress line, of point k.
  const auto record = [&](const OperatingPoint& p, const OperatingPointResult& r) {
    const std::string label = p.analysis->name + " at " + speedLabel(p.speed) + " rpm";
    std::vector<std::string> cells = {p.analysis->name, speedLabel(p.speed),
                                      r.ok ? std::string("ok") : "failed: " + r.message};
    const std::vector<std::string> values =
        r.ok ? summaryCells(columns, r.statistics) : emptySummaryCells(columns);
    cells.insert(cells.end(), values.begin(), values.end());
    summary.rawRow(cells);
    if (!r.ok) {
      ++failures;
      std::cerr << "error: " << modelName << ": " << label << ": " << r.message << "\n";
    } else if (!options.quiet) {
      char line[256];
      std::snprintf(line, sizeof line, "%s: %ld steps (%ld rejected), %ld events, %.3f s\n",
                    label.c_str(), r.simulation.stats.steps, r.simulation.stats.rejectedSteps,
                    r.simulation.events, r.wallSeconds);
      std::cout << line << std::flush;
    }
  };

  // Each point on a worker with a model of its own; the results written here,
  // in order. A time series that cannot be opened stops the run there.
  const int workers = workerCount(options.jobs, points.size(), maxWorkers);
  std::vector<OperatingPointRunner> runners;
  for (int w = 0; w < workers; ++w) runners.push_back(makeRunner());
  std::vector<Outcome> outcomes(points.size());
  const bool written = runInOrder(
      points.size(), workers,
      [&](std::size_t k, int worker) {
        outcomes[k] = simulatePoint(points[k], options, seriesHeader,
                                    runners[static_cast<std::size_t>(worker)]);
        return outcomes[k].writeError.empty();
      },
      [&](std::size_t k) {
        if (!outcomes[k].writeError.empty()) {
          std::cerr << outcomes[k].writeError;
          return false;
        }
        record(points[k], outcomes[k].result);
        return true;
      });
  if (!written) return 1;
  return failures ? 2 : 0;
}

}  // namespace beltc::rt
