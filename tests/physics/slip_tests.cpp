// Belt slip by the capstan law (physics.md §6, eq. 13; docs/model.md, "Belt
// slip") against closed forms: where a slowly rising load makes the belt
// slip (with and without the centrifugal term), the torque it passes while
// slipping, the energy balance with the sliding's dissipation, two
// neighbouring pulleys slipping together, the three integrators, and the
// run-time kernel on hand-made routes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/slip.hpp"
#include "compiler/results.hpp"
#include "interpreter/interpreted_model.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

using interp::InterpretedModel;
using testing::compiledModel;
constexpr double kPi = std::numbers::pi;

using testing::SwitchLog;

// The crank (R = 80 mm, uniform) and an alternator (r = 27.5 mm, 400 mm
// above it) whose load rises linearly in time; the belt slips on the
// alternator only.
std::string twoPulleys(double mass, double friction, const std::string& load) {
  return "drive Slip {\n"
         "  belt B { EA = 120 kN  DA = 15 N*s  mass = " +
         std::to_string(mass) + " kg/m  tension = 300 N  friction = " + std::to_string(friction) +
         " }\n"
         "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven }\n"
         "  pulley Alt { center = (0, 400) mm  radius = 27.5 mm  inertia = 2.8e-3 kg*m^2\n"
         "    slip = capstan  load = " +
         load +
         " }\n"
         "  route Crank -> Alt\n"
         "  analysis A { speed = 800 rpm }\n"
         "}\n";
}

struct Recording {
  std::vector<double> times;
  std::vector<std::vector<double>> outputs;
  InterpretedModel::State last;  // the state at the last sample
  rt::SimulationResult result;
};

template <class Model>
Recording simulate(Model& model, double end, double every,
                   InterpretedModel::State y = InterpretedModel::State(), double rtol = 1e-10) {
  Recording run;
  if (y.size() == 0) y = InterpretedModel::State::Zero(model.stateSize());
  rt::DormandPrince54<Model> integrator(model, rt::Tolerances{rtol, 1e-13});
  model.resetModes(0, y);
  std::vector<double> out(model.outputColumns().size());
  run.result = rt::simulate(integrator, model, 0.0, y, end,
                            rt::OutputGrid{0, every, static_cast<long>(end / every) + 1},
                            [&](double t, const InterpretedModel::State& state) {
                              model.outputs(t, state, out.data());
                              run.times.push_back(t);
                              run.outputs.push_back(out);
                              run.last = state;
                            });
  return run;
}

// The exact Jacobian in the model's current modes against central
// differences (jacobian_tests.cpp), each row's scale at least 1e-7 of its
// rate |f|: where the spans' forces do not depend on a coordinate (the
// rotations of pulleys sliding together: their chain's stretches add up to
// the same) the row is 0 but for the differences' rounding, eps |f| / h =
// 2e-11 |f|.
void expectExactJacobian(InterpretedModel& model, double t, const InterpretedModel::State& y) {
  const Eigen::MatrixXd exact = model.jacobian(t, y);
  const Eigen::MatrixXd numeric = testing::centralDifferences(model, t, y);
  InterpretedModel::State rates(model.stateSize());
  model.rhs(t, y, rates);
  for (Eigen::Index i = 0; i < exact.rows(); ++i) {
    const double scale = std::max(exact.row(i).cwiseAbs().maxCoeff(), std::abs(rates[i]));
    for (Eigen::Index k = 0; k < exact.cols(); ++k)
      EXPECT_NEAR(exact(i, k), numeric(i, k), 1e-7 * scale) << "row " << i << ", column " << k;
  }
}

