#include "beltc/runtime/analysis.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/interrupt.hpp"
#include "beltc/runtime/parallel.hpp"
#include "beltc/runtime/progress.hpp"
#include "beltc/runtime/summary_json.hpp"

namespace beltc::rt {

std::string seriesFileName(const AnalysisSpec& analysis, double crankSpeed) {
  return analysis.name + "-" + speedLabel(crankSpeed) + "rpm.csv";
}

std::vector<std::string> runWarnings(const std::vector<OutputColumn>& columns,
                                     const std::vector<ColumnStatistics>& statistics,
                                     double crankSpeed) {
  std::vector<std::string> warnings;
  if (crankSpeed > kFastestEngine)
    warnings.push_back("a crank speed of " + formatRpm(crankSpeed) +
                       " rpm is beyond any engine (road engines reach about 9 000 rpm and racing "
                       "engines 20 000 rpm)");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const ColumnStatistics& s = statistics[i];
    if (!columns[i].whenZeroThroughout.empty() && s.samples > 0 && s.min == 0 && s.max == 0)
      warnings.push_back(columns[i].whenZeroThroughout);
    if (!columns[i].whenBelowOne.empty() && s.samples > 0 && s.min < 1) {
      std::string w = columns[i].whenBelowOne;
      if (const std::size_t at = w.find("{least}"); at != std::string::npos)
        w.replace(at, 7, formatShort(s.min, 3));
      warnings.push_back(std::move(w));
    }
    if (!columns[i].whenNotZero.empty() && s.samples > 0 && (s.min != 0 || s.max != 0)) {
      std::string w = columns[i].whenNotZero;
      if (const std::size_t at = w.find("{fraction}"); at != std::string::npos)
        w.replace(at, 10, formatShort(100 * s.mean(), 3) + " %");
      warnings.push_back(std::move(w));
    }
  }
  return warnings;
}

namespace {
std::string joinWarnings(const std::vector<std::string>& warnings) {
  std::string text;
  for (const std::string& w : warnings) text += (text.empty() ? "" : "; ") + w;
  return text;
}

std::string progressLine(const OperatingPointResult& r) {
  char line[160];
  std::snprintf(line, sizeof line, "%ld steps (%ld rejected), %ld events, %.3f s",
                r.simulation.stats.steps, r.simulation.stats.rejectedSteps, r.simulation.events,
                r.wallSeconds);
  return line;
}

struct OperatingPoint {
  const AnalysisSpec* analysis;
  double speed;  // rad/s
};

std::string pointLabel(const OperatingPoint& p) {
  return p.analysis->name + " at " + speedLabel(p.speed) + " rpm";
}
}  // namespace

int runAnalyses(std::string_view modelName, const std::vector<OutputColumn>& columns,
                const std::vector<AnalysisSpec>& analyses, const RunOptions& options,
                ResultsDirectory& directory, const RunnerFactory& makeRunner, int maxWorkers) {
  std::vector<std::string> seriesHeader = {"time [s]"};
  for (const OutputColumn& c : columns) seriesHeader.push_back(c.name + " [" + c.unit + "]");
  std::vector<OperatingPoint> points;
  std::vector<TableTask> tasks;
  for (const AnalysisSpec& analysis : analyses) {
    if (!options.onlyAnalysis.empty() && analysis.name != options.onlyAnalysis) continue;
    for (const double speed : analysis.speeds) {
      points.push_back({&analysis, speed});
      tasks.push_back({analysis.name + " " + speedLabel(speed),
                       options.writeSeries ? seriesFileName(analysis, speed) : std::string(),
                       seriesHeader});
    }
  }
  const int workers = workerCount(options.jobs, points.size(), maxWorkers);
  std::vector<OperatingPointRunner> runners;
  for (int w = 0; w < workers; ++w) runners.push_back(makeRunner());

  const auto run = [&](std::size_t k, int worker, CsvWriter* series) {
    const OperatingPoint& p = points[k];
    OperatingPointResult r;
    try {
      r = runners[static_cast<std::size_t>(worker)](*p.analysis, p.speed, series);
    } catch (...) {
      r = {};
      r.ok = false;
      r.message = internalError();
    }
    TaskOutcome o;
    o.interrupted = r.simulation.interrupted;
    o.cells = {p.analysis->name, speedLabel(p.speed), r.ok ? std::string("ok") : "failed: " + r.message};
    const std::vector<std::string> values =
        r.ok ? summaryCells(columns, r.statistics) : emptySummaryCells(columns);
    o.cells.insert(o.cells.end(), values.begin(), values.end());
    o.cells.push_back(joinWarnings(r.warnings));
    o.progress = r.ok ? progressLine(r) : std::string();
    o.run = {std::to_string(r.simulation.stats.steps),
             std::to_string(r.simulation.stats.rejectedSteps), std::to_string(r.simulation.events),
             formatShort(r.wallSeconds, 4)};
    return o;
  };
  int failures = 0;
  const auto report = [&](std::size_t k, const TaskOutcome& o) {
    const std::string& status = o.cells[2];
    if (status.starts_with("failed: ")) {
      ++failures;
      std::cerr << "error: " << modelName << ": " << pointLabel(points[k]) << ": "
                << status.substr(8) << "\n";
    } else if (!options.quiet) {
      std::cout << pointLabel(points[k]) << ": " << (o.resumed ? "resumed" : o.progress) << "\n"
                << std::flush;
    }
    if (!o.cells.back().empty())
      std::cerr << "warning: " << modelName << ": " << pointLabel(points[k]) << ": "
                << o.cells.back() << "\n";
  };
  const auto notRun = [&](std::size_t k) {
    std::vector<std::string> cells = {points[k].analysis->name, speedLabel(points[k].speed),
                                      "not run (interrupted)"};
    const std::vector<std::string> values = emptySummaryCells(columns);
    cells.insert(cells.end(), values.begin(), values.end());
    cells.push_back("");
    return cells;
  };
  std::vector<std::string> header = summaryHeader(columns);
  header.push_back("warnings");
  std::vector<std::size_t> interrupted;
  std::vector<TaskOutcome> outcomes;
  const int written = runTable(directory, "summary.csv", header, tasks, workers, run, report,
                               notRun, interrupted, &outcomes,
                               progressWanted(options.quiet) ? "operating points" : nullptr);
  if (written == 1) return 1;
  std::vector<SummaryPoint> summary;
  for (std::size_t k = 0; k < points.size(); ++k)
    summary.push_back({points[k].analysis, points[k].speed, tasks[k].seriesFile, &outcomes[k]});
  if (std::string error; !writeSummaryJson(directory, options, columns, analyses, summary, error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  if (!interrupted.empty()) {
    std::string list;
    for (std::size_t i = 0; i < interrupted.size() && i < 3; ++i)
      list += (i ? ", " : "") + pointLabel(points[interrupted[i]]);
    if (interrupted.size() > 3) list += " and " + std::to_string(interrupted.size() - 3) + " more";
    std::cerr << modelName << ": interrupted by " << signalName(stopSignal()) << ": "
              << interrupted.size() << " of " << points.size()
              << " operating points not run (" << list << "); summary.csv says which\n";
    return written;
  }
  return failures ? 2 : 0;
}

}  // namespace beltc::rt
