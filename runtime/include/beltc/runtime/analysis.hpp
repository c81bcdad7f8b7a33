// Analyses (physics.md §10): for each operating point, start from the static
// equilibrium under mean loads, integrate until periodic (settling), record a
// whole number of engine cycles with equidistant output, and summarise.
// Written once for every model type (generated or interpreted).
#pragma once

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <string_view>
#include <vector>

#include "beltc/runtime/hybrid.hpp"
#include "beltc/runtime/integrators/bulirsch_stoer.hpp"
#include "beltc/runtime/integrators/cvode.hpp"
#include "beltc/runtime/integrators/dormand_prince.hpp"
#include "beltc/runtime/linear.hpp"
#include "beltc/runtime/model.hpp"
#include "beltc/runtime/output.hpp"
#include "beltc/runtime/results_directory.hpp"
#include "beltc/runtime/sources.hpp"

namespace beltc::rt {

struct RunOptions {
  std::string outputDirectory = "results";
  bool writeSeries = true;   // the time series per operating point
  std::string onlyAnalysis;  // empty: all
  bool quiet = false;
  // Operating points simulated at once, each by its own copy of the model
  // (they are independent runs); 0: one per processor the process may use. The files and
  // messages are the same, in the same order, whatever the number.
  int jobs = 0;
  // Keep the complete results of an earlier run of the same program and
  // settings in the output directory, and run only the rest.
  bool resume = false;
  // Write DIR/report.html once the run is done (report.hpp).
  bool report = false;
};

// The file of an operating point's time series: "<analysis>-<speed>rpm.csv".
std::string seriesFileName(const AnalysisSpec& analysis, double crankSpeed);

// The spans without force in state y, by name, comma-separated (empty: all
// taut), in the modes resetModes last set.
template <DriveModel M>
std::string slackSpans(M& model, const typename M::State& y) {
  std::vector<double> values(model.outputColumns().size());
  model.outputs(0.0, y, values.data());
  std::string slack;
  const auto& columns = model.outputColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& name = columns[i].name;
    if (name.size() > 6 && name.ends_with(".force") && values[i] <= 0)
      slack += (slack.empty() ? "" : ", ") + name.substr(0, name.size() - 6);
  }
  return slack;
}

// The static equilibrium (physics.md §2): the positions q with dq/dt = 0 at
// which the accelerations vanish under the mean loads, the crank held at its
// position at t = 0, arms without friction or end stops, check valves open
// (linear.hpp, solveNewton). Slack spans are allowed; an equilibrium that the
// geometry cannot reach (an arm beyond its stop: the tensioner would rest on
// it instead of tensioning the belt; a pulley in another) is reported.
// `solved`, if given, says whether Newton's method converged (false: y is
// no equilibrium; true with a message: one the drive cannot take).
template <DriveModel M>
bool staticEquilibrium(M& model, typename M::State& y, std::string& message,
                       bool* solved = nullptr) {
  const int n = model.coordinateCount();
  const int size = model.stateSize();
  using State = typename M::State;
  State dy(size);
  y.setZero(size);
  model.setStaticMode(true);
  State trial = y;
  const auto residual = [&](const std::vector<double>& q, std::vector<double>& r) {
    for (int i = 0; i < n; ++i) trial[i] = q[static_cast<std::size_t>(i)];
    model.resetModes(0.0, trial);
    model.rhs(0.0, trial, dy);
    r.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) r[static_cast<std::size_t>(i)] = dy[n + i];
    return true;
  };
  std::vector<double> q(static_cast<std::size_t>(n), 0.0);
  const NewtonResult newton = solveNewton(q, residual);
  for (int i = 0; i < n; ++i) y[i] = q[static_cast<std::size_t>(i)];
  bool ok = newton.converged;
  if (solved) *solved = newton.converged;
  if (!ok) {
    message =
        "Newton's method found no static equilibrium under the mean loads (" + newton.why + ")";
    if constexpr (requires { model.coordinateName(0); }) {
      if (newton.worstEquation >= 0)
        message += "; the balance of " + std::string(model.coordinateName(newton.worstEquation)) +
                   " fails most";
    }
    model.resetModes(0.0, y);
    const std::string slack = slackSpans(model, y);
    if (!slack.empty())
      message += "; the belt goes slack in " + slack +
                 " (is the installation tension too low for the load torques?)";
  } else {
    model.resetModes(0.0, y);
    message = model.infeasibility(0.0, y);
    ok = message.empty();
  }
  model.setStaticMode(false);
  for (int i = n; i < size; ++i) y[i] = 0;
  model.resetModes(0.0, y);
  return ok;
}

struct OperatingPointResult {
  bool ok = true;
  std::string message;
  // What makes an `ok` doubtful: a span slack, or a hub unloaded, throughout
  // the recording; a speed beyond any engine.
  std::vector<std::string> warnings;
  std::vector<ColumnStatistics> statistics;
  SimulationResult simulation;
  double wallSeconds = 0;
};

// The warnings of an operating point that ran (OperatingPointResult::warnings).
std::vector<std::string> runWarnings(const std::vector<OutputColumn>& columns,
                                     const std::vector<ColumnStatistics>& statistics,
                                     double crankSpeed);

