// Tensioners against hand computations (issue 3, tests a, b, d): the static
// equilibrium against a moment balance found independently, the friction
// arm's hysteresis, and the energy balance with friction, stops and dampers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "beltc/runtime/analysis.hpp"
#include "compiler/frontend.hpp"
#include "compiler/results.hpp"
#include "interpreter/interpreted_model.hpp"
#include "interpreter/simulate.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

using interp::InterpretedModel;
constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;

using testing::column;
using testing::compileOrFail;

// Crank and alternator on fixed centres, a mechanical tensioner pressing the
// left span from outside. `angle` is the arm's nominal angle in degrees.
std::string drive(double angle, const std::string& alternatorLoad, const std::string& friction,
                  double damping = 15) {
  std::ostringstream s;
  s.precision(17);
  s << "drive Arm {\n"
    << "  belt B { EA = 120 kN  DA = " << damping << " N*s  mass = 0.1 kg/m  tension = 300 N }\n"
    << "  pulley Crank { center = (0, 0) mm  radius = 60 mm  driven }\n"
    << "  pulley Alt { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2  load = "
    << alternatorLoad << " }\n"
    << "  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = " << angle << " deg\n"
    << "                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg\n"
    << "                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  " << friction << " }\n"
    << "  pulley Idler { on = T  radius = 25 mm  side = back  inertia = 2e-5 kg*m^2 }\n"
    << "  route Crank -> Idler -> Alt\n"
    << "}\n";
  return s.str();
}

// The model at a crank speed of 100 rad/s, and `y` its static equilibrium.
::testing::AssertionResult atStaticEquilibrium(InterpretedModel& model,
                                               InterpretedModel::State& y) {
  model.setOperatingPoint(100);
  std::string message;
  if (!rt::staticEquilibrium(model, y, message)) return ::testing::AssertionFailure() << message;
  return ::testing::AssertionSuccess();
}

// The friction arm of the hysteresis test: asymmetric friction, the
// alternator's load stepped up and down over 3 s, the belt well damped.
std::optional<ir::Model> steppedFrictionArm() {
  return compileOrFail(drive(-90,
                             "table(time) { 0 s: 0 N*m  1 s: 10 N*m  2 s: 0 N*m  3 s: 10 N*m }",
                             "friction_loading = 0.3 N*m  friction_unloading = 0.2 N*m", 50));
}

// (a) The static equilibrium of the arm against an independent moment
// balance. With no load torques every span carries the same force F, whose
// stretches add up to the change of the belt path length L (from the
// lowering's wrap angles and span lengths), so F = F0 + EA (L - L0) / sum l0;
// the belt's moment on the arm is -(F - m' v^2) dL/d(angle) (by central
// differences here; the wrapped belt carries its centrifugal tension m' v^2
// itself, physics.md §2: 3.6 N at the belt's 6 m/s), and the spring's is
// M0 - k (angle - angle0). Bisection finds where
// they balance; the model (Newton's method on the equations of motion with
// the exact partials of the geometry) must find the same angle.
TEST(Tensioner, StaticEquilibriumMatchesTheMomentBalance) {
  const double nominal = -90;  // deg, the arm points down from the pivot
  const auto reference = compileOrFail(drive(nominal, "0 N*m", "friction = 0 N*m"));
  ASSERT_TRUE(reference);
  const double L0 = reference->belt.length;
  double freeLength = 0;
  for (const ir::Span& s : reference->spans) freeLength += s.length;
  const double F0 = 300, EA = 120e3, M0 = 5, k = 10;
  const double centrifugal = 0.1 * 6.0 * 6.0;  // m' v^2, v = 60 mm * 100 rad/s
  const int into = reference->tensioners[0].intoBelt;
  const auto beltLength = [&](double degrees) {
    return compileOrFail(drive(degrees, "0 N*m", "friction = 0 N*m"))->belt.length;
  };
  const auto balance = [&](double degrees) {
    const double h = 1e-4;  // deg
    const double slope = (beltLength(degrees + h) - beltLength(degrees - h)) / (2 * h * kDegree);
    const double force = F0 + EA * (beltLength(degrees) - L0) / freeLength;
    const double spring = into * M0 - k * (degrees - nominal) * kDegree;
    return spring - (force - centrifugal) * slope;
  };
  // Where the idler still presses the belt: the spring wins at the low end,
  // the belt at the high end.
  double low = nominal - 3, high = nominal + 15;
  ASSERT_LT(balance(low) * balance(high), 0);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (balance(mid) * balance(low) > 0 ? low : high) = mid;
  }
  const double handAngle = (0.5 * (low + high) - nominal) * kDegree;  // from the nominal angle

  InterpretedModel model(*reference);
  InterpretedModel::State y(model.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(model, y));
  const double modelAngle = y[reference->tensioners[0].coordinate];
  // Central differences of L with h = 1e-4 deg err by ~h^2 L'''/6 ~ 1e-12 in
  // the slope; the bisection by 40 / 2^60 deg.
  EXPECT_NEAR(modelAngle, handAngle, 1e-8);
  std::vector<double> out(model.outputColumns().size());
  model.outputs(0, y, out.data());
  const double F = out[column(model, "Crank->Idler.force")];
  EXPECT_NEAR(out[column(model, "Idler->Alt.force")], F, 1e-9);
  EXPECT_NEAR(out[column(model, "Alt->Crank.force")], F, 1e-9);
  std::cout << "arm at " << modelAngle / kDegree << " deg (hand: " << handAngle / kDegree
            << " deg), belt force " << F << " N\n";
}

