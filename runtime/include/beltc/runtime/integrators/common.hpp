// Shared vocabulary of the integrators: tolerances, step status, statistics, the weighted
// error norm, the starting step size heuristic, and the bookkeeping every integrator keeps.
//
// Every reduction here is an explicit loop in index order. The generated programs use
// Eigen::Matrix<double, N, 1> and the interpreter Eigen::VectorXd; Eigen's own reductions
// (norm(), sum()) may split the sum into SIMD packets differently for the two, and the
// differential tests compare both to round-off, so the order of additions is fixed here.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "beltc/runtime/format.hpp"

namespace beltc::rt {

// rtol/atol enter the error norm through sc_i = atol + rtol * max(|y0_i|, |y1_i|)
// (HNW I, II.4); a step is accepted when the RMS of error_i / sc_i is <= 1.
struct Tolerances {
  double rtol = 1e-6;
  double atol = 1e-9;
  double initialStep = 0.0;    // 0: choose automatically (HNW I, II.4 starting step algorithm)
  double maxStep = 0.0;        // 0: unlimited
  long maxSteps = 10'000'000;  // accepted plus rejected steps, summed over all restarts
};

enum class StepStatus { Ok, Failed };

struct IntegratorStats {
  long steps = 0;           // accepted steps
  long rejectedSteps = 0;   // error test failures (and, for CVODE, nonlinear solver failures)
  long rhsEvaluations = 0;  // calls of System::rhs, including those for Jacobians and step guesses
  long restarts = 0;        // calls of restart() after the first one
};

// Shortest text that reads back to the same double, for messages ("at t = 0.25").
inline std::string formatNumber(double value) {
  return roundTrip(value);
}

// Empty when the tolerances are usable, otherwise what is wrong with them.
inline std::string checkTolerances(const Tolerances& tol) {
  if (!(tol.rtol >= 0.0) || !(tol.atol >= 0.0) || !std::isfinite(tol.rtol) ||
      !std::isfinite(tol.atol)) {
    return "tolerances must be finite and non-negative (rtol = " + formatNumber(tol.rtol) +
           ", atol = " + formatNumber(tol.atol) + ")";
  }
  if (tol.atol == 0.0 && tol.rtol == 0.0) return "rtol and atol cannot both be zero";
  if (tol.atol == 0.0) {
    return "atol must be positive (a zero atol makes the error norm divide by zero where a "
           "state component vanishes)";
  }
  if (!(tol.initialStep >= 0.0) || !(tol.maxStep >= 0.0)) {
    return "initialStep and maxStep must be non-negative (0 means automatic / unlimited)";
  }
  if (tol.maxSteps <= 0) return "maxSteps must be positive";
  return {};
}

// What every integrator keeps the same way: its tolerances (checked once), the
// statistics, the error message of a failed step, and the time window of the
// last accepted step [previousTime(), currentTime()].
class IntegratorBookkeeping {
 public:
  double previousTime() const { return tPrevious_; }
  double currentTime() const { return t_; }
  const IntegratorStats& stats() const { return stats_; }
  const std::string& errorMessage() const { return errorMessage_; }

 protected:
  explicit IntegratorBookkeeping(Tolerances tolerances)
      : tol_(tolerances), configurationError_(checkTolerances(tolerances)) {}

  // The common part of restart(): a fresh start at t, no step yet.
  void beginRestart(double t) {
    if (started_) ++stats_.restarts;
    started_ = true;
    hasStep_ = false;
    t_ = tPrevious_ = t;
  }

  StepStatus fail(std::string message) {
    errorMessage_ = std::move(message);
    return StepStatus::Failed;
  }

