// Rotors, couplings and the one-way clutch (physics.md §5) against closed
// forms: a clutch free-wheeling under a prescribed pulley speed, two
// inertias on a spring-damper, the energy balance with clutch drag and
// spring damping, and what the overrunning alternator pulley does to the
// reference drive.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "compiler/results.hpp"
#include "interpreter/interpreted_model.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

using interp::InterpretedModel;
constexpr double kPi = std::numbers::pi;

using testing::compiledModel;

// A crank and an idler on the belt; `rest` adds rotors, couplings and an
// excitation.
std::string crankAndIdler(const std::string& crank, const std::string& rest) {
  return "drive Coupled {\n"
         "  belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }\n"
         "  pulley Crank { center = (0, 0) mm  radius = 80 mm  " +
         crank +
         " }\n"
         "  pulley Idler { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2 }\n"
         "  route Crank -> Idler\n" +
         rest + "}\n";
}

using testing::SwitchLog;

// (a) A one-way clutch from the crank, whose speed is prescribed
// (w_c = W + A W cos(W t + phi), order 1 of amplitude A, phi = 90 deg), to
// a flywheel of inertia J under a constant load L, without drag. While the
// clutch free-wheels nothing but the load acts on the flywheel: it
// decelerates at L / J, w(t) = w(t0) - (L / J)(t - t0) from the instant t0
// it overran. It engages again where the crank's speed meets that line:
// the located instant of the event is the root of w_c(t) = w(t).
TEST(Coupling, AFreeWheelingClutchDeceleratesAtLoadOverInertiaAndEngagesWhereTheSpeedsMeet) {
  const double W = 100, A = 2 * kPi / 180, phi = kPi / 2, J = 0.01, L = 1;
  const ir::Model ir = compiledModel(crankAndIdler(
      "driven by E",
      "  rotor Flywheel { inertia = 0.01 kg*m^2  load = 1 N*m }\n"
      "  clutch OWC { from = Crank  to = Flywheel  stiffness = 2e5 N*m/rad^1.5  exponent = 1.5 }\n"
      "  excitation E { order 1 { amplitude = 2 deg  phase = 90 deg } }\n"
      "  analysis Run { speed = 955 rpm }\n"));
  SwitchLog model(ir);
  model.setOperatingPoint(W);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  const int q = ir.coordinateCount;
  const int rate = q + ir.rotors[0].coordinate;
  const std::size_t crankColumn = testing::column(model, "Crank.speed");
  const std::size_t flywheelColumn = testing::column(model, "Flywheel.speed");
  const auto crankSpeed = [&](double t) { return W + A * W * std::cos(W * t + phi); };
  std::vector<double> times, crank, flywheel;
  std::vector<double> out(model.outputColumns().size());
  rt::DormandPrince54<SwitchLog> integrator(model, rt::Tolerances{1e-11, 1e-13});
  model.resetModes(0, y);
  const double end = 10 * 2 * kPi / W;  // ten crank turns
  const rt::SimulationResult result = rt::simulate(
      integrator, model, 0.0, y, end, rt::OutputGrid{0, 1e-5, static_cast<long>(end / 1e-5)},
      [&](double t, const InterpretedModel::State& state) {
        model.outputs(t, state, out.data());
        times.push_back(t);
        crank.push_back(out[crankColumn]);  // the outputs are SI
        flywheel.push_back(out[flywheelColumn]);
      });
  ASSERT_TRUE(result.ok) << result.message;
  // The prescribed speed is the one the closed form takes.
  for (std::size_t i = 0; i < times.size(); ++i)
    ASSERT_NEAR(crank[i], crankSpeed(times[i]), 1e-9 * W);
  int freePhases = 0;
  double worstSpeed = 0, worstInstant = 0;
  for (std::size_t k = 0; k + 1 < model.switches.size(); ++k) {
    const SwitchLog::Switch& overrun = model.switches[k];
    if (overrun.names.size() != 1 || overrun.names[0] != "clutch OWC free-wheeling") continue;
    const SwitchLog::Switch& engage = model.switches[k + 1];
    ASSERT_EQ(engage.names, std::vector<std::string>{"clutch OWC catching up"});
    const double t0 = overrun.t, w0 = W + overrun.y[rate];
    const auto line = [&](double t) { return w0 - L / J * (t - t0); };
    // The first instant after t0 at which the crank catches the flywheel up.
    double a = t0, b = t0;
    while (crankSpeed(b) - line(b) < 0) a = b, b += 1e-6;
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
      const double m = 0.5 * (a + b);
      (crankSpeed(m) - line(m) < 0 ? a : b) = m;
    }
    worstInstant = std::max(worstInstant, std::abs(engage.t - b));
    for (std::size_t i = 0; i < times.size(); ++i)
      if (times[i] > t0 && times[i] < engage.t)
        worstSpeed = std::max(worstSpeed, std::abs(flywheel[i] - line(times[i])));
    if (engage.t - t0 > 1e-3) ++freePhases;
  }
  EXPECT_GE(freePhases, 8);  // about once per crank turn
  // Free-wheeling, the flywheel's acceleration is a constant, which the
  // integrator follows to rounding (1e-9 rad/s of ~100 rad/s); the events
  // are located to 1e-12 of the step's time scale, and the crank's speed is
  // exact: 1e-9 s leaves a margin of 10^3 over what was measured (~1e-12 s).
  EXPECT_LT(worstSpeed, 1e-9);
  EXPECT_LT(worstInstant, 1e-9);
  std::cout << freePhases << " free-wheeling phases; largest speed difference from the "
            << "closed form " << worstSpeed << " rad/s, largest difference of the engaging "
            << "instant " << worstInstant << " s\n";
}