// (a, by the belt's length) The belt given by its unstretched length L_free
// instead of the installation tension: the spans then carry
// F = EA (L(angle) - L_free) / sum l0 (F_0 = EA (L0 - L_free) / sum l0 in the
// nominal layout), and the spring finds the arm's angle as in (a). L_free is
// 2 mm short of the nominal layout (F_0 about 400 N).
TEST(Tensioner, TheSpringSetsTheTensionOfABeltGivenByItsLength) {
  const double nominal = -90;
  const auto reference = compileOrFail(drive(nominal, "0 N*m", "friction = 0 N*m"));
  ASSERT_TRUE(reference);
  const double L0 = reference->belt.length;
  double spans = 0;
  for (const ir::Span& s : reference->spans) spans += s.length;
  const double EA = 120e3, M0 = 5, k = 10, centrifugal = 0.1 * 6.0 * 6.0;
  const double free = L0 - 2e-3;
  const int into = reference->tensioners[0].intoBelt;
  const auto byLength = [&](double degrees) {
    std::string text = drive(degrees, "0 N*m", "friction = 0 N*m");
    std::ostringstream length;
    length.precision(17);
    length << "length = " << free * 1e3 << " mm";
    text.replace(text.find("tension = 300 N"), 15, length.str());
    return text;
  };
  const auto beltLength = [&](double degrees) {
    return compileOrFail(drive(degrees, "0 N*m", "friction = 0 N*m"))->belt.length;
  };
  const auto balance = [&](double degrees) {
    const double h = 1e-4;
    const double slope = (beltLength(degrees + h) - beltLength(degrees - h)) / (2 * h * kDegree);
    const double force = EA * (beltLength(degrees) - free) / spans;
    return into * M0 - k * (degrees - nominal) * kDegree - (force - centrifugal) * slope;
  };
  double low = nominal - 3, high = nominal + 15;
  ASSERT_LT(balance(low) * balance(high), 0);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (balance(mid) * balance(low) > 0 ? low : high) = mid;
  }
  const double handAngle = (0.5 * (low + high) - nominal) * kDegree;
  const auto model = compileOrFail(byLength(nominal));
  ASSERT_TRUE(model);
  EXPECT_NEAR(model->belt.tension, EA * 2e-3 / spans, 1e-9);  // F_0 of the nominal layout
  InterpretedModel m(*model);
  InterpretedModel::State y(m.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(m, y));
  EXPECT_NEAR(y[model->tensioners[0].coordinate], handAngle, 1e-8);
  std::cout << "belt by its length: F_0 " << model->belt.tension << " N, arm at "
            << y[model->tensioners[0].coordinate] / kDegree
            << " deg from nominal (hand: " << handAngle / kDegree << " deg)\n";
}

