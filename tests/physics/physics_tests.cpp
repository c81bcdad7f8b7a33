// The model against closed forms and against itself (physics.md §9), through
// the whole front end and the interpreter (the differential tests show that
// the generated programs give the same numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "beltc/runtime/analysis.hpp"
#include "compiler/results.hpp"
#include "interpreter/interpreted_model.hpp"
#include "interpreter/simulate.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace beltc {
namespace {

using interp::InterpretedModel;
constexpr double kPi = std::numbers::pi;

using testing::compiledModel;

using testing::column;

// Two pulleys on fixed centres; the driven one carries `load`.
std::string twoPulleys(double radiusA, double radiusB, const std::string& load, double damping,
                       const std::string& analysis) {
  std::ostringstream s;
  s << "drive Two {\n"
    << "  belt B { EA = 120 kN  DA = " << damping << " N*s  mass = 0.1 kg/m  tension = 300 N }\n"
    << "  pulley Crank { center = (0, 0) mm  radius = " << radiusA << " mm  driven }\n"
    << "  pulley Driven { center = (0, 300) mm  radius = " << radiusB << " mm\n"
    << "                  inertia = 1e-3 kg*m^2  load = " << load << " }\n"
    << "  route Crank -> Driven\n"
    << analysis << "}\n";
  return s.str();
}

// A load over the pulley's own speed (an alternator's electrical load) is
// taken at the speed the pulley has: over a cycle of the excitation, the
// mean belt torque r (F_tight - F_slack) balances the mean of M(w(t)) over
// the recorded speeds, not M at the mean speed. The table has a kink at the
// nominal speed (1000 rpm), so that the two differ by more than the test's
// tolerance: 2 N*m below it, 2 N*m plus 0.1 N*m per rpm above.
// The hub load's direction is that of the force the two spans press on the
// pulley, (F_leave - m'v^2) e_leave - (F_arrive - m'v^2) e_arrive, e the
// spans' directions of travel (fixed centres: the nominal ones): at the static
// equilibrium of three-pulley.belt (loads on its pulleys, unequal span
// forces), from the span forces the model writes and the lowering's
// directions, to rounding.
TEST(Physics, AHubLoadsDirectionIsThatOfItsSpansForces) {
  const ir::Model ir = compiledModel(testing::readExample("three-pulley.belt"));
  InterpretedModel model(ir);
  model.setOperatingPoint(100);
  InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  std::vector<double> out(model.outputColumns().size());
  model.outputs(0, y, out.data());
  const double v = 100 * ir.pulleys[static_cast<std::size_t>(ir.crank)].radius;
  const double centrifugal = ir.belt.massPerLength * v * v;
  const std::size_t n = ir.route.size();
  for (std::size_t k = 0; k < n; ++k) {
    const ir::Span& arriving = ir.spans[(k + n - 1) % n];
    const ir::Span& leaving = ir.spans[k];
    const ir::Pulley& p = ir.pulleys[static_cast<std::size_t>(ir.route[k])];
    const double a = out[testing::column(model, arriving.name + ".force")] - centrifugal;
    const double l = out[testing::column(model, leaving.name + ".force")] - centrifugal;
    const double x = l * std::cos(leaving.direction) - a * std::cos(arriving.direction);
    const double yy = l * std::sin(leaving.direction) - a * std::sin(arriving.direction);
    const double direction = out[testing::column(model, p.name + ".hub_load_direction")];
    EXPECT_NEAR(std::remainder(direction - std::atan2(yy, x), 2 * kPi), 0, 1e-12) << p.name;
    EXPECT_NEAR(out[testing::column(model, p.name + ".hub_load")], std::hypot(x, yy),
                1e-9 * std::hypot(x, yy))
        << p.name;
  }
}

TEST(Physics, ALoadOverSpeedActsAtThePulleysSpeed) {
  const double r = 0.05;
  const ir::Model ir = compiledModel(
      "drive Two {\n"
      "  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }\n"
      "  pulley Crank { center = (0, 0) mm  radius = 50 mm  driven by Engine }\n"
      "  excitation Engine { order 2 { amplitude = 0.5 deg } }\n"
      "  pulley Driven { center = (0, 300) mm  radius = 50 mm  inertia = 1e-3 kg*m^2\n"
      "                  load = table(speed) { 0 rpm: 2 N*m  1000 rpm: 2 N*m  2000 rpm: 102 N*m } "
      "}\n"
      "  route Crank -> Driven\n"
      "  analysis A { speed = 1000 rpm  settle = 40 cycles  record = 1 cycles\n"
      "               output every 0.01 ms  rtol = 1e-9  atol = 1e-12 }\n"
      "}\n");
  InterpretedModel model(ir);
  const auto spec = runtimeAnalyses(ir)[0];
  const std::string path = testing::buildPath("tests/physics/load-over-speed.csv");
  rt::CsvWriter series;
  std::vector<std::string> header = {"time [s]"};
  for (const rt::OutputColumn& c : model.outputColumns()) header.push_back(c.name);
  ASSERT_TRUE(series.open(path, header));
  const rt::OperatingPointResult result =
      rt::runOperatingPoint(model, spec, spec.speeds[0], &series);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_TRUE(series.commit()) << series.error();
  const auto rows = testing::readCsv(path);
  const std::size_t speed = column(model, "Driven.speed") + 1;  // after the time
  // The mean of M(w) over the samples, by the trapezoid rule as the summary's means.
  const auto load = [](double rpm) { return rpm <= 1000 ? 2.0 : 2.0 + 0.1 * (rpm - 1000); };
  double integral = 0, span = 0;
  for (std::size_t i = 2; i < rows.size(); ++i) {
    const double t0 = std::stod(rows[i - 1][0]), t1 = std::stod(rows[i][0]);
    integral +=
        0.5 * (load(std::stod(rows[i - 1][speed])) + load(std::stod(rows[i][speed]))) * (t1 - t0);
    span += t1 - t0;
  }
  const double meanLoad = integral / span;
  const double atMeanSpeed = load(result.statistics[column(model, "Driven.speed")].mean());
  const double tight = result.statistics[column(model, "Driven->Crank.force")].mean();
  const double slack = result.statistics[column(model, "Crank->Driven.force")].mean();
  std::cout.precision(10);
  std::cout << "mean belt torque " << r * (tight - slack) << " N*m, mean load " << meanLoad
            << " N*m, load at the mean speed " << atMeanSpeed << " N*m\n";
  // The belt torque's mean and the load's agree to what the trapezoid rule
  // on 0.01 ms samples and the settling leave (measured: a relative 1.3e-8);
  // the load at the mean speed is 0.57 N*m off.
  EXPECT_NEAR(r * (tight - slack), meanLoad, 1e-6 * meanLoad);
  EXPECT_GT(std::abs(meanLoad - atMeanSpeed), 0.1);
}

// The belt's torque r (F_tight - F_slack) on the driven pulley of
// twoPulleys at the static equilibrium of an operating point (left in y).
double drivenBeltTorque(InterpretedModel& model, double crankSpeed, double radius,
                        InterpretedModel::State& y) {
  model.setOperatingPoint(crankSpeed);
  std::string message;
  EXPECT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  std::vector<double> out(model.outputColumns().size());
  model.outputs(0, y, out.data());
  return radius *
         (out[column(model, "Driven->Crank.force")] - out[column(model, "Crank->Driven.force")]);
}

// A load given as power (`load = 1.3 kW`) is the torque P / w at each
// operating point, w the pulley's nominal speed: the static equilibrium
// balances r (F_tight - F_slack) against P / w, at two speeds, and is the
// same as that of the torque written out.
TEST(Physics, ALoadGivenAsPowerIsItsTorqueAtTheNominalSpeed) {
  const double power = 1300, rCrank = 0.06, rDriven = 0.04;
  const ir::Model ir = compiledModel(twoPulleys(60, 40, "1.3 kW", 15, ""));
  EXPECT_EQ(ir.pulleys[1].load.kind, ir::LoadTorque::Kind::Power);
  InterpretedModel model(ir);
  for (const double rpm : {800.0, 3000.0}) {
    const double crankSpeed = rpm * std::numbers::pi / 30;
    const double nominal = crankSpeed * rCrank / rDriven;  // the driven pulley's, rad/s
    InterpretedModel::State y(model.stateSize());
    // Newton's residual is below 1e-10 N*m here.
    EXPECT_NEAR(drivenBeltTorque(model, crankSpeed, rDriven, y), power / nominal, 1e-9)
        << rpm << " rpm";

    // The same load as a torque, written with all its digits.
    std::ostringstream torque;
    torque.precision(17);
    torque << power / nominal << " N*m";
    InterpretedModel written(compiledModel(twoPulleys(60, 40, torque.str(), 15, "")));
    written.setOperatingPoint(crankSpeed);
    InterpretedModel::State z(written.stateSize());
    std::string message;
    ASSERT_TRUE(rt::staticEquilibrium(written, z, message)) << message;
    for (int i = 0; i < model.stateSize(); ++i) EXPECT_NEAR(y[i], z[i], 1e-12) << i;
  }
}

// A load as a table over the engine speed (`table(engine)`) is, at each
// operating point, its value interpolated at the engine speed: a torque as
// it is, a power over the pulley's nominal speed. The static equilibrium
// balances r (F_tight - F_slack) against it at the table's ends and halfway.
TEST(Physics, ALoadOverEngineSpeedIsItsValueAtTheOperatingPoint) {
  const double rCrank = 0.06, rDriven = 0.04;
  for (const bool power : {true, false}) {
    const ir::Model ir =
        compiledModel(twoPulleys(60, 40,
                                 power ? "table(engine) { 800 rpm: 1.0 kW  3000 rpm: 2.0 kW }"
                                       : "table(engine) { 800 rpm: 2 N*m  3000 rpm: 4 N*m }",
                                 15, ""));
    EXPECT_EQ(ir.pulleys[1].load.kind, power ? ir::LoadTorque::Kind::PowerOverEngineSpeed
                                             : ir::LoadTorque::Kind::OverEngineSpeed);
    InterpretedModel model(ir);
    for (const auto& [rpm, value] :
         {std::pair{800.0, power ? 1000.0 : 2.0}, std::pair{1900.0, power ? 1500.0 : 3.0},
          std::pair{3000.0, power ? 2000.0 : 4.0}}) {
      const double crankSpeed = rpm * std::numbers::pi / 30;
      const double nominal = crankSpeed * rCrank / rDriven;
      InterpretedModel::State y(model.stateSize());
      // Newton's residual is below 1e-10 N*m here; the interpolation at the
      // midpoint is exact to rounding.
      EXPECT_NEAR(drivenBeltTorque(model, crankSpeed, rDriven, y), power ? value / nominal : value,
                  1e-9)
          << rpm << " rpm";
    }
  }
}

// A failure of the integration names the analysis and where the drive file
// declares it, as the checker's messages do (here tolerances that the
// checker would refuse, set on the analysis behind its back).
TEST(Physics, AFailedIntegrationSaysWhereItsAnalysisIs) {
  const ir::Model ir = compiledModel(
      twoPulleys(50, 50, "5 N*m", 15,
                 "  analysis A { speed = 1000 rpm  settle = 1 cycles  record = 1 cycles }\n"));
  InterpretedModel model(ir);
  rt::AnalysisSpec spec = runtimeAnalyses(ir)[0];
  spec.relativeTolerance = -1;
  const rt::OperatingPointResult r = rt::runOperatingPoint(model, spec, spec.speeds[0], nullptr);
  EXPECT_FALSE(r.ok);
  const Location at = ir.analyses[0].location;
  EXPECT_EQ(r.message.rfind(
                "test.belt:" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ", 0),
            0u)
      << r.message;
}

// (a) Two equal pulleys with a load torque M: the tight span (leaving the
// loaded pulley) carries F0 + M/(2r), the slack one F0 - M/(2r). The load is
// stepped on after the start, so the drive has to settle there (DA damps it).
TEST(Physics, TwoEqualPulleysSettleToTheTensionSplit) {
  const double r = 0.05, M = 5, F0 = 300;
  const ir::Model ir =
      compiledModel(twoPulleys(50, 50, "table(time) { 0 s: 0 N*m  1 ms: 5 N*m }", 15,
                               "  analysis A { speed = 1000 rpm  settle = 40 cycles  record = 1 "
                               "cycles  rtol = 1e-9  atol = 1e-12 }\n"));
  InterpretedModel model(ir);
  const auto spec = runtimeAnalyses(ir)[0];
  const rt::OperatingPointResult r0 = rt::runOperatingPoint(model, spec, spec.speeds[0], nullptr);
  ASSERT_TRUE(r0.ok) << r0.message;
  const auto& tight = r0.statistics[column(model, "Driven->Crank.force")];
  const auto& slack = r0.statistics[column(model, "Crank->Driven.force")];
  // After 40 cycles (2.4 s, some 300 decay times 1/(zeta omega) = 8 ms) the
  // step response has decayed to the integration error, ~1e-10 N here.
  EXPECT_NEAR(tight.min, F0 + M / (2 * r), 1e-8);
  EXPECT_NEAR(tight.max, F0 + M / (2 * r), 1e-8);
  EXPECT_NEAR(slack.mean(), F0 - M / (2 * r), 1e-8);
  std::cout.precision(15);
  std::cout << "tight span " << tight.max << " N (closed form " << F0 + M / (2 * r)
            << " N), slack span " << slack.mean() << " N (" << F0 - M / (2 * r) << " N)\n";
  // The static equilibrium that starts an operating point gives it at once
  // when the load is there from the beginning.
  const ir::Model constant = compiledModel(
      twoPulleys(50, 50, "5 N*m", 15,
                 "  analysis A { speed = 1000 rpm  settle = 0 cycles  record = 1 cycles }\n"));
  InterpretedModel m2(constant);
  m2.setOperatingPoint(100);
  InterpretedModel::State y(m2.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(m2, y, message)) << message;
  std::vector<double> out(m2.outputColumns().size());
  m2.outputs(0, y, out.data());
  EXPECT_NEAR(out[column(m2, "Driven->Crank.force")], F0 + M / (2 * r), 1e-9);
  EXPECT_NEAR(out[column(m2, "Crank->Driven.force")], F0 - M / (2 * r), 1e-9);
}

// Free vibration sampled by the integrator's dense output.
struct Recording {
  std::vector<double> t, value;
};

template <class Integrator>
Recording record(InterpretedModel& model, double speed, double end, double dt,
                 std::size_t columnIndex, InterpretedModel::State y0, rt::Tolerances tolerances) {
  model.setOperatingPoint(speed);
  Recording rec;
  std::vector<double> out(model.outputColumns().size());
  Integrator integrator(model, tolerances);
  model.resetModes(0, y0);
  rt::OutputGrid grid{0, dt, static_cast<long>(end / dt)};
  const rt::SimulationResult r = rt::simulate(integrator, model, 0.0, y0, end, grid,
                                              [&](double t, const InterpretedModel::State& y) {
                                                model.outputs(t, y, out.data());
                                                rec.t.push_back(t);
                                                rec.value.push_back(out[columnIndex]);
                                              });
  EXPECT_TRUE(r.ok) << r.message;
  return rec;
}

// Upward crossings of the mean, linearly interpolated.
std::vector<double> upwardCrossings(const Recording& r) {
  double mean = 0;
  for (const double v : r.value) mean += v;
  mean /= static_cast<double>(r.value.size());
  std::vector<double> times;
  for (std::size_t i = 1; i < r.value.size(); ++i) {
    const double a = r.value[i - 1] - mean, b = r.value[i] - mean;
    if (a < 0 && b >= 0) times.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * a / (a - b));
  }
  return times;
}

// (b) The rotational natural frequency of a two-pulley drive: the driven
// pulley turns between two spans of stiffness EA/l each, acting at radius r:
// omega = r sqrt(EA (1/l1 + 1/l2) / J).
TEST(Physics, RotationalNaturalFrequencyOfATwoPulleyDrive) {
  const ir::Model ir = compiledModel(twoPulleys(80, 27.5, "0 N*m", 0, ""));
  InterpretedModel model(ir);
  const double r = 0.0275, J = 1e-3, EA = 120e3;
  const double l = ir.spans[0].length;
  ASSERT_DOUBLE_EQ(ir.spans[1].length, l);
  const double omega = r * std::sqrt(EA * 2 / l / J);
  InterpretedModel::State y0 = InterpretedModel::State::Zero(model.stateSize());
  y0[1] = 2.0;  // an initial rotation rate of the driven pulley, rad/s
  const double period = 2 * kPi / omega;
  const Recording rec = record<rt::DormandPrince54<InterpretedModel>>(
      model, 100, 40 * period, period / 400, column(model, "Driven.speed"), y0, {1e-11, 1e-13});
  const std::vector<double> crossings = upwardCrossings(rec);
  ASSERT_GE(crossings.size(), 30u);
  const double measured =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // Linear interpolation of a sine between samples 1/400 period apart errs by
  // up to ~1e-6 of a period at a crossing, but the samples fall at the same
  // phase in every period, so the error is the same at every crossing and
  // cancels in their differences; what remains is the integration error
  // (rtol 1e-11 over 40 periods). 1e-9 leaves a margin of 10^4 over the 1e-13
  // measured.
  EXPECT_NEAR(measured / period, 1.0, 1e-9);
  std::cout << "natural frequency " << 2 * kPi / measured / (2 * kPi) << " Hz, closed form "
            << omega / (2 * kPi) << " Hz, relative difference " << measured / period - 1 << "\n";
}

// (c) Without damping and loads, with the crank at constant speed, the energy
// of the deviation motion is conserved, also when spans go slack and taut
// again (events): the three integrators keep it to their tolerance.
// Crank, a back-side idler and a pump on fixed centres, no loads, belt damping DA.
std::string threePulleys(double damping) {
  return "drive Three {\n"
         "  belt B { EA = 120 kN  DA = " +
         std::to_string(damping) +
         " N*s  mass = 0.1 kg/m  tension = 300 N }\n"
         "  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven }\n"
         "  pulley Idler { center = (170, 120) mm  radius = 35 mm  side = back  inertia = 4e-5 "
         "kg*m^2 }\n"
         "  pulley Pump { center = (320, 63) mm  radius = 60 mm  inertia = 1.2e-3 kg*m^2 }\n"
         "  route Crank -> Idler -> Pump\n"
         "}\n";
}

template <class Integrator>
void checkEnergyConservation(double rtol, double allowedDrift) {
  const ir::Model ir = compiledModel(threePulleys(0));
  InterpretedModel model(ir);
  model.setOperatingPoint(100);
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  y[2] = 10;   // idler rotation rate, rad/s
  y[3] = -15;  // pump rotation rate: large enough for spans to go slack
  const double e0 = model.energy(0, y);
  double worst = 0;
  long samples = 0;
  Integrator integrator(model, rt::Tolerances{rtol, rtol * 1e-3});
  model.resetModes(0, y);
  const rt::SimulationResult result =
      rt::simulate(integrator, model, 0.0, y, 0.2, rt::OutputGrid{0, 1e-4, 2001},
                   [&](double t, const InterpretedModel::State& state) {
                     worst = std::max(worst, std::abs(model.energy(t, state) - e0) / e0);
                     ++samples;
                   });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(samples, 2001);
  EXPECT_GT(result.events, 10);  // the spans did go slack and taut again
  EXPECT_LT(worst, allowedDrift) << "events " << result.events;
  std::cout << "largest relative energy change " << worst << " over " << result.events
            << " events\n";
}

TEST(Physics, EnergyIsConservedWithoutDampingDormandPrince) {
  checkEnergyConservation<rt::DormandPrince54<InterpretedModel>>(1e-10, 1e-7);
}
TEST(Physics, EnergyIsConservedWithoutDampingBulirschStoer) {
  checkEnergyConservation<rt::BulirschStoer<InterpretedModel>>(1e-10, 1e-7);
}
TEST(Physics, EnergyIsConservedWithoutDampingCvode) {
  checkEnergyConservation<rt::Cvode<InterpretedModel>>(1e-10, 1e-5);
}

// An analysis without excitation (`excitation = none`) runs the drive at
// rest in its nominal motion: from the static equilibrium nothing moves, its
// arm, clutch and coupling included (uniform-crank.belt), and a hydraulic
// tensioner's strut, its check valve staying open (hydraulic-at-rest.belt),
// while the same file's excited analysis shows the crank's irregularity. At rtol 1e-6 the rest
// holds to about 1e-9 of the speeds (measured: 3e-9 at the arm's pulley); the bounds leave 30x.
class AtRest : public ::testing::TestWithParam<const char*> {};

TEST_P(AtRest, AnAnalysisWithoutExcitationLeavesTheDriveAtRest) {
  const ir::Model ir = compiledModel(testing::readFile(
      testing::sourcePath(std::string("tests/differential/drives/") + GetParam())));
  InterpretedModel model(ir);
  const std::vector<rt::AnalysisSpec> specs = runtimeAnalyses(ir);
  ASSERT_EQ(specs.size(), 2u);
  ASSERT_TRUE(specs[0].uniformCrank);
  const auto& columns = model.outputColumns();
  for (const double speed : specs[0].speeds) {
    const rt::OperatingPointResult r = rt::runOperatingPoint(model, specs[0], speed, nullptr);
    ASSERT_TRUE(r.ok) << r.message;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const rt::ColumnStatistics& s = r.statistics[i];
      switch (columns[i].statistic) {
        case rt::Statistic::Irregularity:
          EXPECT_LT((s.max - s.min) / s.mean(), 1e-7) << columns[i].name;
          break;
        case rt::Statistic::MinMeanMax:
        case rt::Statistic::MinMax:
          EXPECT_LT(s.max - s.min, 1e-6 * std::max(1.0, std::abs(s.mean()))) << columns[i].name;
          break;
        case rt::Statistic::MeanAmplitude:
        case rt::Statistic::Amplitude:
          EXPECT_LT(s.max - s.min, 1e-7) << columns[i].name;
          break;
        case rt::Statistic::Fraction:
          EXPECT_TRUE(s.min == s.max) << columns[i].name;  // no mode changes
          break;
        case rt::Statistic::None:
          break;
      }
    }
    EXPECT_EQ(r.simulation.events, 0);
  }
  // The excited analysis of the same model, after the unexcited ones.
  const rt::OperatingPointResult excited =
      rt::runOperatingPoint(model, specs[1], specs[1].speeds[0], nullptr);
  ASSERT_TRUE(excited.ok) << excited.message;
  const rt::ColumnStatistics& crank = excited.statistics[testing::column(model, "Crank.speed")];
  EXPECT_GT((crank.max - crank.min) / crank.mean(), 0.05);  // 1 deg of order 2: about 7 %
}

