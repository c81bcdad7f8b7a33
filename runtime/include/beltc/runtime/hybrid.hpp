// The hybrid-system driver: integrates a model with modes and events, locates the events
// (guard sign changes) on the integrator's dense output, applies the model's mode switch
// there, restarts the integrator, and delivers equidistant output from the dense output.
//
// A hybrid model is a System (State, stateSize(), rhs()) plus
//   int guardCount() const;
//   void guards(double t, const State& y, double* g) const;  // g_k >= 0: mode still valid
//   void switchModes(const std::vector<int>& firedGuards, double t, State& y);
//   std::string guardName(int k) const;
// A model without these members is simulated without events. A model may also have
//   std::string haltReason() const;  // non-empty: the last switch ends the simulation
// for events past which the model does not hold (an arm's pulley touching another pulley):
// after a switch that sets it, the simulation stops there with ok = false and the reason
// as its message.
//
// Event location, per accepted step [ta, tb]:
//  * the guards are sampled at ta + (tb - ta) s / (m + 1), s = 1..m+1 (m interior points,
//    EventOptions::interiorGuardSamples, default 3, or more: at least the degree of the
//    integrator's dense output polynomial), from the dense output, the last one the
//    step's end state; a crossing is g >= 0 at a sample and g < 0 at the next, so a guard
//    that dips below zero and comes back inside one step is caught when a sample lands in
//    the dip;
//  * in the first sample interval with a crossing, the earliest crossing of all guards is
//    bracketed by the Illinois variant of regula falsi (Dowell and Jarratt 1971; the
//    multi-function form follows CVODE's rootfinding, which chooses the secant point of
//    the guard predicted to cross first) down to a bracket [a, b] with
//    b - a <= 1e-12 * max(|ta|, |tb|, tb - ta) (EventOptions::relativeTimeTolerance), and
//    never below 4 ulp of t. Every guard negative at b fires; all of them crossed inside
//    (a, b], i.e. within the tolerance of the earliest crossing;
//  * the switch is applied at b, where the fired guards are strictly negative, so that a
//    new mode whose guard is the negation starts strictly inside its valid region;
//  * outputs at times <= b come from the old step's dense output, then the integrator is
//    restarted at b with the switched state.
// Before the first step and after every switch the guards are evaluated again; any guard
// < 0 fires at once (same time). More than maxSwitchesAtOneTime (50) switches at one instant,
// or more than maxEventsPerInterval located events within chatteringInterval, is reported as
// chattering (ok = false), naming the guard and the time.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "beltc/runtime/integrators/common.hpp"
#include "beltc/runtime/interrupt.hpp"
#include "beltc/runtime/progress.hpp"

namespace beltc::rt {

// Output times first + k * interval, k = 0..count-1, computed by multiplication.
struct OutputGrid {
  double first = 0;
  double interval = 0;
  long count = 0;
};

struct SimulationResult {
  bool ok = true;
  std::string message;     // why the simulation stopped early (empty when ok)
  double timeReached = 0;  // tEnd when ok; otherwise the last time the solution is valid at
  long events = 0;         // mode switches applied (calls of switchModes)
  IntegratorStats stats;
  bool interrupted = false;  // stopped because the run was asked to stop (interrupt.hpp)
  bool halted = false;       // ended by the model (its haltReason(), which says where)
};

struct EventOptions {
  int interiorGuardSamples = 3;          // guard samples inside each step, besides its end
  int maxSwitchesAtOneTime = 50;         // switches at a single instant before "chattering"
  long maxEventsPerInterval = 100;       // located events within chatteringInterval ...
  double chatteringInterval = 0.0;       // ... 0: 1e-9 * max(|t0|, |tEnd|, tEnd - t0)
  double relativeTimeTolerance = 1e-12;  // event location, relative to the step's time scale
};

template <class Model>
concept HybridModel = requires(Model& model, const Model& view, double t,
                               const typename Model::State& y, typename Model::State& state,
                               double* g, const std::vector<int>& fired) {
  { view.guardCount() } -> std::convertible_to<int>;
  view.guards(t, y, g);
  model.switchModes(fired, t, state);
  { view.guardName(0) } -> std::convertible_to<std::string>;
};

// A model that declares guards must provide all of the interface: otherwise a signature
// slip (a non-const guards(), say) would silently simulate without events.
template <class Model>
concept DeclaresGuards = requires(const Model& view) {
  view.guardCount();
};

namespace hybrid_detail {

// Walks the output grid; times within a few ulp outside [t0, tEnd] (the grid's
// multiplication may round past tEnd) are delivered with the state at t0 or tEnd.
class OutputCursor {
 public:
  OutputCursor(const OutputGrid& grid, double t0, double tEnd)
      : grid_(grid),
        slack_(4.0 * std::numeric_limits<double>::epsilon() *
               std::max(std::abs(t0), std::abs(tEnd))),
        tEnd_(tEnd) {
    count_ = std::max(grid.count, 0L);
    next_ = 0;
    if (count_ > 0 && grid.interval > 0.0) {
      const double k = std::ceil((t0 - slack_ - grid.first) / grid.interval);
      next_ = static_cast<long>(std::clamp(k, 0.0, static_cast<double>(count_)));
      while (next_ > 0 && time(next_ - 1) >= t0 - slack_) --next_;
    }
    while (next_ < count_ && time(next_) < t0 - slack_) ++next_;
  }