// (a) Two pulleys on fixed centres have spans of equal length l_0, and the
// stretches add up to zero round the loop, so F_t + F_s = 2 F_0 at all times
// (the damping terms cancel too). The belt sticks while F_t - m'v^2 <= (F_s -
// m'v^2) e^(mu beta); with F_t - F_s the torque the alternator takes over r,
// it slips at M = 2 r (F_0 - m'v^2) (e - 1) / (e + 1), e = e^(mu beta), beta
// = pi - 2 asin((R - r) / d) its wrap. Under a load rising at L' that is
// reached at t = (M - L_0) / L'; the belt's torque is the load plus J times
// the pulley's acceleration, which the slow ramp keeps small (below).
void slipsWhereTheCapstanLawSays(double mass) {
  const double L0 = 2, rate = 40;  // N*m, N*m/s
  const double r = 0.0275, R = 0.08, d = 0.4, mu = 0.5, F0 = 300;
  const ir::Model ir =
      compiledModel(twoPulleys(mass, mu, "table(time) { 0 s: 2 N*m  0.4 s: 18 N*m }"));
  SwitchLog model(ir);
  const double W = 800 * kPi / 30;
  model.setOperatingPoint(W);
  const double v = R * W, c = mass * v * v;
  const double beta = kPi - 2 * std::asin((R - r) / d);
  const double e = std::exp(mu * beta);
  const double slipTorque = 2 * r * (F0 - c) * (e - 1) / (e + 1);
  const double predicted = (slipTorque - L0) / rate;
  // From the ramp's own motion, so that no start transient rings on: the
  // two spans' stiffness and damping on the rotation, k = 2 EA r^2 / l_0 and
  // b = 2 DA r^2 / l_0, take the load with theta = -(L(t) / k - b L' / k^2).
  const double l0 = ir.spans[0].length, k = 2 * 120e3 * r * r / l0, b = 2 * 15 * r * r / l0;
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  y[0] = -(L0 / k - b * rate / (k * k));
  y[ir.coordinateCount] = -rate / k;
  const Recording run = simulate(model, 0.4, 1e-4, y);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  ASSERT_FALSE(model.switches.empty());
  const SwitchLog::Switch& onset = model.switches.front();
  EXPECT_EQ(onset.names.front(), "pulley Alt slipping");
  // The load at the located instant against the closed form: started on
  // the ramp's motion, the pulley does not accelerate (J dw/dt = 0), so the
  // belt's torque is the load; the instant is located to 1e-12 s, 4e-10 of
  // the torque at L' = 40 N*m/s: 1e-8 is a margin of 25.
  const double loadThen = L0 + rate * onset.t;
  EXPECT_NEAR(loadThen, slipTorque, 1e-8 * slipTorque)
      << "m' = " << mass << ": slips at " << onset.t << " s, predicted " << predicted << " s";
  std::cout << "m' = " << mass << " kg/m: slips at " << onset.t << " s under " << loadThen
            << " N*m; the capstan law says " << slipTorque << " N*m at " << predicted << " s\n";
}

TEST(Slip, ARisingLoadSlipsWhereTheCapstanLawSaysWithoutBeltMass) {
  slipsWhereTheCapstanLawSays(0);
}

TEST(Slip, ARisingLoadSlipsWhereTheCapstanLawSaysWithTheCentrifugalTerm) {
  slipsWhereTheCapstanLawSays(0.1);
}

// (b) While the belt slides on the alternator, eq. (13) holds with equality:
// F_t - m'v^2 = (F_s - m'v^2) e^(mu beta), so the torque the belt passes is
// r (F_t - F_s) = r (F_s - m'v^2)(e - 1), the passable effective tension
// times r, whatever the load; and the slip power is (F_t - F_s) ds/dt > 0.
TEST(Slip, WhileSlippingTheBeltPassesTheCapstanLimitsTorque) {
  const ir::Model ir =
      compiledModel(twoPulleys(0.1, 0.5, "table(time) { 0 s: 2 N*m  40 ms: 18 N*m }"));
  InterpretedModel model(ir);
  const double W = 800 * kPi / 30;
  model.setOperatingPoint(W);
  const double R = 0.08, r = 0.0275, v = R * W, c = 0.1 * v * v;
  const double e = std::exp(0.5 * ir.pulleys[1].wrapAngle);
  const Recording run = simulate(model, 0.08, 1e-4);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const std::size_t tight = testing::column(model, "Alt->Crank.force");
  const std::size_t slack = testing::column(model, "Crank->Alt.force");
  const std::size_t slipping = testing::column(model, "Alt.slipping");
  const std::size_t slip = testing::column(model, "Alt.slip");
  const std::size_t power = testing::column(model, "Alt.slip_power");
  int samples = 0;
  double worst = 0;
  for (const std::vector<double>& out : run.outputs) {
    if (out[slipping] != 1) continue;
    ++samples;
    const double passed = r * (out[tight] - out[slack]);
    const double limit = r * rt::passableEffectiveTension(out[slack], c, e);
    worst = std::max(worst, std::abs(passed - limit) / limit);
    EXPECT_GT(out[slip], 0);
    EXPECT_GT(out[power], 0);
  }
  EXPECT_GT(samples, 100);
  // Eq. (13) is solved in closed form (rt::slipRate): rounding only.
  EXPECT_LT(worst, 1e-12);
  std::cout << samples << " samples slipping; the torque passed is the capstan limit's to " << worst
            << "\n";
}