// (a, with drag) The same clutch with a Coulomb drag M_c, the crank
// decelerating ever faster (order 1, phase 25 deg: a_c(0) = -148 rad/s^2),
// the flywheel a hair ahead of it at the start. Free-wheeling, the flywheel
// slows at (L + M_c) / J = 200 rad/s^2, faster than the crank: it is caught
// up, and the drag holds the races together (the torque that keeps the
// flywheel with the crank, M = J a_c + L, lies within [-M_c, 0]). Held, the
// flywheel turns with the crank, the clutch passing M, until M reaches -M_c,
// where the races break loose: at the instant a_c(t) = -(L + M_c) / J,
// a_c = -A W^2 sin(W t + phi).
TEST(Coupling, TheDragHoldsTheRacesTogetherUntilTheyBreakLooseWhereTheClosedFormSays) {
  const double W = 100, A = 2 * kPi / 180, phi = 25 * kPi / 180, J = 0.01, L = 1, Mc = 1;
  const ir::Model ir = compiledModel(crankAndIdler(
      "driven by E",
      "  rotor Flywheel { inertia = 0.01 kg*m^2  load = 1 N*m }\n"
      "  clutch OWC { from = Crank  to = Flywheel  stiffness = 2e5 N*m/rad^1.5  exponent = 1.5\n"
      "               drag_torque = 1 N*m }\n"
      "  excitation E { order 1 { amplitude = 2 deg  phase = 25 deg } }\n"
      "  analysis Run { speed = 955 rpm }\n"));
  SwitchLog model(ir);
  model.setOperatingPoint(W);
  const auto crankSpeed = [&](double t) { return W + A * W * std::cos(W * t + phi); };
  const auto crankAcceleration = [&](double t) { return -A * W * W * std::sin(W * t + phi); };
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  const int q = ir.coordinateCount, c = ir.rotors[0].coordinate;
  y[c] = A * std::sin(phi) + 1e-4;  // the crank's deviation, and a little ahead
  y[q + c] = crankSpeed(0) - W + 0.01;
  const std::size_t flywheelColumn = testing::column(model, "Flywheel.speed");
  const std::size_t torqueColumn = testing::column(model, "OWC.torque");
  std::vector<double> times, flywheel, torque;
  std::vector<double> out(model.outputColumns().size());
  rt::DormandPrince54<SwitchLog> integrator(model, rt::Tolerances{1e-11, 1e-13});
  model.resetModes(0, y);
  const double end = 5e-3;
  const rt::SimulationResult result =
      rt::simulate(integrator, model, 0.0, y, end, rt::OutputGrid{0, 1e-6, 5001},
                   [&](double t, const InterpretedModel::State& state) {
                     model.outputs(t, state, out.data());
                     times.push_back(t);
                     flywheel.push_back(out[flywheelColumn]);
                     torque.push_back(out[torqueColumn]);
                   });
  ASSERT_TRUE(result.ok) << result.message;
  std::vector<SwitchLog::Switch> clutch;  // the clutch's (the spans' go slack and taut too)
  for (const SwitchLog::Switch& s : model.switches)
    if (s.names[0].starts_with("clutch")) clutch.push_back(s);
  ASSERT_EQ(clutch.size(), 2u);
  EXPECT_EQ(clutch[0].names, std::vector<std::string>{"clutch OWC catching up"});
  EXPECT_EQ(clutch[1].names, std::vector<std::string>{"clutch OWC breaking loose"});
  const double t0 = clutch[0].t, t1 = clutch[1].t;
  // The instant the drag no longer suffices: a_c = -(L + M_c) / J.
  const auto excess = [&](double t) { return crankAcceleration(t) + (L + Mc) / J; };
  ASSERT_GE(excess(t0), 0.0);
  double a = t0, b = end;
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double m = 0.5 * (a + b);
    (excess(m) >= 0 ? a : b) = m;
  }
  double worstSpeed = 0, worstTorque = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] <= t0 || times[i] >= t1) continue;
    worstSpeed = std::max(worstSpeed, std::abs(flywheel[i] - crankSpeed(times[i])));
    worstTorque =
        std::max(worstTorque, std::abs(torque[i] - (J * crankAcceleration(times[i]) + L)));
  }
  EXPECT_GT(t1 - t0, 1e-3);
  // Held, the flywheel's acceleration is the crank's: its speed follows to
  // the integration's error (rtol 1e-11 of ~100 rad/s); the torque is the
  // closed form's to rounding; the instant is located to 1e-12 of the
  // step's time scale. The bounds leave a margin of 100 or more over what
  // was measured.
  EXPECT_LT(worstSpeed, 1e-8);
  EXPECT_LT(worstTorque, 1e-9);
  EXPECT_NEAR(t1, b, 1e-9);
  std::cout << "held by the drag from " << t0 << " s to " << t1 << " s; largest speed difference "
            << "from the crank " << worstSpeed << " rad/s, torque from J a_c + L " << worstTorque
            << " N*m, breaking loose " << std::abs(t1 - b) << " s from the closed form\n";
}

