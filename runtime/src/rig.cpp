#include "beltc/runtime/rig.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/interrupt.hpp"
#include "beltc/runtime/parallel.hpp"

namespace beltc::rt {

RigMotion rigMotion(const TensionerParameters& t, double direction, double amplitude, double omega,
                    double time) {
  RigMotion m;
  const double phase = omega * time;
  m.displacement = amplitude * std::sin(phase);
  const double velocity = amplitude * omega * std::cos(phase);
  const double acceleration = -amplitude * omega * omega * std::sin(phase);
  // L cos(angle - axis) = L cos(nominal - axis) + s, on the branch of the
  // nominal angle.
  const double offset = t.nominalAngle - direction;
  double c = std::cos(offset) + m.displacement / t.armLength;
  c = c > 1 ? 1 : (c < -1 ? -1 : c);
  const double relative = std::sin(offset) >= 0 ? std::acos(c) : -std::acos(c);
  // The same turn as the nominal angle (angles differing by whole turns).
  const double turns = std::round((t.nominalAngle - direction - relative) / (2 * std::numbers::pi));
  m.angle = direction + relative + turns * 2 * std::numbers::pi;
  m.leverage = -t.armLength * std::sin(relative);
  m.rate = velocity / m.leverage;
  m.acceleration = (acceleration + t.armLength * std::cos(relative) * m.rate * m.rate) / m.leverage;
  return m;
}

RigForces rigForces(const TensionerParameters& t, const RigMotion& m, ValveMode valve,
                    double hydraulicForce) {
  RigForces f{0, 0, 0, ArmMode::SlidingIn};
  const double stop =
      t.hasStops ? stopTorque(t.stops, stopModeOf(t.stops, m.angle), m.angle, m.rate) : 0.0;
  double torque = 0;
  if (t.hydraulic) {
    const StrutGeometry strut = strutGeometry(t.pivot, t.strutAttachment, m.angle, t.strutAnchor);
    f.hydraulicForce = valve == ValveMode::Closed ? hydraulicForce : 0.0;
    f.strutForce = strutSpringForce(t.strut, strut.length) + f.hydraulicForce;
    torque = armOtherTorque(0.0,
                            strutTorque(strutSpringForce(t.strut, strut.length), f.hydraulicForce,
                                        strut.lengthPerAngle),
                            stop);
  } else {
    const double other = armOtherTorque(
        0.0, springTorque(t.springTorque, t.springRate, t.intoBelt, m.angle, t.nominalAngle), stop);
    f.mode = modeOfRate(t.friction, t.intoBelt, m.rate, other);
    torque = other + frictionTorque(t.friction, f.mode, t.intoBelt, other);
  }
  // Virtual work: the arm's torque less its inertia, per unit of displacement.
  f.force = (torque - t.inertia * m.acceleration) / m.leverage;
  return f;
}

namespace {

// The hydraulic damper force as a hybrid system: its first-order equation
// (eqs 11-12) with the check valve as a mode; nothing to integrate for a
// mechanical tensioner.
class RigModel {
 public:
  using State = Eigen::Matrix<double, 1, 1>;

  RigModel(const TensionerParameters& t, double direction, double amplitude, double omega)
      : t_(t), direction_(direction), amplitude_(amplitude), omega_(omega) {}

  int stateSize() const { return 1; }
  void rhs(double time, const State& y, State& dy) const {
    dy[0] = t_.hydraulic ? hydraulicForceRate(t_.strut, valve_, y[0], lengthRate(time)) : 0.0;
  }
  int guardCount() const { return t_.hydraulic ? 1 : 0; }
  void guards(double time, const State& y, double* g) const {
    if (t_.hydraulic) g[0] = valveGuard(valve_, y[0], lengthRate(time));
  }
  void switchModes(const std::vector<int>&, double, State& y) {
    valve_ = switchValve(valve_);
    if (valve_ == ValveMode::Open) y[0] = 0.0;
  }
  std::string guardName(int) const { return valveGuardName(t_.name, valve_); }
  void start(double time) { valve_ = valveModeOf(0.0, lengthRate(time)); }
  ValveMode valve() const { return valve_; }
  RigMotion motion(double time) const {
    return rigMotion(t_, direction_, amplitude_, omega_, time);
  }

 private:
  double lengthRate(double time) const {
    const RigMotion m = motion(time);
    return strutGeometry(t_.pivot, t_.strutAttachment, m.angle, t_.strutAnchor).lengthPerAngle *
           m.rate;
  }