  double time(long k) const { return grid_.first + static_cast<double>(k) * grid_.interval; }

  // Delivers every output time <= upTo (upTo >= tEnd means "to the end"), evaluating the
  // state with evaluate(t, state) at t clamped to [low, high].
  template <class State, class Evaluate, class Observer>
  void deliver(double upTo, double low, double high, State& state, Evaluate&& evaluate,
               Observer& observe) {
    if (upTo >= tEnd_) upTo = tEnd_ + slack_;
    while (next_ < count_) {
      const double t = time(next_);
      if (t > upTo) break;
      evaluate(std::clamp(t, low, high), state);
      observe(t, static_cast<const State&>(state));
      ++next_;
    }
  }

 private:
  OutputGrid grid_;
  double slack_;
  double tEnd_;
  long count_ = 0;
  long next_ = 0;
};

// Guard bookkeeping, event location and chattering detection for one simulation.
template <class Model>
class EventMonitor {
 public:
  using State = typename Model::State;

  EventMonitor(Model& model, const State& y0, double t0, double tEnd, const EventOptions& options)
      : model_(model), options_(options), trialState_(y0) {
    if constexpr (HybridModel<Model>) guardCount_ = std::max(model.guardCount(), 0);
    left_.assign(guardCount_, 0.0);
    right_.assign(guardCount_, 0.0);
    trial_.assign(guardCount_, 0.0);
    fired_.reserve(guardCount_);
    chatteringInterval_ = options.chatteringInterval > 0.0
                              ? options.chatteringInterval
                              : 1e-9 * std::max({std::abs(t0), std::abs(tEnd), tEnd - t0});
  }

  bool active() const { return guardCount_ > 0; }
  long events() const { return events_; }
  const std::string& message() const { return message_; }
  bool halted() const { return halted_; }  // the failure is the model's halt

  // Evaluates the guards at (t, y) and switches while any is negative (same instant).
  // `switches` counts the switches already made at t. False on chattering.
  bool settle(double t, State& y, int switches) {
    if (!active()) return true;
    for (;;) {
      if (!evaluate(t, y, left_)) return false;
      fired_.clear();
      for (int k = 0; k < guardCount_; ++k) {
        if (left_[k] < 0.0) fired_.push_back(k);
      }
      if (fired_.empty()) return true;
      if (switches >= options_.maxSwitchesAtOneTime) {
        return failure("chattering: guard " + name(fired_.front()) + " still fires after " +
                       std::to_string(switches) + " mode switches at t = " + formatNumber(t));
      }
      if (!applySwitch(t, y)) return false;
      ++switches;
    }
  }

  enum class Search { None, Event, Failed };

  // Looks for the earliest guard crossing in the integrator's last step [ta, tb]; on Event,
  // eventTime() is the switch time and the fired guards are recorded.
  template <class Integrator>
  Search locate(const Integrator& integrator, double ta, double tb) {
    // At least as many samples as the dense output's polynomial degree, which
    // bounds the number of times a guard can change direction within the step
    // (a high-order extrapolation step is long and needs more than a Runge-Kutta one).
    int intervals = std::max(options_.interiorGuardSamples, 0) + 1;
    if constexpr (requires { integrator.denseOutputDegree(); })
      intervals = std::max(intervals, integrator.denseOutputDegree());
    double sampleLeft = ta;
    for (int s = 1; s <= intervals; ++s) {
      const bool atEnd = s == intervals;
      const double ts = atEnd ? tb : ta + (tb - ta) * (static_cast<double>(s) / intervals);
      if (!atEnd) integrator.denseOutput(ts, trialState_);
      if (!evaluate(ts, atEnd ? integrator.currentState() : trialState_, right_)) {
        return Search::Failed;
      }
      if (crosses(left_, right_)) {
        refine(integrator, sampleLeft, ts, ta, tb);
        return Search::Event;
      }
      std::swap(left_, right_);
      sampleLeft = ts;
    }
    return Search::None;  // left_ now holds the guards at tb, the next step's start
  }