// Simulates one operating point; writes its time series if `series` is open.
template <DriveModel M>
OperatingPointResult runOperatingPoint(M& model, const AnalysisSpec& analysis, double crankSpeed,
                                       CsvWriter* series) {
  const auto start = std::chrono::steady_clock::now();
  OperatingPointResult result;
  model.setOperatingPoint(crankSpeed);
  // The model is reused for the next operating point: set either way.
  if constexpr (requires { model.setUniformCrank(true); })
    model.setUniformCrank(analysis.uniformCrank);
  typename M::State y(model.stateSize());
  if (!staticEquilibrium(model, y, result.message)) {
    result.ok = false;
    return result;
  }
  const double cycleTime = model.cycleAngle() / crankSpeed;
  const double settle = analysis.settleInCycles ? analysis.settle * cycleTime : analysis.settle;
  const double record = analysis.recordInCycles ? analysis.record * cycleTime : analysis.record;
  OutputGrid grid;
  grid.first = settle;
  grid.interval = analysis.outputInterval;
  grid.count = static_cast<long>(std::floor(record / analysis.outputInterval + 1e-9)) + 1;
  const double end = settle + record;

  const std::vector<OutputColumn>& columns = model.outputColumns();
  result.statistics.assign(columns.size(), ColumnStatistics{});
  std::vector<double> row(columns.size() + 1);
  const auto observe = [&](double t, const typename M::State& state) {
    model.outputs(t, state, row.data() + 1);
    row[0] = t;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      row[i + 1] *= columns[i].scale;
      result.statistics[i].add(t, row[i + 1]);
    }
    if (series) series->row(row.data(), row.size());
  };
  // The statistics cover the recording window to its very end (a whole
  // number of engine cycles when `record` is in cycles) also where the output
  // interval does not divide it: the end state is added to them, not to the
  // time series.
  const auto closeWindow = [&](const auto& integrator) {
    if (!result.simulation.ok || grid.count < 1) return;
    const double lastSample = grid.first + static_cast<double>(grid.count - 1) * grid.interval;
    if (!(end - lastSample > 1e-9 * grid.interval)) return;
    model.outputs(end, integrator.currentState(), row.data() + 1);
    for (std::size_t i = 0; i < columns.size(); ++i)
      result.statistics[i].add(end, row[i + 1] * columns[i].scale);
  };
  Tolerances tolerances;
  tolerances.rtol = analysis.relativeTolerance;
  tolerances.atol = analysis.absoluteTolerance;
  // Only the integrators the model's analyses use are compiled in.
  constexpr IntegratorSet available = integratorsOf<M>();
  result.simulation.ok = false;
  result.simulation.message =
      "this program was generated without the integrator the analysis names";
  switch (analysis.integrator) {
    case IntegratorKind::DormandPrince:
      if constexpr (available.dormandPrince) {
        DormandPrince54<M> integrator(model, tolerances);
        result.simulation = simulate(integrator, model, 0.0, y, end, grid, observe);
        closeWindow(integrator);
      }
      break;
    case IntegratorKind::BulirschStoer:
      if constexpr (available.bulirschStoer) {
        BulirschStoer<M> integrator(model, tolerances);
        result.simulation = simulate(integrator, model, 0.0, y, end, grid, observe);
        closeWindow(integrator);
      }
      break;
    case IntegratorKind::Cvode:
      if constexpr (available.cvode) {
        Cvode<M> integrator(model, tolerances);
        result.simulation = simulate(integrator, model, 0.0, y, end, grid, observe);
        closeWindow(integrator);
      }
      break;
  }
  result.ok = result.simulation.ok;
  if (!result.ok) result.message = result.simulation.message;
  // A failure of the integration (not the model's own halt, which says
  // where) is the analysis': its place in the drive file comes first.
  if constexpr (requires { model.sources(); }) {
    if (!result.ok && !result.simulation.halted && !result.simulation.interrupted)
      result.message = located(model.sources(), analysis.source, result.message);
  }
  if (result.ok) result.warnings = runWarnings(columns, result.statistics, crankSpeed);
  result.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// Simulates one operating point of an analysis, writing its time series to
// `series` when that is open.
using OperatingPointRunner =
    std::function<OperatingPointResult(const AnalysisSpec&, double crankSpeed, CsvWriter* series)>;
// Makes the runner of one worker, with a model of its own; called on the
// calling thread, once per worker, before any runs.
using RunnerFactory = std::function<OperatingPointRunner()>;

// Runs the analyses' operating points, each from its own static equilibrium,
// on up to `maxWorkers` (and options.jobs) threads, and writes summary.csv
// row by row in the order of the analyses, into `directory`; returns 0 if
// every operating point succeeded, 2 if some failed (their errors are on
// stderr and in summary.csv), 1 if the output cannot be written, 128 + the
// signal if the run was asked to stop. Not a template: it lives in the
// runtime library.
int runAnalyses(std::string_view modelName, const std::vector<OutputColumn>& columns,
                const std::vector<AnalysisSpec>& analyses, const RunOptions& options,
                ResultsDirectory& directory, const RunnerFactory& makeRunner, int maxWorkers);

// A copyable model runs on several threads, a copy each; any other on one.
template <DriveModel M>
int runAnalyses(M& model, const std::vector<AnalysisSpec>& analyses, const RunOptions& options,
                ResultsDirectory& directory) {
  const auto runnerOn = [](M& m) {
    return OperatingPointRunner([&m](const AnalysisSpec& a, double crankSpeed, CsvWriter* series) {
      return runOperatingPoint(m, a, crankSpeed, series);
    });
  };
  if constexpr (std::is_copy_constructible_v<M>) {
    std::vector<std::unique_ptr<M>> copies;  // for the workers after the first
    bool first = true;
    return runAnalyses(
        model.name(), model.outputColumns(), analyses, options, directory,
        [&] {
          if (std::exchange(first, false)) return runnerOn(model);
          copies.push_back(std::make_unique<M>(model));
          return runnerOn(*copies.back());
        },
        std::numeric_limits<int>::max());
  } else {
    return runAnalyses(model.name(), model.outputColumns(), analyses, options, directory,
                       [&] { return runnerOn(model); }, 1);
  }
}

}  // namespace beltc::rt