// An arm without friction slides freely: no stick-slip modes, no events.
// Driven uniformly with no loads, the drive stays in its static equilibrium
// (the closed form: nothing moves), where a stuck mode with an empty band
// made the arm come to rest and break loose at every step (2.65 million
// events for 4 engine cycles before; issue 10's bad input).
TEST(Tensioner, AFrictionlessArmSlidesFreely) {
  const auto ir = compileOrFail(drive(-90, "0 N*m", "friction = 0 N*m"));
  ASSERT_TRUE(ir);
  InterpretedModel model(*ir);
  EXPECT_EQ(model.guardCount(), 3);  // the spans' slack guards only
  InterpretedModel::State y(model.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(model, y));
  const InterpretedModel::State start = y;
  const std::size_t locked = column(model, "T.locked");
  std::vector<double> out(model.outputColumns().size());
  double largestLocked = 0;
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-9, 1e-12});
  model.resetModes(0, y);
  const rt::SimulationResult r =
      rt::simulate(integrator, model, 0.0, y, 1.0, rt::OutputGrid{0, 1e-3, 1001},
                   [&](double time, const InterpretedModel::State& state) {
                     model.outputs(time, state, out.data());
                     largestLocked = std::max(largestLocked, out[locked]);
                   });
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.events, 0);
  // The steps are bounded by the belt's stiffness (the explicit method's
  // stability limit, about 2 000 for this second), not by events: before,
  // every step ended at one.
  EXPECT_LT(r.stats.steps, 20000);
  EXPECT_EQ(largestLocked, 0);
  // The static equilibrium is found to about 1e-12 of the residual; from
  // there the motion stays within that of rest.
  for (int i = 0; i < model.stateSize(); ++i) EXPECT_NEAR(y[i], start[i], 1e-9) << i;
}

// A chattering guard is named with the place of its element in the drive
// file (issue 10's bad input). The detection is made strict here (a second
// event within 10 s counts as chattering), so that the friction arm's first
// ordinary stick-slip events trip it.
TEST(Tensioner, AChatteringGuardIsNamedWhereItsElementIsDeclared) {
  const auto ir = steppedFrictionArm();
  ASSERT_TRUE(ir);
  InterpretedModel model(*ir);
  InterpretedModel::State y(model.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(model, y));
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-9, 1e-12});
  model.resetModes(0, y);
  rt::EventOptions strict;
  strict.maxEventsPerInterval = 1;
  strict.chatteringInterval = 10;
  const rt::SimulationResult r = rt::simulate(
      integrator, model, 0.0, y, 3.0, rt::OutputGrid{0, 1e-3, 3001},
      [](double, const InterpretedModel::State&) {}, strict);
  ASSERT_FALSE(r.ok) << r.events << " events";
  EXPECT_NE(r.message.find("chattering"), std::string::npos) << r.message;
  // The tensioner T is declared at line 5, column 13 of the drive.
  EXPECT_NE(r.message.find("' (test.belt:5:13) at t = "), std::string::npos) << r.message;
  std::cout << r.message << "\n";
}

// An arm whose equilibrium lies beyond its stop (the drive of test (a) puts it
// 7.8 deg above the nominal angle, the stop is at 5 deg): every operating
// point reports it, naming the tensioner and the angles, and the run goes on.
TEST(Tensioner, EquilibriumBeyondTheStopIsReportedPerOperatingPoint) {
  std::string text = drive(-90, "0 N*m", "friction = 0 N*m  stops = [-95, -85] deg");
  text.replace(
      text.find("  route"), 0,
      "  analysis Sweep { speed = [700, 900] rpm  settle = 0 cycles  record = 1 cycles }\n");
  const auto ir = compileOrFail(text);
  ASSERT_TRUE(ir);
  rt::RunOptions options;
  options.outputDirectory = BELTC_BUILD_DIR "/tests/physics/beyond-the-stop";
  options.quiet = true;
  std::filesystem::remove_all(options.outputDirectory);
  EXPECT_EQ(interp::simulate(*ir, options), 2);  // failed at run time
  std::ifstream in(options.outputDirectory + "/summary.csv");
  std::string line;
  std::getline(in, line);  // header
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    // After where the tensioner is declared (test.belt:5:13), as the checker says it.
    EXPECT_NE(line.find("failed: test.belt:5:13: tensioner T would have to pass its upper end stop "
                        "to reach its equilibrium: the arm would be at -82 deg, the stop is at "
                        "-85 deg"),
              std::string::npos)
        << line;
  }
  EXPECT_EQ(rows, 2);
}