// (a, friction) A coupling of rate k with a Coulomb friction M_f from the
// crank (order 1, A = 2 deg, phase 0) to a ring of inertia J, starting with
// the crank's speed. Stuck, the ring turns with the crank and the coupling
// passes J a_c (a_c the crank's acceleration), of which the friction's share
// is F = J a_c - k dtheta_s, dtheta_s the relative rotation at which it
// stuck; it slips, forward or back, at the instant |F| reaches M_f.
TEST(Coupling, AFrictionCouplingSticksAndSlipsWhereTheClosedFormSays) {
  const double W = 100, A = 2 * kPi / 180, J = 0.01, k = 1, Mf = 3;
  const ir::Model ir = compiledModel(crankAndIdler(
      "driven by E",
      "  rotor Ring { inertia = 0.01 kg*m^2 }\n"
      "  coupling Slip { from = Crank  to = Ring  rate = 1 N*m/rad  friction = 3 N*m }\n"
      "  excitation E { order 1 { amplitude = 2 deg  phase = 0 deg } }\n"
      "  analysis Run { speed = 955 rpm }\n"));
  SwitchLog model(ir);
  model.setOperatingPoint(W);
  const auto crankAngle = [&](double t) { return A * std::sin(W * t); };
  const auto crankSpeed = [&](double t) { return W + A * W * std::cos(W * t); };
  const auto crankAcceleration = [&](double t) { return -A * W * W * std::sin(W * t); };
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  const int q = ir.coordinateCount, c = ir.rotors[0].coordinate;
  y[q + c] = A * W;  // with the crank
  const std::size_t ringColumn = testing::column(model, "Ring.speed");
  const std::size_t torqueColumn = testing::column(model, "Slip.torque");
  std::vector<double> times, ring, torque;
  std::vector<double> out(model.outputColumns().size());
  rt::DormandPrince54<SwitchLog> integrator(model, rt::Tolerances{1e-11, 1e-13});
  model.resetModes(0, y);
  const double end = 10 * 2 * kPi / W;
  const rt::SimulationResult result = rt::simulate(
      integrator, model, 0.0, y, end, rt::OutputGrid{0, 1e-5, static_cast<long>(end / 1e-5)},
      [&](double t, const InterpretedModel::State& state) {
        model.outputs(t, state, out.data());
        times.push_back(t);
        ring.push_back(out[ringColumn]);
        torque.push_back(out[torqueColumn]);
      });
  ASSERT_TRUE(result.ok) << result.message;
  std::vector<SwitchLog::Switch> slips;  // the coupling's (the spans' go slack and taut too)
  for (const SwitchLog::Switch& s : model.switches)
    if (s.names[0].starts_with("coupling")) slips.push_back(s);
  // Stuck phases: from the start, and from each coming to rest that a slip
  // follows.
  int stuck = 0;
  double worstSpeed = 0, worstTorque = 0, worstInstant = 0;
  for (std::size_t i = 0; i < slips.size(); ++i) {
    const std::string& name = slips[i].names[0];
    if (name == "coupling Slip coming to rest") continue;
    const bool forward = name == "coupling Slip slipping forward";
    ASSERT_TRUE(forward || name == "coupling Slip slipping back") << name;
    const double t0 = i == 0 ? 0.0 : slips[i - 1].t, t1 = slips[i].t;
    const double stuckAt = crankAngle(t0) - (i == 0 ? 0.0 : slips[i - 1].y[c]);
    const auto share = [&](double t) { return J * crankAcceleration(t) - k * stuckAt; };
    // The first instant after t0 at which |F| reaches M_f.
    const auto holding = [&](double t) { return std::abs(share(t)) < Mf; };
    double a = t0, b = t0;
    while (holding(b)) a = b, b += 1e-6;
    for (int n = 0; n < 200 && b - a > 1e-15; ++n) {
      const double m = 0.5 * (a + b);
      (holding(m) ? a : b) = m;
    }
    EXPECT_EQ(forward, share(b) > 0) << "at " << t1;
    worstInstant = std::max(worstInstant, std::abs(t1 - b));
    for (std::size_t n = 0; n < times.size(); ++n) {
      if (times[n] <= t0 || times[n] >= t1) continue;
      worstSpeed = std::max(worstSpeed, std::abs(ring[n] - crankSpeed(times[n])));
      worstTorque = std::max(worstTorque, std::abs(torque[n] - J * crankAcceleration(times[n])));
    }
    if (t1 - t0 > 1e-3) ++stuck;
  }
  EXPECT_GE(stuck, 8);
  // As for the clutch held by its drag: the ring's speed to the
  // integration's error, the torque to rounding, the instants to the
  // events' location; margins of 100 or more.
  EXPECT_LT(worstSpeed, 1e-8);
  EXPECT_LT(worstTorque, 1e-9);
  EXPECT_LT(worstInstant, 1e-9);
  std::cout << stuck << " stuck phases; largest speed difference from the crank " << worstSpeed
            << " rad/s, torque from J a_c " << worstTorque << " N*m, slipping " << worstInstant
            << " s from the closed form\n";
}