  Tolerances tol_;
  std::string configurationError_;
  std::string errorMessage_;
  IntegratorStats stats_;
  bool started_ = false;
  bool hasStep_ = false;
  double t_ = 0.0, tPrevious_ = 0.0;
};

// RMS norm of Hairer (HNW I, II.4):
//   sqrt( (1/n) sum_i (error_i / sc_i)^2 ),  sc_i = atol + rtol * max(|y0_i|, |y1_i|).
// `error` may be an Eigen expression; it is read coefficient by coefficient.
template <class Error, class Start, class End>
double weightedRmsNorm(const Error& error, const Start& y0, const End& y1, const Tolerances& tol) {
  const Eigen::Index n = y0.size();
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double scale = tol.atol + tol.rtol * std::max(std::abs(y0[i]), std::abs(y1[i]));
    const double ratio = error[i] / scale;
    sum += ratio * ratio;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

// The size of a state vector, a constant when the type fixes it, so that the
// element-wise loops of the integrators have a compile-time trip count
// (unrolled and vectorised). Plain loops also compile much faster in the
// generated programs than Eigen expression templates do.
template <class Vector>
constexpr Eigen::Index sizeOf(const Vector& v) {
  if constexpr (Vector::SizeAtCompileTime != Eigen::Dynamic)
    return Vector::SizeAtCompileTime;
  else
    return v.size();
}

template <class Vector>
bool allFinite(const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// Starting step size, HNW I, II.4, "Automatic selection of the initial step size"
// (the algorithm of Gladwell, Shampine and Brankin): a step that would make an explicit
// Euler step's error 0.01 in the norm above, and the error of a method of `order` 0.01.
// Costs one rhs evaluation (counted in rhsCount). trialState/trialSlope are scratch.
template <class System, class State>
double startingStepSize(const System& system, double t, const State& y, const State& slope,
                        double tEnd, int order, const Tolerances& tol, State& trialState,
                        State& trialSlope, long& rhsCount) {
  const double span = std::abs(tEnd - t);
  double sizeOfState = weightedRmsNorm(y, y, y, tol);
  double sizeOfSlope = weightedRmsNorm(slope, y, y, tol);
  double firstGuess =
      (sizeOfState < 1e-5 || sizeOfSlope < 1e-5) ? 1e-6 : 0.01 * sizeOfState / sizeOfSlope;
  firstGuess = std::min(firstGuess, span);
  if (tol.maxStep > 0.0) firstGuess = std::min(firstGuess, tol.maxStep);

  trialState = y + firstGuess * slope;
  system.rhs(t + firstGuess, trialState, trialSlope);
  ++rhsCount;
  // Estimate of the second derivative's size from the change of the slope.
  const double curvature = weightedRmsNorm(trialSlope - slope, y, y, tol) / firstGuess;
  const double largest = std::max(sizeOfSlope, curvature);
  double secondGuess = (largest <= 1e-15) ? std::max(1e-6, firstGuess * 1e-3)
                                          : std::pow(0.01 / largest, 1.0 / (order + 1));
  if (!std::isfinite(secondGuess)) secondGuess = firstGuess;
  double step = std::min(100.0 * firstGuess, secondGuess);
  step = std::min(step, span);
  if (tol.maxStep > 0.0) step = std::min(step, tol.maxStep);
  return step;
}

// Smallest step still distinguishable from round-off near time t (HNW's codes stop when
// 0.1 |h| <= |t| * uround); the end time enters so that t = 0 is not a special case.
inline double smallestStep(double t, double tEnd) {
  return 10.0 * std::numeric_limits<double>::epsilon() *
         std::max({std::abs(t), std::abs(tEnd), std::numeric_limits<double>::min()});
}

// What the explicit integrators check before a step: why step(tEnd) cannot
// go on, or an empty string.
inline std::string stepPrecondition(double t, double tEnd, bool startIsFinite) {
  if (!(tEnd > t)) {
    return "step(tEnd) needs tEnd > current time (tEnd = " + formatNumber(tEnd) +
           ", t = " + formatNumber(t) + ")";
  }
  if (!startIsFinite) return "non-finite state or derivative at t = " + formatNumber(t);
  return {};
}

// The size of the next trial step from the step-size guess: at most maxStep,
// and stretched to land on tEnd rather than leave a sliver (Hairer's 1.01
// rule). `failure` says why no step can be tried: too many steps, or a step
// size below round-off (the rest of the way to tEnd may be tiny -- an event
// just before it -- and is taken).
struct TrialStep {
  double size = 0;
  bool reachesEnd = false;
  std::string failure;
};

inline TrialStep trialStep(double guess, double t, double tEnd, const Tolerances& tol,
                           const IntegratorStats& stats, bool lastFailureWasNonFinite) {
  TrialStep trial;
  if (stats.steps + stats.rejectedSteps >= tol.maxSteps) {
    trial.failure = "too many steps (maxSteps = " + std::to_string(tol.maxSteps) +
                    ") at t = " + formatNumber(t);
    return trial;
  }
  double h = guess;
  if (tol.maxStep > 0.0) h = std::min(h, tol.maxStep);
  trial.reachesEnd = t + 1.01 * h >= tEnd;
  if (trial.reachesEnd) h = tEnd - t;
  if (!trial.reachesEnd && !(h > smallestStep(t, tEnd))) {
    trial.failure =
        "step size underflow (h = " + formatNumber(h) + ") at t = " + formatNumber(t) +
        (lastFailureWasNonFinite ? "; the right-hand side returned non-finite values" : "");
  }
  trial.size = h;
  return trial;
}

}  // namespace beltc::rt