// A drive run by the interpreter from its static equilibrium at 800 rpm for
// `duration` (DOPRI5, tight tolerances): the result, and the state where the
// run ended, from the dense output of the step that ended it.
struct RunToTheEnd {
  rt::SimulationResult result;
  InterpretedModel::State state;
};
RunToTheEnd runAt800Rpm(const ir::Model& ir, double duration) {
  InterpretedModel model(ir);
  model.setOperatingPoint(800 * 2 * kPi / 60);
  InterpretedModel::State y(model.stateSize());
  std::string why;
  EXPECT_TRUE(rt::staticEquilibrium(model, y, why)) << why;
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-9, 1e-12});
  const long samples = std::lround(duration / 1e-3) + 1;
  RunToTheEnd run{
      rt::simulate(integrator, model, 0.0, y, duration, rt::OutputGrid{0, 1e-3, samples},
                   [](double, const InterpretedModel::State&) {}),
      y};
  integrator.denseOutput(run.result.timeReached, run.state);
  return run;
}

// An arm's pulley swinging into another pulley ends the operating point where
// the two discs touch: the event is located on the dense output, so at the
// reported time the centres are r + r_o = 65 mm apart (the drive:
// tests/differential/drives/arm-contact.belt). Without the load step the arm
// stays clear and the run goes to its end.
TEST(Tensioner, PulleyTouchingAnotherEndsTheRunWhereTheyTouch) {
  const std::string text =
      testing::readFile(testing::sourcePath("tests/differential/drives/arm-contact.belt"));
  for (const bool step : {true, false}) {
    std::string drive = text;
    if (!step) drive.replace(drive.find("25 ms: 40 N*m"), 13, "25 ms: 2 N*m");
    const auto ir = compileOrFail(drive);
    ASSERT_TRUE(ir);
    ASSERT_EQ(ir->tensioners[0].contacts.size(), 1u);  // the alternator only
    const RunToTheEnd run = runAt800Rpm(*ir, 0.1);
    const rt::SimulationResult& r = run.result;
    if (!step) {
      EXPECT_TRUE(r.ok) << r.message;
      continue;
    }
    ASSERT_FALSE(r.ok);
    EXPECT_NE(r.message.find("pulley Idler on the arm of tensioner T touches pulley Alt"),
              std::string::npos)
        << r.message;
    EXPECT_GT(r.timeReached, 0.025);
    EXPECT_LT(r.timeReached, 0.035);
    const ir::Tensioner& t = ir->tensioners[0];
    const double angle = t.nominalAngle + run.state[t.coordinate];
    const double x = t.pivot.x + t.armLength * std::cos(angle);
    const double yc = t.pivot.y + t.armLength * std::sin(angle);
    EXPECT_NEAR(std::hypot(x - 0.0, yc - 0.3), 0.065, 1e-9);
  }
}

// An arm that presses its pulley through the belt's opposite span ends the
// operating point where the pulley's disc touches the span: the right span is
// the line x = 50 mm, so at the reported time the idler's centre, placed by
// the arm angle from the state, is at x = 50 - 20 = 30 mm (the drive:
// tests/differential/drives/span-contact.belt). Without the load step the
// arm stays clear and the run goes to its end.
TEST(Tensioner, PulleyPressedThroughASpanEndsTheRunWhereItTouches) {
  const std::string text =
      testing::readFile(testing::sourcePath("tests/differential/drives/span-contact.belt"));
  for (const bool step : {true, false}) {
    std::string drive = text;
    if (!step) drive.replace(drive.find("25 ms: 12 N*m"), 13, "25 ms: .5 N*m");
    const auto ir = compileOrFail(drive);
    ASSERT_TRUE(ir);
    const ir::Tensioner& t = ir->tensioners[0];
    ASSERT_TRUE(t.contacts.size() == 1 && t.clearances.size() == 2);  // (Alt; two spans)
    const RunToTheEnd run = runAt800Rpm(*ir, 0.2);
    const rt::SimulationResult& r = run.result;
    if (!step) {
      EXPECT_TRUE(r.ok) << r.message;
      continue;
    }
    ASSERT_FALSE(r.ok);
    EXPECT_NE(
        r.message.find("span Alt->Crank touches pulley Idler, moved by the arm of tensioner T"),
        std::string::npos)
        << r.message;
    EXPECT_GT(r.timeReached, 0.04);
    EXPECT_LT(r.timeReached, 0.05);
    const double angle = t.nominalAngle + run.state[t.coordinate];
    EXPECT_NEAR(t.pivot.x + t.armLength * std::cos(angle), 0.030, 1e-9);
  }
}