// (b) Two inertias J_A, J_B on a spring-damper k, d, both overrunning a
// clutch that free-wheels (no drag): their relative rotation oscillates
// freely with omega_n = sqrt(k / J_r), J_r = J_A J_B / (J_A + J_B), and the
// damping ratio zeta = d / (2 sqrt(k J_r)); the damped period is
// 2 pi / (omega_n sqrt(1 - zeta^2)) and the decay e^(-zeta omega_n t).
TEST(Coupling, TwoInertiasOnASpringDamperVibrateAtTheirNaturalFrequencyAndDampingRatio) {
  const double JA = 2e-3, JB = 6e-3, k = 50, d = 0.02;
  const ir::Model ir = compiledModel(crankAndIdler(
      "driven",
      "  rotor A { inertia = 2e-3 kg*m^2 }\n"
      "  rotor B { inertia = 6e-3 kg*m^2 }\n"
      "  clutch OWC { from = Crank  to = A  stiffness = 2000 N*m/rad^1.5  exponent = 1.5 }\n"
      "  coupling Spring { from = A  to = B  rate = 50 N*m/rad  damping = 0.02 N*m*s/rad }\n"
      "  analysis Run { speed = 955 rpm }\n"));
  InterpretedModel model(ir);
  model.setOperatingPoint(100);
  const double Jr = JA * JB / (JA + JB);
  const double omegaN = std::sqrt(k / Jr), zeta = d / (2 * std::sqrt(k * Jr));
  const double omegaD = omegaN * std::sqrt(1 - zeta * zeta), period = 2 * kPi / omegaD;
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  const int q = ir.coordinateCount;
  // Both run ahead of the crank (by 47.5 rad/s on the mean), A faster than B.
  y[q + ir.rotors[0].coordinate] = 55;
  y[q + ir.rotors[1].coordinate] = 45;
  const std::size_t windup = testing::column(model, "Spring.windup");
  const std::size_t engaged = testing::column(model, "OWC.engaged");
  const int perPeriod = 400, periods = 30;
  std::vector<double> times, x;
  std::vector<double> out(model.outputColumns().size());
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-12, 1e-14});
  model.resetModes(0, y);
  double engagedAtAll = 0;
  const double dt = period / perPeriod;
  const rt::SimulationResult result = rt::simulate(
      integrator, model, 0.0, y, periods * period, rt::OutputGrid{0, dt, perPeriod * periods},
      [&](double t, const InterpretedModel::State& state) {
        model.outputs(t, state, out.data());
        times.push_back(t);
        x.push_back(out[windup]);
        engagedAtAll = std::max(engagedAtAll, out[engaged]);
      });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(engagedAtAll, 0.0);  // the clutch free-wheeled throughout
  // The zeros of x = X e^(-zeta omega_n t) sin(omega_d t) are half a damped
  // period apart; linear interpolation between samples 1/400 period apart
  // errs at each the same (they fall at the same phase), so the error
  // cancels in their differences.
  std::vector<double> zeros;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < 0 && x[i] >= 0)
      zeros.push_back(times[i - 1] + dt * x[i - 1] / (x[i - 1] - x[i]));
  ASSERT_GE(zeros.size(), 25u);
  const double measuredPeriod =
      (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
  // The decay over 20 periods, from samples at the same phase (a quarter
  // period in, near a peak).
  const std::size_t i0 = perPeriod / 4, i1 = i0 + 20 * perPeriod;
  const double decay = std::log(x[i0] / x[i1]) / (times[i1] - times[i0]);  // zeta omega_n
  const double measuredOmegaD = 2 * kPi / measuredPeriod;
  const double measuredOmegaN = std::sqrt(measuredOmegaD * measuredOmegaD + decay * decay);
  const double measuredZeta = decay / measuredOmegaN;
  // The relative rotation is the difference of two angles that grow by the
  // overrun, ~50 rad over the run: rtol 1e-12 of them is 5e-11 rad against
  // the 5e-4 rad of amplitude left after 20 periods, 1e-7 of it, which bounds
  // the decay's error (measured: 4e-9); the zeros' spacing is not affected
  // (measured: 3e-11 of the period, the bound 1e-8).
  EXPECT_NEAR(measuredOmegaN / omegaN, 1.0, 1e-8);
  EXPECT_NEAR(measuredZeta / zeta, 1.0, 1e-7);
  std::cout << "natural frequency " << measuredOmegaN / (2 * kPi) << " Hz (closed form "
            << omegaN / (2 * kPi) << ", relative difference " << measuredOmegaN / omegaN - 1
            << "), damping ratio " << measuredZeta << " (closed form " << zeta
            << ", relative difference " << measuredZeta / zeta - 1 << ")\n";
}