// `text` with each (from, to) replaced once.
std::string withReplaced(std::string text,
                         std::initializer_list<std::pair<std::string, std::string>> changes) {
  for (const auto& [from, to] : changes) text.replace(text.find(from), from.size(), to);
  return text;
}

// (c) The energy balance, E(0) - E(t) = the integral of the power the span
// damping and the sliding take, (F_t - F_s) ds/dt: no load, the crank at
// constant speed, the alternator started 5 m/s ahead of the belt, which
// slips on it until the damping and the friction have taken up the
// difference (physics_support.hpp: 1e-6 is the trapezoidal rule's margin).
void expectTheBalanceCloses(const std::string& text, const std::string& what) {
  const ir::Model ir = compiledModel(text);
  SwitchLog model(ir);
  model.setOperatingPoint(800 * kPi / 30);
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  y[ir.coordinateCount + ir.pulleys[1].coordinate] = 5 / 0.0275;
  const testing::EnergyBalance b = testing::integrateEnergyBalance(model, y);
  ASSERT_TRUE(b.result.ok) << b.result.message;
  int slips = 0;
  for (const SwitchLog::Switch& s : model.switches)
    for (const std::string& name : s.names) slips += name.starts_with("pulley Alt slipping");
  EXPECT_GE(slips, 1);
  EXPECT_LT(b.worst, 1e-6);
  std::cout << what << ": " << slips << " slips; dissipated " << b.dissipated << " J of "
            << b.initial << " J; balance to " << b.worst << "\n";
}

TEST(Slip, TheSlidingDissipatesWhatTheEnergyBalanceLacks) {
  expectTheBalanceCloses(twoPulleys(0.1, 0.3, "0 N*m"), "sliding");
}

// The same with creep on both pulleys (`slip = creep`; the crank's own
// friction 0.8, so that it holds while the alternator slides: both sliding
// would leave the belt's motion undetermined, which ends a run): the
// creep's (F_leave - F_arrive) ds/dt closes the balance too.
TEST(Slip, TheCreepAndTheSlidingDissipateWhatTheEnergyBalanceLacks) {
  expectTheBalanceCloses(withReplaced(twoPulleys(0.1, 0.3, "0 N*m"),
                                      {{"slip = capstan", "slip = creep"},
                                       {"driven }", "driven  slip = creep  friction = 0.8 }"}}),
                         "creeping and sliding");
}

// The reference drive with every pulley creeping (`slip = creep`; its
// tensioner's pulley on the arm, its wrap and its arriving span moving) as
// the A/C engagement of examples/reference-slip.belt makes the A/C pulley
// slide: the exact Jacobian there, sliding and creeping, against central
// differences.
TEST(Slip, TheExactJacobianHoldsWhileTheReferenceDriveCreepsAndSlides) {
  std::string text = testing::readExample("reference-slip.belt");
  text.replace(text.find("slip = capstan"), 14, "slip = creep  ");
  const ir::Model ir = compiledModel(text);
  InterpretedModel model(ir);
  model.setOperatingPoint(800 * kPi / 30);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  bool solved = false;
  rt::staticEquilibrium(model, y, message, &solved);
  ASSERT_TRUE(solved) << message;
  model.setStaticMode(false);
  const Recording run = simulate(model, 0.325, 1e-4, y, 1e-8);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  ASSERT_EQ(run.outputs.back()[testing::column(model, "AC.slipping")], 1);
  EXPECT_NE(run.outputs.back()[testing::column(model, "TensionerPulley.slip")], 0);
  expectExactJacobian(model, run.times.back(), run.last);
}