INSTANTIATE_TEST_SUITE_P(Physics, AtRest,
                         ::testing::Values("uniform-crank.belt", "hydraulic-at-rest.belt"));

// (d) The three integrators agree on the reference drive (with its slack
// events) to their tolerances.
TEST(Physics, IntegratorsAgreeOnTheReferenceDrive) {
  const ir::Model ir = compiledModel(testing::readExample("reference.belt"));
  InterpretedModel model(ir);
  rt::AnalysisSpec spec = runtimeAnalyses(ir)[0];
  spec.settle = 8;
  spec.record = 2;
  spec.relativeTolerance = 1e-9;
  spec.absoluteTolerance = 1e-11;
  const std::vector<rt::OperatingPointResult> results = testing::withEachIntegrator(model, spec);
  for (const rt::OperatingPointResult& r : results) EXPECT_GT(r.simulation.events, 50);
  const auto& columns = model.outputColumns();
  double worst = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].statistic == rt::Statistic::None) continue;
    for (std::size_t k = 1; k < results.size(); ++k) {
      const auto& a = results[0].statistics[c];
      const auto& b = results[k].statistics[c];
      // Forces are compared against the installation tension (300 N),
      // speeds against their mean.
      const double scale = columns[c].unit == "N" ? 300.0 : std::abs(a.mean());
      for (const auto& [x, y] :
           {std::pair{a.min, b.min}, std::pair{a.max, b.max}, std::pair{a.mean(), b.mean()}})
        worst = std::max(worst, std::abs(x - y) / scale);
    }
  }
  // A tolerance of 1e-9 per step gives global errors of ~1e-7 over the
  // 10 cycles and ~1000 restarts at events.
  EXPECT_LT(worst, 1e-6);
  std::cout << "largest relative difference between the integrators: " << worst << "\n";
}

}  // namespace
}  // namespace beltc