// The energy balance (physics_support.hpp) of crankAndIdler with `rest`
// (two rotors and their couplings), the crank turning uniformly, from the
// idler's and the rotors' rates; and how often each guard switched.
struct CoupledBalance {
  testing::EnergyBalance balance;
  std::map<std::string, int> switches;
};
CoupledBalance coupledEnergyBalance(const std::string& rest, double idler, double first,
                                    double second) {
  const ir::Model ir =
      compiledModel(crankAndIdler("driven", rest + "  analysis Run { speed = 955 rpm }\n"));
  SwitchLog model(ir);
  model.setOperatingPoint(100);
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  const int q = ir.coordinateCount;
  y[q + ir.pulleys[1].coordinate] = idler;
  y[q + ir.rotors[0].coordinate] = first;
  y[q + ir.rotors[1].coordinate] = second;
  CoupledBalance r{testing::integrateEnergyBalance(model, y), {}};
  for (const SwitchLog::Switch& s : model.switches) ++r.switches[s.names[0]];
  return r;
}

// (c) physics.md §9 with the new elements: with the crank at constant speed
// and no loads, what the energy of the deviation motion loses is what the
// spans, the clutch's drag (viscous always, Coulomb while free-wheeling)
// and the spring's damper dissipate, across engaging and free-wheeling
// events. The idler vibrates on its spans (at ~180 Hz), the hub lags it (the
// clutch engages and overruns as the idler swings), the armature runs ahead.
TEST(Coupling, EnergyLostIsSpanClutchDragAndSpringDamperDissipation) {
  const CoupledBalance r = coupledEnergyBalance(
      "  rotor Hub { inertia = 2e-4 kg*m^2 }\n"
      "  rotor Armature { inertia = 2.7e-3 kg*m^2 }\n"
      "  clutch OWC { from = Idler  to = Hub  stiffness = 2000 N*m/rad^1.5  exponent = 1.5\n"
      "               drag = 0.002 N*m*s/rad  drag_torque = 0.05 N*m }\n"
      "  coupling Spring { from = Hub  to = Armature  rate = 200 N*m/rad  damping = 0.01 "
      "N*m*s/rad }\n",
      40, -10, 5);
  const testing::EnergyBalance& b = r.balance;
  ASSERT_TRUE(b.result.ok) << b.result.message;
  // The clutch free-wheeled and caught up again (the spans went slack and
  // taut too).
  const int overruns =
      r.switches.count("clutch OWC free-wheeling") ? r.switches.at("clutch OWC free-wheeling") : 0;
  const int catches =
      r.switches.count("clutch OWC catching up") ? r.switches.at("clutch OWC catching up") : 0;
  EXPECT_GE(overruns, 2);
  EXPECT_GE(catches, 2);
  EXPECT_GT(b.dissipated, 0.5 * b.initial);
  // The trapezoidal rule's error on the 0.25 us samples (physics_support.hpp)
  // and rtol 1e-11: 1e-6 as for the tensioners. Where the clutch overruns,
  // the dissipated power jumps by the Coulomb drag's M |dw|, which the rule
  // takes across one sample: at most ~0.05 N*m * 10 rad/s * 0.125 us = 6e-8 J
  // per overrun, 5e-7 of E(0) for the 7 here; measured: 1.1e-7.
  EXPECT_LT(b.worst, 1e-6);
  std::cout << "energy " << b.initial << " J, dissipated " << b.dissipated << " J over "
            << b.result.events << " events (the clutch free-wheeling " << overruns
            << " times, caught up " << catches << " times); largest relative imbalance " << b.worst
            << "\n";
}