// (d) Two neighbouring pulleys, A and B, sharing the span A->B, both slip
// under loads rising together: while both slide, eq. (13) holds with
// equality at each (rt::slipRate solves the chain together, exactly).
TEST(Slip, TwoNeighboursSlipTogetherEachAtItsLimit) {
  const ir::Model ir = compiledModel(
      "drive Two {\n"
      "  belt Belt { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 400 N  friction = 0.4\n"
      "    slip = capstan }\n"
      "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven  slip = none }\n"
      "  pulley A { center = (-150, 350) mm  radius = 30 mm  inertia = 2e-3 kg*m^2\n"
      "    load = table(time) { 0 s: 1 N*m  60 ms: 14 N*m } }\n"
      "  pulley B { center = (150, 350) mm  radius = 35 mm  inertia = 2e-3 kg*m^2\n"
      "    load = table(time) { 0 s: 1 N*m  60 ms: 14 N*m } }\n"
      "  route Crank -> A -> B\n"
      "  analysis Run { speed = 800 rpm }\n"
      "}\n");
  InterpretedModel model(ir);
  const double W = 800 * kPi / 30, v = 0.08 * W, c = 0.1 * v * v;
  model.setOperatingPoint(W);
  const Recording run = simulate(model, 0.06, 1e-4);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const std::array<std::size_t, 3> force = {testing::column(model, "B->Crank.force"),
                                            testing::column(model, "Crank->A.force"),
                                            testing::column(model, "A->B.force")};
  const std::size_t slipsA = testing::column(model, "A.slipping");
  const std::size_t slipsB = testing::column(model, "B.slipping");
  const double eA = std::exp(0.4 * ir.pulleys[1].wrapAngle);
  const double eB = std::exp(0.4 * ir.pulleys[2].wrapAngle);
  int together = 0;
  double worst = 0;
  for (const std::vector<double>& out : run.outputs) {
    if (out[slipsA] != 1 || out[slipsB] != 1) continue;
    ++together;
    // Driven pulleys: each one's leaving span is its tight one.
    const double inA = out[force[1]] - c, outA = out[force[2]] - c;
    const double inB = out[force[2]] - c, outB = out[force[0]] - c;
    worst = std::max({worst, std::abs(outA - eA * inA) / outA, std::abs(outB - eB * inB) / outB});
  }
  EXPECT_GT(together, 20);
  EXPECT_LT(worst, 1e-12);
  std::cout << together << " samples with both slipping; eq. (13) at both to " << worst << "\n";
  // The exact Jacobian while both slide (the route's slip rates on
  // rt::Dual).
  ASSERT_EQ(run.outputs.back()[slipsA], 1);
  ASSERT_EQ(run.outputs.back()[slipsB], 1);
  expectExactJacobian(model, run.times.back(), run.last);
  const Eigen::MatrixXd exact = model.jacobian(run.times.back(), run.last);
  // The slip rates' rows are not 0: they carry the chain's solution.
  EXPECT_NE(exact(4, 0), 0);
}

// (e) Creep: in steady state the belt adheres where it arrives on each
// pulley, so a pulley's surface runs at the belt's flow times 1 + eps_in,
// eps = F / EA the strain of its arriving span (docs/model.md, "Creep"):
// with both creeping (`slip = creep`), the alternator's surface speed over
// the crank's is (EA + F_s) / (EA + F_t), a speed deficit of (F_t - F_s) /
// (EA + F_t), about 1.5e-3 under 5 N*m. The drive's damping (DA = 150 N*s, zeta ~ 0.25) has the
// start transient decay by e^-50 in 0.5 s.
TEST(Slip, ACreepingPulleyLagsByTheStrainDifferenceOfItsSpans) {
  const ir::Model ir = compiledModel(
      withReplaced(twoPulleys(0.1, 0.8, "5 N*m"), {{"DA = 15 N*s", "DA = 150 N*s"},
                                                   {"slip = capstan", "slip = creep"},
                                                   {"driven }", "driven  slip = creep }"}}));
  InterpretedModel model(ir);
  model.setOperatingPoint(800 * kPi / 30);
  const Recording run = simulate(model, 0.5, 1e-3);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const std::vector<double>& out = run.outputs.back();
  const double tight = out[testing::column(model, "Alt->Crank.force")];
  const double slack = out[testing::column(model, "Crank->Alt.force")];
  const double crank = 0.08 * out[testing::column(model, "Crank.speed")];
  const double alternator = 0.0275 * out[testing::column(model, "Alt.speed")];
  const double deficit = 1 - alternator / crank, predicted = (tight - slack) / (120e3 + tight);
  EXPECT_EQ(out[testing::column(model, "Alt.slipping")], 0);  // creeping, not sliding
  EXPECT_NEAR(deficit, predicted, 1e-6 * predicted);
  // Its slip output is the creep over the belt speed, (v + r w)(F_0 - F_s)
  // / (EA + F_s) / v; the crank's, with its tight span arriving, negative.
  const double v = 0.08 * 800 * kPi / 30;
  // (The model's outputs are SI: speeds in rad/s, the slip as a fraction.)
  EXPECT_NEAR(out[testing::column(model, "Alt.slip")],
              alternator * (300 - slack) / (120e3 + slack) / v, 1e-12);
  EXPECT_NEAR(out[testing::column(model, "Crank.slip")],
              crank * (300 - tight) / (120e3 + tight) / v, 1e-12);
  // The creep arcs' friction, q (F_out - F_in)^2 / (2 EA) on each pulley,
  // adds up to what the model's creep dissipates, (F_out - F_in) ds/dt
  // summed: exactly in steady state with every pulley creeping (docs/
  // model.md, "Creep"), here to the transient's e^-50 and rounding.
  const double crankPower = out[testing::column(model, "Crank.slip_power")];
  const double alternatorPower = out[testing::column(model, "Alt.slip_power")];
  const double dissipated = (slack - tight) * out[testing::column(model, "Crank.slip")] * v +
                            (tight - slack) * out[testing::column(model, "Alt.slip")] * v;
  EXPECT_GT(crankPower, 0);
  EXPECT_GT(alternatorPower, 0);
  EXPECT_NEAR(crankPower + alternatorPower, dissipated, 1e-8 * dissipated);
  std::cout << "creep: the alternator lags the crank by " << deficit << ", the strain difference "
            << "says " << predicted << "; the creep arcs take " << crankPower + alternatorPower
            << " W, the model dissipates " << dissipated << " W\n";
}

