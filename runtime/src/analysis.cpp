#include "beltc/runtime/analysis.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <stop_token>
#include <system_error>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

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
  } catch (const std::exception& e) {
    o.result = {};
    o.result.ok = false;
    o.result.message = std::string("internal error: ") + e.what();
  } catch (...) {
    o.result = {};
    o.result.ok = false;
    o.result.message = "internal error";
  }
  return o;
}

// The processors this process may run on (its affinity mask, which
// containers and `taskset` narrow), else what the library reports.
long processorCount() {
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

int workerCount(int jobs, int maxWorkers, std::size_t points) {
  const long wanted = jobs > 0 ? jobs : processorCount();
  return static_cast<int>(
      std::max(1L, std::min({wanted, static_cast<long>(maxWorkers), static_cast<long>(points)})));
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

  // One point after another on this thread.
  const auto oneAfterAnother = [&](const OperatingPointRunner& run) {
    for (const OperatingPoint& p : points) {
      const Outcome o = simulatePoint(p, options, seriesHeader, run);
      if (!o.writeError.empty()) {
        std::cerr << o.writeError;
        return 1;
      }
      record(p, o.result);
    }
    return failures ? 2 : 0;
  };
  const int workers = workerCount(options.jobs, maxWorkers, points.size());
  if (workers == 1) return oneAfterAnother(makeRunner());

  // Workers take the points in order; this thread writes each one's results
  // as soon as it and every point before it are done. A point whose time
  // series cannot be opened stops the others from taking new points.
  std::vector<OperatingPointRunner> runners;
  for (int w = 0; w < workers; ++w) runners.push_back(makeRunner());
  std::vector<std::optional<Outcome>> outcomes(points.size());
  std::mutex mutex;
  std::condition_variable done;
  std::atomic<std::size_t> next{0};
  const auto work = [&](const std::stop_token& stop, const OperatingPointRunner& run) {
    for (std::size_t k; !stop.stop_requested() && (k = next++) < points.size();) {
      Outcome o = simulatePoint(points[k], options, seriesHeader, run);
      if (!o.writeError.empty()) next = points.size();
      {
        const std::lock_guard<std::mutex> lock(mutex);
        outcomes[k] = std::move(o);
      }
      done.notify_one();
    }
  };
  // Joined (after a stop request) when this function is left, however.
  std::vector<std::jthread> threads;
  threads.reserve(runners.size());
  for (const OperatingPointRunner& run : runners) {
    // A thread that cannot be started (resources exhausted) leaves the
    // points to those that could.
    try {
      threads.emplace_back(work, std::cref(run));
    } catch (const std::system_error&) {
      break;
    }
  }
  if (threads.empty()) return oneAfterAnother(runners[0]);
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::unique_lock<std::mutex> lock(mutex);
    done.wait(lock, [&] { return outcomes[k].has_value(); });
    const Outcome o = std::move(*outcomes[k]);
    lock.unlock();
    if (!o.writeError.empty()) {
      std::cerr << o.writeError;
      return 1;
    }
    record(points[k], o.result);
  }
  return failures ? 2 : 0;
}

}  // namespace beltc::rt