  const TensionerParameters& t_;
  double direction_, amplitude_, omega_;
  ValveMode valve_ = ValveMode::Open;
};

RigResult runCondition(const RigSpec& rig, double amplitude, double frequency, CsvWriter* series) {
  RigResult result;
  const double omega = 2 * std::numbers::pi * frequency;
  const double period = 1 / frequency;
  RigModel model(rig.tensioner, rig.direction, amplitude, omega);
  model.start(0.0);
  OutputGrid grid;
  grid.first = rig.settlePeriods * period;
  grid.interval = period / rig.samplesPerPeriod;
  grid.count = static_cast<long>(std::lround(rig.recordPeriods * rig.samplesPerPeriod)) + 1;
  const double end = grid.first + rig.recordPeriods * period;
  Tolerances tolerances;
  tolerances.rtol = rig.relativeTolerance;
  tolerances.atol = rig.absoluteTolerance;
  DormandPrince54<RigModel> integrator(model, tolerances);
  bool first = true;
  double lastForce = 0, lastDisplacement = 0;
  const bool hydraulic = rig.tensioner.hydraulic;
  const SimulationResult sim = simulate(
      integrator, model, 0.0, RigModel::State::Zero(), end, grid,
      [&](double time, const RigModel::State& y) {
        const RigMotion m = model.motion(time);
        const RigForces f = rigForces(rig.tensioner, m, model.valve(), y[0]);
        if (first) {
          result.forceMin = result.forceMax = f.force;
          result.strutForceMax = f.strutForce;
        } else {
          result.forceMin = std::fmin(result.forceMin, f.force);
          result.forceMax = std::fmax(result.forceMax, f.force);
          result.strutForceMax = std::fmax(result.strutForceMax, f.strutForce);
          // The rig pushes against the tensioner: its work is -F ds.
          result.loopWork -= 0.5 * (f.force + lastForce) * (m.displacement - lastDisplacement);
        }
        first = false;
        lastForce = f.force;
        lastDisplacement = m.displacement;
        if (series) {
          const double degrees = 180 / std::numbers::pi;
          std::vector<double> row = {time, 1e3 * m.displacement, f.force, m.angle * degrees};
          if (hydraulic) row.insert(row.end(), {f.strutForce, f.hydraulicForce});
          series->row(row.data(), row.size());
        }
      });
  result.ok = sim.ok;
  result.interrupted = sim.interrupted;
  result.message = sim.message;
  result.loopWork /= rig.recordPeriods;
  return result;
}

}  // namespace

std::vector<RigCondition> rigConditions(const std::vector<RigSpec>& rigs,
                                        const std::string& onlyRig) {
  std::vector<RigCondition> conditions;
  for (const RigSpec& rig : rigs) {
    if (!onlyRig.empty() && rig.name != onlyRig) continue;
    for (const double amplitude : rig.amplitudes)
      for (const double frequency : rig.frequencies)
        conditions.push_back({&rig, amplitude, frequency,
                              rig.name + "-" + decimalLabel(amplitude * 1e3) + "mm-" +
                                  decimalLabel(frequency) + "Hz.csv"});
  }
  return conditions;
}

int runRigs(const std::string& driveName, const std::vector<RigSpec>& rigs,
            const RunOptions& options, ResultsDirectory& directory) {
  const std::vector<RigCondition> conditions = rigConditions(rigs, options.onlyAnalysis);
  if (conditions.empty()) return 0;
  const auto label = [&](std::size_t k) {
    const RigCondition& c = conditions[k];
    return "rig " + c.rig->name + " at " + decimalLabel(c.amplitude * 1e3) + " mm, " +
           decimalLabel(c.frequency) + " Hz";
  };
  std::vector<TableTask> tasks;
  for (const RigCondition& c : conditions) {
    const std::string& t = c.rig->tensioner.name;
    std::vector<std::string> header = {"time [s]", t + ".displacement [mm]", t + ".force [N]",
                                       t + ".angle [deg]"};
    if (c.rig->tensioner.hydraulic)
      header.insert(header.end(), {t + ".strut_force [N]", t + ".hydraulic_force [N]"});
    tasks.push_back({c.file.substr(0, c.file.size() - 4), options.writeSeries ? c.file : "",
                     std::move(header)});
  }
  // Each condition is a run of its own (runCondition builds its model): they
  // run on several threads, their rows and messages are written in order.
  const auto run = [&](std::size_t k, int, CsvWriter* series) {
    const RigCondition& c = conditions[k];
    RigResult r;
    try {
      r = runCondition(*c.rig, c.amplitude, c.frequency, series);
    } catch (...) {
      r = {};
      r.ok = false;
      r.message = internalError();
    }
    TaskOutcome o;
    o.interrupted = r.interrupted;
    o.cells = {c.rig->name, c.rig->tensioner.name, decimalLabel(c.amplitude * 1e3),
               decimalLabel(c.frequency), r.ok ? std::string("ok") : "failed: " + r.message};
    if (r.ok)
      o.cells.insert(o.cells.end(), {roundTrip(r.forceMin), roundTrip(r.forceMax),
                                     roundTrip(r.loopWork),
                                     c.rig->tensioner.hydraulic ? roundTrip(r.strutForceMax)
                                                                : std::string()});
    else
      o.cells.insert(o.cells.end(), 4, std::string());
    o.progress = "force " + decimalLabel(r.forceMin) + " to " + decimalLabel(r.forceMax) + " N";
    return o;
  };
  int failures = 0;
  const auto report = [&](std::size_t k, const TaskOutcome& o) {
    const std::string& status = o.cells[4];
    if (status.starts_with("failed: ")) {
      ++failures;
      std::cerr << "error: " << driveName << ": " << label(k) << ": " << status.substr(8) << "\n";
    } else if (!options.quiet) {
      std::cout << label(k) << ": " << (o.resumed ? "resumed" : o.progress) << "\n";
    }
  };
  const auto notRun = [&](std::size_t k) {
    const RigCondition& c = conditions[k];
    std::vector<std::string> cells = {c.rig->name, c.rig->tensioner.name,
                                      decimalLabel(c.amplitude * 1e3), decimalLabel(c.frequency),
                                      "not run (interrupted)"};
    cells.insert(cells.end(), 4, std::string());
    return cells;
  };
  std::vector<std::size_t> interrupted;
  const int written = runTable(
      directory, "rigs.csv",
      {"rig", "tensioner", "amplitude [mm]", "frequency [Hz]", "status", "force.min [N]",
       "force.max [N]", "loop_work [J]", "strut_force.max [N]"},
      tasks, workerCount(options.jobs, conditions.size(), std::numeric_limits<int>::max()), run,
      report, notRun, interrupted);
  if (written == 1) return 1;
  if (!interrupted.empty()) {
    std::cerr << driveName << ": interrupted by " << signalName(stopSignal()) << ": "
              << interrupted.size() << " of " << conditions.size()
              << " rig conditions not run; rigs.csv says which\n";
    return written;
  }
  return failures ? 2 : 0;
}

}  // namespace beltc::rt