namespace beltc {
namespace {

// physics.md §9: with damping, the energy lost equals the work dissipated,
// E(0) - E(t) = integral of the spans' dissipated power (DA (dl/dt)^2 / l0
// while taut, and the elastic energy a span gives up when the damping makes
// it slack; span.hpp) -- no loads, the crank at constant speed, slack/taut
// events on the way. The integral is taken by the trapezoidal rule on 0.25 us samples: its
// relative error on the idler's oscillation (omega ~ 7000 rad/s) is about
// (omega dt)^2 / 12 = 3e-7, below the 1e-6 asked (physics_support.hpp).
TEST(Physics, DampingDissipatesWhatTheEnergyLoses) {
  const ir::Model ir = compiledModel(threePulleys(15));
  InterpretedModel model(ir);
  model.setOperatingPoint(100);
  InterpretedModel::State y = InterpretedModel::State::Zero(model.stateSize());
  y[2] = 40;
  y[3] = -60;  // hard enough for spans to go slack despite the damping
  const testing::EnergyBalance b = testing::integrateEnergyBalance(model, y);
  ASSERT_TRUE(b.result.ok) << b.result.message;
  EXPECT_GT(b.result.events, 5);
  EXPECT_GT(b.dissipated, 0.5 * b.initial);  // most of the energy is gone after 50 ms
  EXPECT_LT(b.worst, 1e-6);
  std::cout << "energy " << b.initial << " J, dissipated " << b.dissipated
            << " J, largest imbalance " << b.worst << " of the initial energy, " << b.result.events
            << " events\n";
}

// The summary's means are taken over the whole recording window, here one
// engine cycle of 150 ms, though the output interval (0.07 ms) does not divide
// it: over whole cycles the crank's speed deviation averages out, so its mean
// speed is the operating point's 800 rpm. (Up to the last full interval the
// mean was off by about 0.01 rpm; the trapezoidal rule on 0.07 ms samples of
// the order-2 excitation errs by (omega dt)^2 / 12 ~ 1e-5 of its 26 rpm
// amplitude on the last, shorter interval alone: below 1e-4 rpm.)
TEST(Physics, MeansCoverWholeEngineCycles) {
  std::string text = testing::readExample("two-pulley.belt");
  text.replace(text.find("settle = 20 cycles"), 18, "settle = 2 cycles");
  text.replace(text.find("record = 4 cycles"), 17, "record = 1 cycles");
  text.replace(text.find("output every 0.1 ms"), 19, "output every 0.07 ms");
  const ir::Model ir = compiledModel(text);
  rt::RunOptions options;
  options.outputDirectory = testing::buildPath("tests/physics/whole-cycles");
  options.quiet = true;
  options.writeSeries = false;
  std::filesystem::remove_all(options.outputDirectory);
  ASSERT_EQ(interp::simulate(ir, options), 0);
  const auto rows = testing::readCsv(options.outputDirectory + "/summary.csv");
  ASSERT_EQ(rows.size(), 2u);
  const auto at = std::find(rows[0].begin(), rows[0].end(), "Crank.speed.mean [rpm]");
  ASSERT_NE(at, rows[0].end());
  const double mean = std::stod(rows[1][static_cast<std::size_t>(at - rows[0].begin())]);
  std::cout.precision(12);
  std::cout << "mean crank speed over one cycle " << mean << " rpm\n";
  EXPECT_NEAR(mean, 800, 1e-4);
}

}  // namespace
}  // namespace beltc
