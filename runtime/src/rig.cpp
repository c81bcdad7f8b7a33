#include "beltc/runtime/rig.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "beltc/runtime/format.hpp"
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
  if (series) series->flush();
  result.ok = sim.ok;
  result.message = sim.message;
  result.loopWork /= rig.recordPeriods;
  return result;
}

}  // namespace

int runRigs(const std::vector<RigSpec>& rigs, const RunOptions& options) {
  if (rigs.empty()) return 0;
  CsvWriter summary;
  if (!summary.openResults(
          options.outputDirectory, "rigs.csv",
          {"rig", "tensioner", "amplitude [mm]", "frequency [Hz]", "status", "force.min [N]",
           "force.max [N]", "loop_work [J]", "strut_force.max [N]"}))
    return 1;
  struct Condition {
    const RigSpec* rig;
    double amplitude, frequency;
    std::string label;       // "2mm-10Hz"
    std::string writeError;  // the loop file could not be opened: the run stops
    RigResult result;
  };
  std::vector<Condition> conditions;
  for (const RigSpec& rig : rigs) {
    if (!options.onlyAnalysis.empty() && rig.name != options.onlyAnalysis) continue;
    for (const double amplitude : rig.amplitudes)
      for (const double frequency : rig.frequencies)
        conditions.push_back({&rig, amplitude, frequency,
                              decimalLabel(amplitude * 1e3) + "mm-" + decimalLabel(frequency) + "Hz",
                              {}, {}});
  }
  // Each condition is a run of its own (runCondition builds its model):
  // they run on several threads, their rows and messages are written in order.
  const auto run = [&](std::size_t k, int) {
    Condition& c = conditions[k];
    const RigSpec& rig = *c.rig;
    try {
      const std::string& t = rig.tensioner.name;
      std::vector<std::string> header = {"time [s]", t + ".displacement [mm]", t + ".force [N]",
                                         t + ".angle [deg]"};
      if (rig.tensioner.hydraulic)
        header.insert(header.end(), {t + ".strut_force [N]", t + ".hydraulic_force [N]"});
      CsvWriter series;
      if (options.writeSeries &&
          !series.openResults(options.outputDirectory, rig.name + "-" + c.label + ".csv", header,
                              &c.writeError))
        return false;
      c.result = runCondition(rig, c.amplitude, c.frequency, options.writeSeries ? &series : nullptr);
    } catch (...) {
      c.result = {};
      c.result.ok = false;
      c.result.message = internalError();
    }
    return true;
  };
  int failures = 0;
  const auto commit = [&](std::size_t k) {
    const Condition& c = conditions[k];
    if (!c.writeError.empty()) {
      std::cerr << c.writeError;
      return false;
    }
    const RigSpec& rig = *c.rig;
    const RigResult& r = c.result;
    std::vector<std::string> cells = {rig.name, rig.tensioner.name, decimalLabel(c.amplitude * 1e3),
                                      decimalLabel(c.frequency),
                                      r.ok ? std::string("ok") : "failed: " + r.message};
    if (r.ok) {
      cells.insert(cells.end(),
                   {roundTrip(r.forceMin), roundTrip(r.forceMax), roundTrip(r.loopWork),
                    rig.tensioner.hydraulic ? roundTrip(r.strutForceMax) : std::string()});
    } else {
      cells.insert(cells.end(), 4, std::string());
      ++failures;
      std::cerr << "error: rig " << rig.name << " at " << decimalLabel(c.amplitude * 1e3)
                << " mm, " << decimalLabel(c.frequency) << " Hz: " << r.message << "\n";
    }
    summary.rawRow(cells);
    if (!options.quiet && r.ok)
      std::cout << "rig " << rig.name << " at " << decimalLabel(c.amplitude * 1e3) << " mm, "
                << decimalLabel(c.frequency) << " Hz: force " << decimalLabel(r.forceMin) << " to "
                << decimalLabel(r.forceMax) << " N\n";
    return true;
  };
  const int workers =
      workerCount(options.jobs, conditions.size(), std::numeric_limits<int>::max());
  if (!runInOrder(conditions.size(), workers, run, commit)) return 1;
  return failures ? 2 : 0;
}

}  // namespace beltc::rt