  double eventTime() const { return eventTime_; }

  // Applies the located event at eventTime() to y (the state there) and settles.
  bool switchAtEvent(State& y) {
    const double t = eventTime_;
    if (clusterCount_ > 0 && t - clusterStart_ <= chatteringInterval_) {
      ++clusterCount_;
    } else {
      clusterStart_ = t;
      clusterCount_ = 1;
    }
    if (clusterCount_ > options_.maxEventsPerInterval) {
      return failure("chattering: more than " + std::to_string(options_.maxEventsPerInterval) +
                     " events within " + formatShort(chatteringInterval_) +
                     " s, the last of them guard " + name(fired_.front()) +
                     " at t = " + formatNumber(t));
    }
    if (!applySwitch(t, y)) return false;
    return settle(t, y, 1);
  }

 private:
  template <class Integrator>
  void refine(const Integrator& integrator, double a, double b, double ta, double tb) {
    // Working copies: fa/fb carry Illinois' halved values, whose signs stay the true ones.
    std::vector<double>& fa = left_;
    std::vector<double>& fb = right_;
    const double scale = std::max({std::abs(ta), std::abs(tb), tb - ta});
    const double tolerance =
        std::max(options_.relativeTimeTolerance * scale,
                 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)));
    int lastMoved = 0;  // -1: b moved last, +1: a moved last
    for (int iteration = 0; iteration < 200 && b - a > tolerance; ++iteration) {
      double c = std::numeric_limits<double>::infinity();
      if (iteration < 60) {
        for (int k = 0; k < guardCount_; ++k) {
          if (fb[k] < 0.0) c = std::min(c, b - fb[k] * (b - a) / (fb[k] - fa[k]));
        }
      }
      if (!std::isfinite(c)) c = 0.5 * (a + b);  // bisection as the last resort
      c = std::clamp(c, a + 0.5 * tolerance, b - 0.5 * tolerance);
      integrator.denseOutput(c, trialState_);
      evaluateUnchecked(c, trialState_, trial_);
      if (crosses(fa, trial_)) {
        std::swap(fb, trial_);
        b = c;
        if (lastMoved == -1) {
          for (double& value : fa) value *= 0.5;
        }
        lastMoved = -1;
      } else {
        std::swap(fa, trial_);
        a = c;
        if (lastMoved == +1) {
          for (double& value : fb) value *= 0.5;
        }
        lastMoved = +1;
      }
    }
    eventTime_ = b;
    fired_.clear();
    for (int k = 0; k < guardCount_; ++k) {
      if (fb[k] < 0.0) fired_.push_back(k);
    }
  }

  // Any guard >= 0 (or halved, same sign) at the left and < 0 at the right?
  bool crosses(const std::vector<double>& left, const std::vector<double>& right) const {
    for (int k = 0; k < guardCount_; ++k) {
      if (left[k] >= 0.0 && right[k] < 0.0) return true;
    }
    return false;
  }

  bool evaluate(double t, const State& y, std::vector<double>& g) {
    evaluateUnchecked(t, y, g);
    for (int k = 0; k < guardCount_; ++k) {
      if (!std::isfinite(g[k])) {
        return failure("guard " + name(k) + " is not finite at t = " + formatNumber(t));
      }
    }
    return true;
  }

  void evaluateUnchecked(double t, const State& y, std::vector<double>& g) const {
    if constexpr (HybridModel<Model>) model_.guards(t, y, g.data());
  }

  // False when the switch halts the simulation (the model's haltReason()).
  bool applySwitch(double t, State& y) {
    if constexpr (HybridModel<Model>) model_.switchModes(fired_, t, y);
    ++events_;
    if constexpr (requires(const Model& m) {
                    { m.haltReason() } -> std::convertible_to<std::string>;
                  }) {
      if (std::string why = model_.haltReason(); !why.empty()) {
        halted_ = true;
        return failure(std::move(why));
      }
    }
    return true;
  }

  // The guard as messages name it: 'its name', and where its element is
  // declared if the model says (a drive's: "'T: comes to rest' (x.belt:12:3)").
  std::string name(int k) const {
    if constexpr (requires { model_.guardPlace(k); }) {
      const std::string place = model_.guardPlace(k);  // empty: a span's (by the route)
      if (!place.empty()) return "'" + model_.guardName(k) + "' (" + place + ")";
    }
    if constexpr (HybridModel<Model>) return "'" + model_.guardName(k) + "'";
    return "'" + std::to_string(k) + "'";
  }

  bool failure(std::string message) {
    message_ = std::move(message);
    return false;
  }