// (c, friction) The energy balance with a coupling's Coulomb friction
// (M_f |domega| while it slides) and a spring's damper, through stick and
// slip: the ring lags the crank, the mass on its spring runs ahead.
TEST(Coupling, EnergyLostIsSpanFrictionAndDamperDissipation) {
  const CoupledBalance r = coupledEnergyBalance(
      "  rotor Ring { inertia = 2e-3 kg*m^2 }\n"
      "  rotor Mass { inertia = 6e-3 kg*m^2 }\n"
      "  coupling Slip { from = Crank  to = Ring  rate = 50 N*m/rad  friction = 3 N*m }\n"
      "  coupling Spring { from = Ring  to = Mass  rate = 200 N*m/rad  damping = 0.01 "
      "N*m*s/rad }\n",
      20, -10, 20);
  const testing::EnergyBalance& b = r.balance;
  ASSERT_TRUE(b.result.ok) << b.result.message;
  int rests = 0, slips = 0;
  for (const auto& [name, n] : r.switches) {
    rests += name == "coupling Slip coming to rest" ? n : 0;
    slips += name.starts_with("coupling Slip slipping") ? n : 0;
  }
  EXPECT_GE(rests, 2);
  EXPECT_GE(slips, 1);
  EXPECT_GT(b.dissipated, 0.3 * b.initial);
  // As for the clutch, 1e-6; the friction's power M_f |domega| does not
  // jump (it starts to slip from domega = 0 and comes to rest at it), and
  // the balance closes to the integration's error (measured: 2e-10).
  EXPECT_LT(b.worst, 1e-6);
  std::cout << "energy " << b.initial << " J, dissipated " << b.dissipated << " J over "
            << b.result.events << " events (the coupling coming to rest " << rests
            << " times, slipping " << slips << " times); largest relative imbalance " << b.worst
            << "\n";
}

// (d) The paper's §5.5: on the reference drive at 800 rpm the overrunning
// alternator pulley (reference.belt) against the rotor rigidly on its pulley
// (reference-rigid.belt) lowers the force fluctuation of the alternator's
// spans and the rotor's speed irregularity, and raises the rotor's mean
// speed slightly (it runs on through the pulley's slow phases).
struct Figures {
  double tightFluctuation = 0, slackFluctuation = 0, irregularity = 0, meanSpeed = 0;
  double crankPulleyIrregularity = 0;  // the belt's crank pulley
};

Figures referenceAt800(const std::string& example, const std::string& rotor) {
  const ir::Model ir = compiledModel(testing::readExample(example));
  InterpretedModel model(ir);
  const rt::AnalysisSpec spec = runtimeAnalyses(ir)[0];  // Idle, 800 rpm
  const rt::OperatingPointResult r = rt::runOperatingPoint(model, spec, spec.speeds[0], nullptr);
  EXPECT_TRUE(r.ok) << r.message;
  const auto stats = [&](const std::string& name) {
    return r.statistics[testing::column(model, name)];
  };
  Figures f;
  f.slackFluctuation =
      stats("WaterPump->Alternator.force").max - stats("WaterPump->Alternator.force").min;
  f.tightFluctuation = stats("Alternator->Idler.force").max - stats("Alternator->Idler.force").min;
  const auto speed = stats(rotor + ".speed");
  f.meanSpeed = speed.mean();
  f.irregularity = (speed.max - speed.min) / speed.mean();
  const auto crank = stats("Crank.speed");
  f.crankPulleyIrregularity = (crank.max - crank.min) / crank.mean();
  return f;
}