// A load oscillating about the capstan torque M by 1e-6 of it over the
// alternator's angle (the pulley turns some 7.8 times in 0.2 s): the tension
// ratio hovers at the limit, the belt slides where the load passes M and
// sticks where the pulley has regained the belt's speed, and the run does
// not stall. The pulley falls behind only while the load exceeds M, at most
// half a revolution (13 ms) under at most 1e-6 M = 1e-5 N*m, so by at most
// 1e-5 / J * 13 ms = 5e-5 rad/s: a slip speed of 1.3e-6 m/s, 2e-7 of the
// belt's (1e-6 is a margin of 5). Where switches crowd, the event driver's
// chattering limit names the pulley's guard and where the pulley is
// declared (here with a limit of 1 event in 0.2 s, to make it speak).
TEST(Slip, ARatioHoveringAtTheLimitNeitherStallsNorGoesUnnamed) {
  const double r = 0.0275, beta = kPi - 2 * std::asin((0.08 - r) / 0.4), e = std::exp(0.5 * beta);
  const double limit = 2 * r * 300 * (e - 1) / (e + 1);
  std::ostringstream load;
  load.precision(17);
  load << "table(angle) { 0 deg: " << limit * (1 - 1e-6) << " N*m  180 deg: " << limit * (1 + 1e-6)
       << " N*m }";
  const ir::Model ir = compiledModel(twoPulleys(0, 0.5, load.str()));
  InterpretedModel model(ir);
  model.setOperatingPoint(800 * kPi / 30);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  model.setStaticMode(false);
  const Recording run = simulate(model, 0.2, 1e-4, y);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  const double revolutions = 0.2 * 0.08 * (800 * kPi / 30) / r / (2 * kPi);
  // A slide and a stick at least; at most a slide and a stick each time the
  // load passes M (twice a revolution).
  EXPECT_GE(run.result.events, 2);
  EXPECT_LE(run.result.events, static_cast<long>(4 * revolutions) + 4);
  const std::size_t slip = testing::column(model, "Alt.slip");
  double most = 0;
  for (const std::vector<double>& out : run.outputs) most = std::max(most, std::abs(out[slip]));
  EXPECT_LT(most, 1e-6);

  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-10, 1e-13});
  model.resetModes(0, y);
  rt::EventOptions crowded;
  crowded.maxEventsPerInterval = 1;
  crowded.chatteringInterval = 0.2;
  const rt::SimulationResult chattering = rt::simulate(
      integrator, model, 0.0, y, 0.2, rt::OutputGrid{0, 1e-3, 201},
      [](double, const InterpretedModel::State&) {}, crowded);
  ASSERT_FALSE(chattering.ok);
  EXPECT_NE(chattering.message.find("chattering"), std::string::npos) << chattering.message;
  EXPECT_NE(chattering.message.find("pulley Alt"), std::string::npos) << chattering.message;
  EXPECT_NE(chattering.message.find("test.belt:4:"), std::string::npos) << chattering.message;
  std::cout << run.result.events << " events in 0.2 s (" << revolutions
            << " revolutions), the slip at most " << most << " of the belt speed; with the limit "
            << "lowered: " << chattering.message << "\n";
}