  Model& model_;
  bool halted_ = false;
  EventOptions options_;
  int guardCount_ = 0;
  std::vector<double> left_, right_, trial_;  // guards at the left sample, right sample, trial
  std::vector<int> fired_;
  State trialState_;
  double eventTime_ = 0.0;
  double chatteringInterval_ = 0.0;
  double clusterStart_ = 0.0;
  long clusterCount_ = 0;
  long events_ = 0;
  std::string message_;
};

}  // namespace hybrid_detail

// Integrates from (t0, y0) to tEnd, calling observe(t, y) at every output time in
// [t0, tEnd] in increasing order (from the dense output), locating events on the dense
// output and restarting the integrator after each switch. `integrator` must have been
// constructed on `model` (it calls model.rhs, which sees the mode switches).
// The observed state at t0 is the one after any switches that fire at t0.
template <class Integrator, class Hybrid, class Observer>
SimulationResult simulate(Integrator& integrator, Hybrid& model, double t0,
                          typename Hybrid::State y0, double tEnd, const OutputGrid& grid,
                          Observer&& observe, const EventOptions& options = {}) {
  static_assert(HybridModel<Hybrid> || !DeclaresGuards<Hybrid>,
                "the model has guardCount() but not the whole hybrid interface: guards(double, "
                "const State&, double*) const, switchModes(const std::vector<int>&, double, "
                "State&), guardName(int) const");
  using State = typename Hybrid::State;
  SimulationResult result;
  result.timeReached = t0;
  hybrid_detail::EventMonitor<Hybrid> monitor(model, y0, t0, tEnd, options);
  auto finish = [&](bool ok, std::string message, double timeReached) {
    result.ok = ok;
    result.message = std::move(message);
    result.timeReached = timeReached;
    result.halted = !ok && monitor.halted();
    result.events = monitor.events();
    result.stats = integrator.stats();
    return result;
  };
  if (!std::isfinite(t0) || !std::isfinite(tEnd) || tEnd < t0) {
    return finish(false,
                  "simulate needs finite t0 <= tEnd (t0 = " + formatNumber(t0) +
                      ", tEnd = " + formatNumber(tEnd) + ")",
                  t0);
  }
  if (grid.count > 1 && !(grid.interval > 0.0)) {
    return finish(false,
                  "the output interval must be positive (" + formatNumber(grid.interval) + ")", t0);
  }
  if (y0.size() != model.stateSize()) {
    return finish(false,
                  "initial state has " + std::to_string(y0.size()) + " components, the model " +
                      std::to_string(model.stateSize()),
                  t0);
  }

  hybrid_detail::OutputCursor outputs(grid, t0, tEnd);
  State y = std::move(y0);
  State yOutput = y;
  double t = t0;
  if (!monitor.settle(t, y, 0)) return finish(false, monitor.message(), t);
  auto initial = [&](double, State& out) { out = y; };
  outputs.deliver(t0, t0, t0, yOutput, initial, observe);
  auto dense = [&](double s, State& out) { integrator.denseOutput(s, out); };

  integrator.restart(t, y);
  // Closer to tEnd than this, the state at t is the state at tEnd (CVODE refuses to start a
  // step over a few ulp).
  const double negligible =
      16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t0), std::abs(tEnd));
  progress::span(t0, tEnd);
  while (t < tEnd) {
    progress::at(t);
    if (stopSignal()) {
      result.interrupted = true;
      return finish(false, std::string("interrupted by ") + signalName(stopSignal()), t);
    }
    if (tEnd - t <= negligible) {
      outputs.deliver(tEnd, t, t, yOutput, dense, observe);
      t = tEnd;
      break;
    }
    if (integrator.step(tEnd) != StepStatus::Ok) {
      return finish(false, integrator.errorMessage(), integrator.currentTime());
    }
    const double ta = integrator.previousTime();
    const double tb = integrator.currentTime();
    if (monitor.active()) {
      const auto search = monitor.locate(integrator, ta, tb);
      if (search == hybrid_detail::EventMonitor<Hybrid>::Search::Failed) {
        return finish(false, monitor.message(), ta);
      }
      if (search == hybrid_detail::EventMonitor<Hybrid>::Search::Event) {
        const double tEvent = monitor.eventTime();
        outputs.deliver(tEvent, ta, tb, yOutput, dense, observe);
        integrator.denseOutput(tEvent, y);
        if (!monitor.switchAtEvent(y)) return finish(false, monitor.message(), tEvent);
        integrator.restart(tEvent, y);
        t = tEvent;
        continue;
      }
    }
    outputs.deliver(tb, ta, tb, yOutput, dense, observe);
    t = tb;
  }
  return finish(true, {}, t);
}

}  // namespace beltc::rt