TEST(Coupling, TheOverrunningAlternatorPulleyCalmsTheReferenceDriveAt800Rpm) {
  const Figures rigid = referenceAt800("reference-rigid.belt", "Alternator");
  const Figures oap = referenceAt800("reference.belt", "AlternatorRotor");
  EXPECT_LT(oap.tightFluctuation, rigid.tightFluctuation);
  EXPECT_LT(oap.slackFluctuation, rigid.slackFluctuation);
  EXPECT_LT(oap.irregularity, rigid.irregularity);
  EXPECT_GT(oap.meanSpeed, rigid.meanSpeed);
  EXPECT_LT(oap.meanSpeed, 1.05 * rigid.meanSpeed);  // slightly
  std::cout << "at 800 rpm, rigid / OAP: force fluctuation Alternator->Idler "
            << rigid.tightFluctuation << " / " << oap.tightFluctuation
            << " N, WaterPump->Alternator " << rigid.slackFluctuation << " / "
            << oap.slackFluctuation << " N; rotor speed irregularity " << 100 * rigid.irregularity
            << " / " << 100 * oap.irregularity << " %, mean " << rigid.meanSpeed << " / "
            << oap.meanSpeed << " rpm\n";
}

// The crank damper of crank-damper.belt (the reference drive with its belt
// pulley on a rubber, natural frequency below the second order at 800 rpm)
// isolates the belt from the crank: the belt pulley's speed irregularity is
// below the hub's, and the alternator's span forces fluctuate less than on
// reference.belt.
TEST(Coupling, TheCrankDamperIsolatesTheReferenceDriveFromTheCrankAt800Rpm) {
  const Figures plain = referenceAt800("reference.belt", "Crank");
  const Figures damped = referenceAt800("crank-damper.belt", "CrankHub");
  EXPECT_NEAR(damped.irregularity, plain.crankPulleyIrregularity, 1e-9);  // the same excitation
  EXPECT_LT(damped.crankPulleyIrregularity, 0.5 * damped.irregularity);
  EXPECT_LT(damped.tightFluctuation, plain.tightFluctuation);
  EXPECT_LT(damped.slackFluctuation, plain.slackFluctuation);
  std::cout << "at 800 rpm, crank hub / belt pulley speed irregularity "
            << 100 * damped.irregularity << " / " << 100 * damped.crankPulleyIrregularity
            << " %; force fluctuation without / with the damper: Alternator->Idler "
            << plain.tightFluctuation << " / " << damped.tightFluctuation
            << " N, WaterPump->Alternator " << plain.slackFluctuation << " / "
            << damped.slackFluctuation << " N\n";
}

// A crank damper (an isolating crank pulley): the crank's hub prescribed,
// hub angle dtheta_h = A sin(n W t + phi), the belt's crank pulley (J_c, radius
// r_c) on a rubber of rate k and damping d, an idler (J_i, r_i) under a
// constant load L. Both spans are taut throughout, the centres fixed: each
// span's force is F_0 + (EA u + DA du/dt) / l_0 with u the arriving pulley's
// belt displacement less the leaving one's (physics.md §2, eqs 3 and 6).
std::string crankDamper(const std::string& hub) {
  return "drive CrankDamper {\n"
         "  belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }\n"
         "  rotor Hub { " +
         hub +
         " }\n"
         "  pulley Crank { center = (0, 0) mm  radius = 80 mm  inertia = 4e-3 kg*m^2 }\n"
         "  coupling Rubber { from = Hub  to = Crank  rate = 200 N*m/rad  damping = 0.3 "
         "N*m*s/rad }\n"
         "  pulley Idler { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2  load = 2 "
         "N*m }\n"
         "  route Crank -> Idler\n"
         "  excitation E { order 2 { amplitude = 0.5 deg  phase = 30 deg } }\n"
         "  analysis Run { speed = 955 rpm }\n"
         "}\n";
}

// In the static equilibrium the idler's load reaches the crank pulley as
// r_c L / r_i (the span forces' difference is the same at both pulleys),
// which the rubber passes from the hub: its wind-up is r_c L / (r_i k). (The
// hub turning uniformly: with the excitation its rate at t = 0 would add
// the rubber's damping to the torque.)
TEST(Coupling, ACrankDampersRubberWindsUpByTheBeltTorqueOverItsRate) {
  const ir::Model ir = compiledModel(crankDamper("driven"));
  ASSERT_EQ(ir.crank, 0);  // the belt's crank pulley, on the hub
  InterpretedModel model(ir);
  model.setOperatingPoint(100);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  std::vector<double> out(model.outputColumns().size());
  model.outputs(0, y, out.data());
  const double windUp = 0.08 * 2 / (0.04 * 200);
  // Newton's method stops where the residual torques are below its
  // tolerance (1e-10 N*m on a 0.02 rad wind-up; measured: exact).
  EXPECT_NEAR(out[testing::column(model, "Rubber.windup")], windUp, 1e-12);
  EXPECT_NEAR(out[testing::column(model, "Rubber.torque")], 200 * windUp, 1e-10);
  std::cout << "static wind-up " << out[testing::column(model, "Rubber.windup")]
            << " rad (closed form " << windUp << ", difference "
            << out[testing::column(model, "Rubber.windup")] - windUp << " rad)\n";
}