// The kernel on hand-made routes: a chain of two sliding pulleys between
// stuck ones gives the slip rates that make eq. (13) hold at both, with the
// spans' forces F0 + D (ds_b - ds_a); a stuck pulley's rate is 0. (The
// modes are as given, not as the rates' signs would switch them.)
TEST(Slip, TheSlipRateOfAChainHoldsEquationThirteenAtEachPulley) {
  const double c = 5;
  const std::array<rt::SlipLink, 4> ring = {{
      {rt::SlipMode::Stuck, 3.0, 700, rt::SpanMode::Taut, 30},    // 0, span 0->1
      {rt::SlipMode::Forward, 2.5, 650, rt::SpanMode::Taut, 40},  // 1, span 1->2
      {rt::SlipMode::Back, 3.5, 300, rt::SpanMode::Taut, 50},     // 2, span 2->3
      {rt::SlipMode::Stuck, 2.0, 200, rt::SpanMode::Taut, 60},    // 3, span 3->0
  }};
  std::array<double, 4> rate{};
  for (int j = 0; j < 4; ++j) rate[j] = rt::slipRate<double>(ring, c, j);
  EXPECT_EQ(rate[0], 0);
  EXPECT_EQ(rate[3], 0);
  std::array<double, 4> f{};
  for (int k = 0; k < 4; ++k)
    f[k] = ring[k].tension + ring[k].dampingPerLength * (rate[(k + 1) % 4] - rate[k]);
  // Pulley 1 forward: its leaving span 1 tight; pulley 2 back: its arriving
  // span 1 tight.
  EXPECT_NEAR(f[1] - c, 2.5 * (f[0] - c), 1e-10 * f[1]);
  EXPECT_NEAR(f[1] - c, 3.5 * (f[2] - c), 1e-10 * f[1]);
  // Every pulley sliding: no stuck end, the belt's position undetermined;
  // the halt guard ends the run there.
  std::array<rt::SlipLink, 4> sliding = ring;
  for (rt::SlipLink& l : sliding) l.mode = rt::SlipMode::Forward;
  EXPECT_EQ(rt::slipRate<double>(sliding, c, 1), 0);
  EXPECT_LT(rt::slipHaltGuard<double>(sliding, c, 1, f[0], f[1]), 0);
  EXPECT_GT(rt::slipHaltGuard<double>(ring, c, 1, f[0], f[1]), 0);
}

// (g) The three integrators agree on the slipping drive to their
// tolerances (a tolerance of 1e-9 per step; the slip's two events).
TEST(Slip, TheIntegratorsAgreeOnASlippingDrive) {
  const ir::Model ir = compiledModel(twoPulleys(
      0.1, 0.5, "table(time) { 0 s: 2 N*m  40 ms: 18 N*m  60 ms: 18 N*m  65 ms: 2 N*m }"));
  InterpretedModel model(ir);
  rt::AnalysisSpec spec = runtimeAnalyses(ir)[0];
  spec.settle = 0;
  spec.settleInCycles = false;
  spec.record = 0.1;  // s
  spec.recordInCycles = false;
  spec.relativeTolerance = 1e-9;
  spec.absoluteTolerance = 1e-11;
  const std::vector<rt::OperatingPointResult> results = testing::withEachIntegrator(model, spec);
  for (const rt::OperatingPointResult& r : results) EXPECT_EQ(r.simulation.events, 2);
  const auto& columns = model.outputColumns();
  const std::size_t fraction = testing::column(model, "Alt.slipping");
  double worst = 0;
  for (std::size_t k = 1; k < results.size(); ++k) {
    for (const std::string name : {"Alt.slip", "Alt.slip_distance", "Alt.speed"}) {
      const std::size_t i = testing::column(model, name);
      const auto& a = results[0].statistics[i];
      const auto& b = results[k].statistics[i];
      const double scale = std::max(std::abs(a.max), std::abs(a.min));
      worst =
          std::max({worst, std::abs(a.max - b.max) / scale, std::abs(a.mean() - b.mean()) / scale});
    }
    EXPECT_NEAR(results[0].statistics[fraction].mean(), results[k].statistics[fraction].mean(),
                2e-3);  // one output sample in 1000 either side of the events
  }
  (void)columns;
  EXPECT_LT(worst, 1e-6);
  std::cout << "largest relative difference between the integrators: " << worst << "\n";
}

}  // namespace
}  // namespace beltc