// (b) A friction arm under a slowly rising and falling belt load: the arm
// sticks at each reversal until the belt's moment on it has changed by the
// friction's full band M_load + M_unload, and while it slides the moments
// balance on the friction limit: into(M_belt + M_spring) = -M_load on the way
// out of the belt and +M_unload on the way in. The loop's width in moment is
// the band, 0.5 N*m here (0.3 loading, 0.2 unloading).
TEST(Tensioner, FrictionArmShowsAHysteresisLoopOfTheFrictionBand) {
  const double loading = 0.3, unloading = 0.2;
  const auto ir = steppedFrictionArm();
  ASSERT_TRUE(ir);
  InterpretedModel model(*ir);
  InterpretedModel::State y(model.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(model, y));
  const ir::Tensioner& t = ir->tensioners[0];
  const std::size_t belt = column(model, "T.belt_torque"), locked = column(model, "T.locked"),
                    angle = column(model, "T.angle");
  struct Sample {
    double t, belt, spring, angle;
    bool locked;
  };
  std::vector<Sample> samples;
  std::vector<double> out(model.outputColumns().size());
  rt::DormandPrince54<InterpretedModel> integrator(model, rt::Tolerances{1e-9, 1e-12});
  model.resetModes(0, y);
  const rt::SimulationResult r = rt::simulate(
      integrator, model, 0.0, y, 3.0, rt::OutputGrid{0, 1e-3, 3001},
      [&](double time, const InterpretedModel::State& state) {
        model.outputs(time, state, out.data());
        const double a = out[angle];
        samples.push_back(
            {time, out[belt],
             rt::springTorque(t.spring()->torque, t.spring()->rate, t.intoBelt, a, t.nominalAngle),
             a, out[locked] > 0.5});
      });
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.events, 3);
  double worstSliding = 0;
  int sliding = 0;
  for (const Sample& s : samples) {
    if (s.locked || s.t < 0.05) continue;
    ++sliding;
    const double pushIn = t.intoBelt * (s.belt + s.spring);
    const double limit = pushIn < 0 ? -loading : unloading;
    worstSliding = std::max(worstSliding, std::abs(pushIn - limit));
  }
  // Quasi-static: the arm's inertia and the belt damping add ~1e-3 N*m.
  EXPECT_GT(sliding, 500);
  EXPECT_LT(worstSliding, 0.02);
  // At the reversals (t = 1 s and 2 s) the arm is stuck; it breaks loose
  // only when the moment has crossed the whole band.
  std::vector<double> crossed;
  double stuckFrom = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double moment = t.intoBelt * (samples[i].belt + samples[i].spring);
    if (samples[i].locked && !samples[i - 1].locked)
      stuckFrom = t.intoBelt * (samples[i - 1].belt + samples[i - 1].spring);
    if (!samples[i].locked && samples[i - 1].locked && samples[i].t > 0.5)
      crossed.push_back(std::abs(moment - stuckFrom));
  }
  ASSERT_GE(crossed.size(), 2u);
  for (const double c : crossed) EXPECT_NEAR(c, loading + unloading, 0.02);
  const double stuckTo = stuckFrom + crossed.front();
  std::cout << sliding << " sliding samples within " << worstSliding
            << " N*m of the friction limit; the moment crossed " << crossed.front() << " and "
            << crossed.back() << " N*m while the arm stuck at the reversals (band "
            << loading + unloading << " N*m)\n";
  (void)stuckTo;
}

// (d) Energy: with damping, friction, stops and the hydraulic damper, the
// energy lost equals the work dissipated (no loads, the crank at constant
// speed, the arm thrown against its stop by an initial rate).
void checkEnergyBalance(const std::string& tensioner, double armRate) {
  const auto ir = compileOrFail(R"(drive Balance {
  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }
  pulley Crank { center = (0, 0) mm  radius = 60 mm  driven }
  pulley Alt { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2 }
)" + tensioner + R"(
  pulley Idler { on = T  radius = 25 mm  side = back  inertia = 2e-5 kg*m^2 }
  route Crank -> Idler -> Alt
})");
  ASSERT_TRUE(ir);
  InterpretedModel model(*ir);
  InterpretedModel::State y(model.stateSize());
  ASSERT_TRUE(atStaticEquilibrium(model, y));
  y[model.coordinateCount() + ir->tensioners[0].coordinate] = armRate;
  y[model.coordinateCount() + ir->pulleys[1].coordinate] = 30;  // the alternator too
  const testing::EnergyBalance b = testing::integrateEnergyBalance(model, y);
  ASSERT_TRUE(b.result.ok) << b.result.message;
  EXPECT_GT(b.result.events, 3);
  EXPECT_GT(b.dissipated, 0.2 * b.initial);
  EXPECT_LT(b.worst, 2e-6);
  std::cout << "energy " << b.initial << " J, dissipated " << b.dissipated
            << " J, largest imbalance " << b.worst << " of it, " << b.result.events << " events\n";
}