// Linear in steady state: with complex amplitudes at w = n W and the spans'
// K = EA (1/l_1 + 1/l_2), C = DA (1/l_1 + 1/l_2), Z = K + i w C,
//   (k + i w d - w^2 J_c + r_c^2 Z) T_c - r_c r_i Z T_i = (k + i w d) H
//   -r_c r_i Z T_c + (r_i^2 Z - w^2 J_i) T_i = 0
// with H = A e^(i (phi - pi/2)) the hub's. The crank pulley's speed
// deviation, fitted over the last periods of a long run, is i w T_c.
TEST(Coupling, ACrankDampersBeltPulleyFollowsTheHubAsTheLinearClosedFormSays) {
  const ir::Model ir = compiledModel(crankDamper("driven by E"));
  InterpretedModel model(ir);
  const double W = 100, w = 2 * W, A = 0.5 * kPi / 180, phi = 30 * kPi / 180;
  model.setOperatingPoint(W);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  const double rc = 0.08, ri = 0.04, Jc = 4e-3, Ji = 1e-3, k = 200, d = 0.3;
  const double l = std::sqrt(0.3 * 0.3 - (rc - ri) * (rc - ri));  // both spans
  const std::complex<double> i(0, 1);
  const std::complex<double> Z = 120e3 * 2 / l + i * w * 15.0 * 2.0 / l;
  const std::complex<double> a11 = k + i * w * d - w * w * Jc + rc * rc * Z, a12 = -rc * ri * Z,
                             a22 = ri * ri * Z - w * w * Ji;
  const std::complex<double> H = A * std::exp(i * (phi - kPi / 2));
  const std::complex<double> Tc = (k + i * w * d) * H * a22 / (a11 * a22 - a12 * a12);
  const std::complex<double> expected = i * w * Tc;
  // The slowest transient, the rubber's mode (about 25 Hz, damping ratio
  // 0.1), decays as e^(-18 t): after 2 s to 1e-15 of its start.
  const double period = 2 * kPi / w, settle = 2.0;
  const int perPeriod = 64, periods = 10;
  const std::size_t speed = testing::column(model, "Crank.speed");
  const std::size_t hub = testing::column(model, "Hub.speed");
  Eigen::MatrixXd basis(perPeriod * periods, 3);
  Eigen::VectorXd deviation(perPeriod * periods), hubDeviation(perPeriod * periods);
  std::vector<double> out(model.outputColumns().size());
  int n = 0;
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-11, 1e-13});
  model.resetModes(0, y);
  const rt::SimulationResult result =
      rt::simulate(integrator, model, 0.0, y, settle + periods * period,
                   rt::OutputGrid{settle, period / perPeriod, perPeriod * periods},
                   [&](double t, const InterpretedModel::State& state) {
                     if (n >= perPeriod * periods) return;
                     model.outputs(t, state, out.data());
                     basis.row(n) << 1, std::cos(w * t), std::sin(w * t);
                     deviation[n] = out[speed] - W;  // the crank pulley turns nominally at W
                     hubDeviation[n] = out[hub] - W;
                     ++n;
                   });
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(n, perPeriod * periods);
  const Eigen::Vector3d fit = basis.colPivHouseholderQr().solve(deviation);
  const Eigen::Vector3d hubFit = basis.colPivHouseholderQr().solve(hubDeviation);
  const std::complex<double> measured(fit[1], -fit[2]), measuredHub(hubFit[1], -hubFit[2]);
  // The hub is the excitation, exactly.
  EXPECT_NEAR(std::abs(measuredHub - i * w * H), 0, 1e-12 * w * A);
  // rtol 1e-11 on the state, a residue of the transients below 1e-14: the
  // fit agrees to 1e-8 of the amplitude, with margin (measured: 9e-13). The
  // mean speeds are the nominal ones, the engine speed.
  EXPECT_NEAR(fit[0], 0, 1e-8 * std::abs(expected));
  EXPECT_NEAR(hubFit[0], 0, 1e-12 * w * A);
  EXPECT_NEAR(std::abs(measured - expected) / std::abs(expected), 0, 1e-8);
  std::cout << "crank pulley speed amplitude " << std::abs(measured) << " rad/s, phase "
            << std::arg(measured) * 180 / kPi << " deg (closed form " << std::abs(expected) << ", "
            << std::arg(expected) * 180 / kPi << " deg; relative difference "
            << std::abs(measured - expected) / std::abs(expected) << "); transmissibility "
            << std::abs(Tc / H) << "\n";
}

}  // namespace
}  // namespace beltc
