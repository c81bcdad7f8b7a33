// The linear modes (design/modes.hpp) against closed forms, and against the
// dynamic model: the resonance of a sine sweep in the time domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/integrators/dormand_prince.hpp"
#include "design/modes.hpp"
#include "physics_support.hpp"

namespace beltc::testing {
namespace {

constexpr double kPi = std::numbers::pi;

// The crank (prescribed: held still in the linearisation) and one pulley of
// pitch radius r and inertia J on the belt, `spans` apart: each of the two
// spans is a spring EA / l on the pulley's rim, so
//   J theta'' + r^2 DA (2 / l) theta' + r^2 EA (2 / l) theta = 0,
// omega_n = r sqrt(2 EA / (l J)), zeta = r^2 DA (2 / l) / (2 J omega_n),
// l = sqrt(d^2 - (R - r)^2) the open belt's span between the centres d
// apart (R: the crank's radius).
struct TwoPulley {
  double ea = 120e3, da = 15, j = 2.8e-3, r = 0.0275, crankRadius = 0.08, distance = 0.4;
  std::string text(const std::string& analysis = "analysis Idle { speed = 800 rpm }") const {
    return "drive Two {\n"
           "  belt PK6 { EA = " +
           std::to_string(ea) + " N  DA = " + std::to_string(da) +
           " N*s  mass = 0.1 kg/m  tension = 300 N }\n"
           "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven by Engine }\n"
           "  pulley Alternator { center = (0, 400) mm  radius = 27.5 mm  inertia = " +
           std::to_string(j) +
           " kg*m^2  load = 3 N*m }\n"
           "  route Crank -> Alternator\n"
           "  excitation Engine { order 2 { amplitude = 0.005 deg  phase = 0 deg } }\n" +
           analysis + "\n}\n";
  }
  double span() const {
    return std::sqrt(distance * distance - (crankRadius - r) * (crankRadius - r));
  }
  double stiffness() const { return r * r * ea * 2 / span(); }
  double omega() const { return std::sqrt(stiffness() / j); }
  double zeta() const { return r * r * da * 2 / span() / (2 * j * omega()); }
};

// The modes of a drive of one operating point (the test stops if there is
// no equilibrium).
design::OperatingPointModes onlyPoint(const std::string& text) {
  const design::DriveModes modes = design::modesOf(compiledModel(text));
  EXPECT_EQ(modes.points.size(), 1u);
  if (modes.points.empty()) return {};
  EXPECT_TRUE(modes.points[0].solved) << modes.points[0].problem;
  return modes.points[0];
}

TEST(Modes, ATwoPulleyDriveHasTheClosedFormFrequencyAndDamping) {
  const TwoPulley d;
  const design::DriveModes modes = design::modesOf(compiledModel(d.text()));
  ASSERT_EQ(modes.points.size(), 1u);
  const design::OperatingPointModes& p = modes.points[0];
  ASSERT_TRUE(p.solved) << p.problem;
  ASSERT_EQ(p.free.modes.size(), 1u);
  EXPECT_NEAR(p.free.modes[0].frequency, d.omega() / (2 * kPi), 1e-12 * d.omega() / (2 * kPi));
  EXPECT_NEAR(p.free.modes[0].dampingRatio, d.zeta(), 1e-12);
  ASSERT_EQ(p.free.modes[0].shape.size(), 1u);
  EXPECT_EQ(p.free.modes[0].shape[0].element, "Alternator");
  EXPECT_EQ(p.free.modes[0].shape[0].amplitude, 1.0);
  EXPECT_TRUE(p.stuck.modes.empty());  // no tensioner: no second set
  EXPECT_EQ(modes.orders, std::vector<double>{2.0});
}

// A chain of three rotors of inertia J on couplings of rate k from the
// crank (held still), the last one free: omega_m = 2 sqrt(k / J)
// sin((2m - 1) pi / 14), m = 1, 2, 3. Undamped: damping ratio 0. The
// idler on the belt adds its own mode (the two-pulley closed form).
TEST(Modes, AThreeInertiaChainHasTheClosedFormFrequencies) {
  const double k = 400, j = 0.01;
  const design::OperatingPointModes p = onlyPoint(
      "drive Chain {\n"
      "  belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }\n"
      "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven }\n"
      "  pulley Idler { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2 }\n"
      "  route Crank -> Idler\n"
      "  rotor A { inertia = 0.01 kg*m^2 }\n"
      "  rotor B { inertia = 0.01 kg*m^2 }\n"
      "  rotor C { inertia = 0.01 kg*m^2 }\n"
      "  coupling CA { from = Crank  to = A  rate = 400 N*m/rad }\n"
      "  coupling AB { from = A  to = B  rate = 400 N*m/rad }\n"
      "  coupling BC { from = B  to = C  rate = 400 N*m/rad }\n"
      "  analysis Idle { speed = 800 rpm }\n"
      "}\n");
  ASSERT_EQ(p.free.modes.size(), 4u);
  std::vector<double> chain;
  for (const design::Mode& mode : p.free.modes) {
    const auto idler = std::find_if(mode.shape.begin(), mode.shape.end(),
                                    [](const auto& s) { return s.element == "Idler"; });
    ASSERT_NE(idler, mode.shape.end());
    if (std::abs(idler->amplitude) > 0.5) continue;  // the idler's own mode
    chain.push_back(mode.frequency);
    EXPECT_NEAR(mode.dampingRatio, 0.0, 1e-12);
  }
  ASSERT_EQ(chain.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const double omega = 2 * std::sqrt(k / j) * std::sin((2 * (i + 1) - 1) * kPi / 14);
    EXPECT_NEAR(chain[static_cast<std::size_t>(i)], omega / (2 * kPi), 1e-10 * omega / (2 * kPi))
        << "mode " << i + 1;
  }
  // The first mode: all three rotors in phase, the free end's the largest.
  const design::Mode& first =
      p.free.modes.front().frequency == chain[0] ? p.free.modes.front() : p.free.modes[1];
  for (const auto& s : first.shape) {
    if (s.element == "C") {
      EXPECT_EQ(s.amplitude, 1.0);
    } else if (s.element != "Idler") {
      EXPECT_GT(s.amplitude, 0.0) << s.element;
    }
  }
}

// A tensioner's pulley with its arm stuck is a pulley on a fixed centre:
// in the stuck set its rotation has the two-pulley closed form (the crank
// held); in the free set the arm's motion joins it and the set has two
// modes.
TEST(Modes, AStuckArmLeavesItsPulleyTheFixedCentreFrequency) {
  const design::OperatingPointModes p = onlyPoint(
      "drive Arm {\n"
      "  belt PK6 { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }\n"
      "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven }\n"
      "  tensioner T { pivot = (-100, 400) mm  arm = 100 mm  angle = 0 deg\n"
      "                inertia = 1e-4 kg*m^2  spring_rate = 20 N*m/rad  spring_torque = 60 N*m }\n"
      "  pulley P { on = T  radius = 30 mm  inertia = 5e-5 kg*m^2 }\n"
      "  route Crank -> P\n"
      "  analysis Idle { speed = 800 rpm }\n"
      "}\n");
  ASSERT_EQ(p.stuck.modes.size(), 1u);
  ASSERT_EQ(p.free.modes.size(), 2u);
  // The spans' stiffness EA / l_0 is that of the nominal layout, whose
  // pulley centre is (0, 400) mm: wherever the arm sits, its pulley's
  // rotation has the two-pulley closed form with the nominal spans.
  TwoPulley d;
  d.r = 0.03;
  d.j = 5e-5;
  EXPECT_NEAR(p.stuck.modes[0].frequency, d.omega() / (2 * kPi), 1e-12 * d.omega() / (2 * kPi));
  EXPECT_NEAR(p.stuck.modes[0].dampingRatio, d.zeta(), 1e-12);
  for (const auto& s : p.stuck.modes[0].shape) EXPECT_NE(s.coordinate, "arm angle");
}

// The dynamic model and its linearisation agree: a sweep over the crank
// speed of the two-pulley drive, excited by order 2 of 0.005 deg (the
// spans stay taut), has its largest speed amplitude of the pulley where
// twice the crank speed meets the mode, Omega* = omega_n / 2 (the
// transmissibility's peak lies within zeta^2 = 1e-4 of it). The speeds are
// 0.4% apart about Omega*; a parabola through the three around the largest
// finds the peak within 5e-4 of it (1e-5 when this was written).
TEST(Modes, ASineSweepPeaksWhereTheEngineOrderMeetsTheMode) {
  TwoPulley d;
  d.da = 6;  // zeta about 0.01: a sharp peak, settled in 2 s
  const auto m = compiledModel(d.text());
  const design::DriveModes modes = design::modesOf(m);
  ASSERT_TRUE(modes.points[0].solved);
  const double omegaN = 2 * kPi * modes.points[0].free.modes[0].frequency;
  const double zeta = modes.points[0].free.modes[0].dampingRatio;
  ASSERT_NEAR(zeta, 0.01, 0.002);
  const double resonance = omegaN / 2;
  interp::InterpretedModel model(m);
  const int rate = model.coordinateCount();  // the pulley's rate deviation
  std::vector<double> speeds, amplitudes;
  for (int k = -5; k <= 5; ++k) {
    const double crank = resonance * (1 + 0.004 * k);
    model.setOperatingPoint(crank);
    interp::InterpretedModel::State y(model.stateSize());
    std::string message;
    ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
    const double period = 2 * kPi / (2 * crank);
    const double settle = 10 / (zeta * omegaN), end = settle + 20 * period;
    rt::DormandPrince54<interp::InterpretedModel> integrator(model, rt::Tolerances{1e-9, 1e-12});
    model.resetModes(0, y);
    double largest = 0;
    const rt::SimulationResult r =
        rt::simulate(integrator, model, 0.0, y, end, rt::OutputGrid{settle, period / 200, 4001},
                     [&](double, const interp::InterpretedModel::State& s) {
                       largest = std::max(largest, std::abs(s[rate]));
                     });
    ASSERT_TRUE(r.ok) << r.message;
    speeds.push_back(crank);
    amplitudes.push_back(largest);
  }
  const auto top = std::max_element(amplitudes.begin(), amplitudes.end()) - amplitudes.begin();
  ASSERT_GT(top, 0);
  ASSERT_LT(top, static_cast<long>(amplitudes.size()) - 1) << "the peak lies inside the sweep";
  const std::size_t i = static_cast<std::size_t>(top);
  const double a = amplitudes[i - 1], b = amplitudes[i], c = amplitudes[i + 1];
  const double h = speeds[i + 1] - speeds[i];
  const double peak = speeds[i] + h * (a - c) / (2 * (a - 2 * b + c));
  EXPECT_NEAR(peak / resonance, 1.0, 5e-4);
}

// Modes followed from one operating point to the next by their shapes: two
// that cross in frequency keep their identities, and a shape like none of
// the next point's (MAC 0.5 < 0.8) has no match.
TEST(Modes, ModesAreFollowedByTheirShapesAcrossOperatingPoints) {
  const auto mode = [](double f, double a, double b) {
    return design::Mode{f, 0.01, {{"A", "rotation", a}, {"B", "rotation", b}}};
  };
  const std::vector<design::Mode> below = {mode(10, 1, 0), mode(20, 0, 1)};
  // Above, the first has risen past the second: they swap places.
  EXPECT_EQ(design::matchModes(below, {mode(15, 0, 1), mode(22, 1, 0.1)}),
            (std::vector<int>{1, 0}));
  EXPECT_EQ(design::matchModes(below, {mode(12, 1, 0.05), mode(21, 0.05, 1)}),
            (std::vector<int>{0, 1}));
  EXPECT_EQ(design::matchModes(below, {mode(12, 1, 1)}), (std::vector<int>{-1, -1}));
  EXPECT_EQ(design::matchModes(below, {mode(12, 1, 0)}), (std::vector<int>{0, -1}));
}

}  // namespace
}  // namespace beltc::testing