TEST(Tensioner, EnergyLostIsFrictionStopAndBeltDissipation) {
  checkEnergyBalance(R"(  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg
                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg
                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  friction = 1 N*m
                stops = [-95, -80] deg  stop_stiffness = 2000 N*m/rad  stop_damping = 50 N*m*s/rad^2 })",
                     30);
}

TEST(Tensioner, EnergyLostIsStopAndBeltDissipationWithoutFriction) {
  checkEnergyBalance(R"(  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg
                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg
                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  friction = 0 N*m
                stops = [-95, -80] deg  stop_stiffness = 2000 N*m/rad  stop_damping = 50 N*m*s/rad^2 })",
                     30);
}

TEST(Tensioner, EnergyLostIsDamperStopAndBeltDissipation) {
  checkEnergyBalance(
      R"(  tensioner T { type = hydraulic  pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg
                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg
                strut_attachment = 40 mm  strut_anchor = (-150, 160) mm  strut_preload = 100 N
                strut_rate = 5 N/mm  oil_stiffness = 500 N/mm  oil_damping = 2 N*s/mm
                stops = [-95, -80] deg  stop_stiffness = 2000 N*m/rad  stop_damping = 50 N*m*s/rad^2 })",
      -20);
}

// A locked arm (`locked = true`) is the drive with a fixed idler where the
// arm's nominal angle puts its pulley: the reference drive at 800 rpm, locked,
// against the same drive with the tensioner removed and its pulley on the
// fixed centre (-50, 120) mm, pivot (-50, 200) mm + 80 mm at -90 deg. Every
// figure the two share agrees (to 1e-9: the arm's centre comes from cos and
// sin, 5e-18 m away from the literal one).
TEST(Tensioner, ALockedArmIsTheDriveWithAFixedIdlerAtItsNominalPosition) {
  const std::string reference = testing::readExample("reference.belt");
  std::string locked = reference;
  const std::string stops = "stops = [-120, -60] deg";
  locked.replace(locked.find(stops), stops.size(), stops + "\n    locked = true");
  std::string fixed = reference;
  const std::size_t begin = fixed.find("  tensioner Tensioner {");
  fixed.erase(begin, fixed.find("  }\n", begin) + 4 - begin);
  fixed.replace(fixed.find("on = Tensioner"), 14, "center = (-50, 120) mm");
  const auto run = [](const std::string& text) {
    const auto ir = compileOrFail(text);
    EXPECT_TRUE(ir);
    EXPECT_TRUE(ir->tensioners.empty());
    InterpretedModel model(*ir);
    const rt::AnalysisSpec spec = runtimeAnalyses(*ir)[0];  // Idle, 800 rpm
    rt::OperatingPointResult r = rt::runOperatingPoint(model, spec, spec.speeds[0], nullptr);
    EXPECT_TRUE(r.ok) << r.message;
    std::map<std::string, rt::ColumnStatistics> byName;
    for (std::size_t i = 0; i < model.outputColumns().size(); ++i)
      byName[model.outputColumns()[i].name] = r.statistics[i];
    return byName;
  };
  const auto a = run(locked), b = run(fixed);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (const auto& [name, s] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    const rt::ColumnStatistics& t = b.at(name);
    for (const auto& [x, y] : {std::pair{s.min, t.min}, {s.max, t.max}, {s.mean(), t.mean()}}) {
      const double difference = std::abs(x - y) / std::max(1.0, std::abs(y));
      worst = std::max(worst, difference);
      EXPECT_LT(difference, 1e-9) << name;
    }
  }
  std::cout << "locked arm against the fixed idler: largest relative difference " << worst << "\n";
}

}  // namespace
}  // namespace beltc
