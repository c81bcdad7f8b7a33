// The static design (`beltc design`, issue 11) against closed forms: the
// geometry of two equal and two unequal pulleys and of a back-side idler,
// the take-up against a numerical derivative of the belt length, the spring's
// moment against the tension it sets, the slip margin against
// Euler–Eytelwein by hand, and the designs that do not close.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "beltc/runtime/analysis.hpp"
#include "compiler/layout.hpp"
#include "compiler/results.hpp"
#include "design/design.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;
using testing::compiledModel;

// Two pulleys on the x axis, the driven one `distance` to the right; the belt
// `mass` kg/m, μ `friction`, the driven pulley's load `load` N*m; one
// operating point at `rpm`.
std::string twoPulleys(double crankRadius, double drivenRadius, double distance, double load,
                       double mass = 0.1, double friction = 0.5, double rpm = 3000) {
  std::ostringstream s;
  s.precision(17);
  s << "drive Two {\n"
    << "  belt B { EA = 120 kN  DA = 15 N*s  mass = " << mass << " kg/m  tension = 300 N"
    << "  friction = " << friction << " }\n"
    << "  pulley Crank { center = (0, 0) mm  radius = " << crankRadius << " mm  driven }\n"
    << "  pulley Alt { center = (" << distance << ", 0) mm  radius = " << drivenRadius
    << " mm  inertia = 1e-3 kg*m^2  load = " << load << " N*m }\n"
    << "  route Crank -> Alt\n"
    << "  analysis A { speed = " << rpm << " rpm }\n"
    << "}\n";
  return s.str();
}

design::OperatingPointDesign onlyPoint(const design::DriveDesign& d) {
  EXPECT_EQ(d.points.size(), 1u);
  return d.points.empty() ? design::OperatingPointDesign{} : d.points.front();
}

// Open belt on two pulleys of radii r1 >= r2 at centre distance C: the spans
// are sqrt(C^2 - (r1 - r2)^2) long, the larger pulley wraps pi + 2 asin((r1 -
// r2) / C) and the smaller pi - 2 asin(...), L = 2 l + r1 b1 + r2 b2.
void expectOpenBelt(double r1, double r2, double C) {
  const ir::Model m = compiledModel(twoPulleys(r1, r2, C, 0));
  const design::OperatingPointDesign p = onlyPoint(design::designOf(m));
  ASSERT_TRUE(p.closes());
  const double R1 = r1 * 1e-3, R2 = r2 * 1e-3, D = C * 1e-3;
  const double l = std::sqrt(D * D - (R1 - R2) * (R1 - R2));
  const double alpha = std::asin((R1 - R2) / D);
  const double b1 = kPi + 2 * alpha, b2 = kPi - 2 * alpha;
  ASSERT_EQ(p.spans.size(), 2u);
  for (const design::SpanDesign& s : p.spans) EXPECT_NEAR(s.length, l, 1e-14);
  EXPECT_NEAR(p.pulleys[0].wrap, b1, 1e-13);
  EXPECT_NEAR(p.pulleys[1].wrap, b2, 1e-13);
  EXPECT_NEAR(p.beltLength, 2 * l + R1 * b1 + R2 * b2, 1e-13);
  // The tangent points: on the common normal at angle alpha from the y
  // axis, and a span's ends l apart.
  for (const design::SpanDesign& s : p.spans) {
    EXPECT_NEAR(std::hypot(s.leavePoint.x - s.arrivePoint.x, s.leavePoint.y - s.arrivePoint.y), l,
                1e-14);
    EXPECT_NEAR(
        std::abs(std::abs(s.leavePoint.y) - (s.leavePoint.x < D / 2 ? R1 : R2) * std::cos(alpha)),
        0, 1e-14);
  }
}

TEST(Design, TwoEqualPulleysHaveTheCentreDistanceAsSpansAndHalfTurnsAsWraps) {
  expectOpenBelt(50, 50, 300);
}

TEST(Design, TwoUnequalPulleysMatchTheOpenBeltClosedForm) {
  expectOpenBelt(80, 40, 300);
}

// Two equal inner pulleys (radius r, at (-a, 0) and (a, 0)) and a back-side
// idler (radius ri, at (0, h)) pressing the upper span down: its spans are
// the crossed tangents of length sqrt(d^2 - (r + ri)^2), d = sqrt(a^2 + h^2);
// they run at phi = asin((r + ri) / d) - atan(h / a) below the horizontal,
// so the idler wraps 2 phi, each inner pulley pi + phi, and the lower span
// is 2 a long.
TEST(Design, ABackSideIdlerMatchesTheCrossedTangentClosedForm) {
  const double r = 0.05, ri = 0.03, a = 0.15, h = 0.07;
  const ir::Model m = compiledModel(
      "drive Back {\n"
      "  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N  friction = 0.8 }\n"
      "  pulley Left { center = (-150, 0) mm  radius = 50 mm  driven }\n"
      "  pulley Idler { center = (0, 70) mm  radius = 30 mm  side = back  inertia = 2e-5 kg*m^2 }\n"
      "  pulley Right { center = (150, 0) mm  radius = 50 mm  inertia = 1e-3 kg*m^2 }\n"
      "  route Left -> Idler -> Right\n"
      "  analysis A { speed = 1000 rpm }\n"
      "}\n");
  const design::OperatingPointDesign p = onlyPoint(design::designOf(m));
  ASSERT_TRUE(p.closes());
  const double d = std::hypot(a, h);
  const double crossed = std::sqrt(d * d - (r + ri) * (r + ri));
  const double phi = std::asin((r + ri) / d) - std::atan(h / a);
  ASSERT_EQ(p.spans.size(), 3u);
  EXPECT_NEAR(p.spans[0].length, crossed, 1e-14);
  EXPECT_NEAR(p.spans[1].length, crossed, 1e-14);
  EXPECT_NEAR(p.spans[2].length, 2 * a, 1e-14);
  EXPECT_NEAR(p.pulleys[0].wrap, kPi + phi, 1e-13);
  EXPECT_NEAR(p.pulleys[1].wrap, 2 * phi, 1e-13);
  EXPECT_NEAR(p.pulleys[2].wrap, kPi + phi, 1e-13);
  EXPECT_NEAR(p.beltLength, 2 * crossed + 2 * a + 2 * r * (kPi + phi) + ri * 2 * phi, 1e-13);
  // The idler grips the belt's flat back: the ribs' 0.8 without the wedge of
  // their 40 deg groove, 0.8 sin 20 deg.
  EXPECT_EQ(p.pulleys[0].friction, 0.8);
  EXPECT_NEAR(p.pulleys[1].friction, 0.8 * std::sin(20 * kDegree), 1e-16);
  EXPECT_NEAR(*p.pulleys[1].capstanLimit, std::exp(0.8 * std::sin(20 * kDegree) * 2 * phi), 1e-14);
}

// A mechanical tensioner pressing a back-side idler into the span between
// crank and alternator (the tensioner tests' drive); no loads, so that every
// span carries the same force.
std::string armDrive(const std::string& stops = "stops = [-120, -60] deg") {
  return "drive Arm {\n"
         "  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N  friction = 0.8 }\n"
         "  pulley Crank { center = (0, 0) mm  radius = 60 mm  driven }\n"
         "  pulley Alt { center = (0, 300) mm  radius = 40 mm  inertia = 1e-3 kg*m^2 }\n"
         "  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg\n"
         "                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg\n"
         "                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  friction = 0 N*m\n"
         "                " +
         stops +
         " }\n"
         "  pulley Idler { on = T  radius = 25 mm  side = back  inertia = 2e-5 kg*m^2 }\n"
         "  route Crank -> Idler -> Alt\n"
         "  analysis A { speed = 2000 rpm }\n"
         "}\n";
}

// The take-up dL/d(angle) against central differences of the belt length
// with the arm turned by +-h (the same layout functions): the error is
// about h^2 L''' / 6 ~ 1e-13 m/rad plus rounding 1e-16 L / h ~ 1e-10.
TEST(Design, TheTakeUpIsTheDerivativeOfTheBeltLength) {
  const ir::Model m = compiledModel(armDrive());
  const design::OperatingPointDesign p = onlyPoint(design::designOf(m));
  ASSERT_EQ(p.tensioners.size(), 1u);
  const ir::Tensioner& t = m.tensioners[0];
  const design::TensionerDesign& arm = p.tensioners[0];
  const auto lengthAt = [&](double angle) {
    std::vector<rt::Point> centres = layout::nominalCentres(m);
    centres[static_cast<std::size_t>(t.pulley)] = layout::armCentre(t, angle);
    std::vector<rt::Tangent<double>> tangents;
    EXPECT_TRUE(layout::spanTangents(m, m.loopSense, centres, tangents));
    return layout::beltLength(m, m.loopSense, tangents);
  };
  const double h = 1e-5;
  const double numerical = (lengthAt(arm.angle + h) - lengthAt(arm.angle - h)) / (2 * h);
  EXPECT_NEAR(arm.takeUp, t.intoBelt * numerical, 1e-9);
  EXPECT_GT(arm.takeUp, 0);
  // The layout at the equilibrium angle is the design's belt length.
  EXPECT_NEAR(lengthAt(arm.angle), p.beltLength, 1e-15);
  std::cout << "take-up " << arm.takeUp * 1e3 * kDegree << " mm/deg\n";
}

// The spring's moment balances the belt's: with one force F in every span
// (no loads), the belt turns the arm out of the belt with (F - m'v^2) times
// the take-up (virtual work, physics.md §2-3: the hub share); and F is the
// installation tension plus EA times the belt's stretch over the free span
// length, (L - L0) / sum l0 (eq. 6).
TEST(Design, TheSpringTorqueIsTheMomentOfTheTensionItSets) {
  const ir::Model m = compiledModel(armDrive());
  const design::OperatingPointDesign p = onlyPoint(design::designOf(m));
  ASSERT_TRUE(p.closes());
  const double F = p.spans[0].tension;
  for (const design::SpanDesign& s : p.spans) EXPECT_NEAR(s.tension, F, 1e-9);
  const design::TensionerDesign& arm = p.tensioners[0];
  EXPECT_NEAR(arm.springTorque, (F - p.centrifugal) * arm.takeUp, 1e-9 * arm.springTorque);
  double spans = 0;
  for (const ir::Span& s : m.spans) spans += s.length;
  EXPECT_NEAR(F, 300 + 120e3 * (p.beltLength - m.belt.length) / spans, 1e-8);
  // m'v^2 at 2000 rpm on the 60 mm crank.
  const double v = 0.06 * 2000 * kPi / 30;
  EXPECT_NEAR(p.centrifugal, 0.1 * v * v, 1e-12);
  // Within the stops [-120, -60] deg: the free arm is the stop into the belt.
  ASSERT_TRUE(arm.toFreeArm && arm.toLoadStop);
  EXPECT_NEAR(*arm.toFreeArm + *arm.toLoadStop, 60 * kDegree, 1e-12);
}

// Euler–Eytelwein with the centrifugal term (physics.md §6, eq. 13) by hand:
// on two equal pulleys with equal spans the load M moves M / (2 r) from the
// slack to the tight span, F_t,s = F_0 +- M / (2 r), and the slip margin is
// e^{mu pi} (F_s - m'v^2) / (F_t - m'v^2).
TEST(Design, TheSlipMarginIsTheCapstanLimitOverTheRatioNeeded) {
  const double r = 0.05, M = 5, mu = 0.5;
  const ir::Model m = compiledModel(twoPulleys(50, 50, 300, M, 0.1, mu, 3000));
  const design::OperatingPointDesign p = onlyPoint(design::designOf(m));
  ASSERT_TRUE(p.closes());
  const double v = r * 3000 * kPi / 30, centrifugal = 0.1 * v * v;
  const double tight = 300 + M / (2 * r), slack = 300 - M / (2 * r);
  const double margin = std::exp(mu * kPi) * (slack - centrifugal) / (tight - centrifugal);
  // The torque margin: (F_s - m'v^2)(e^{mu pi} - 1) over F_t - F_s = M / r.
  const double torqueMargin = (slack - centrifugal) * (std::exp(mu * kPi) - 1) / (M / r);
  // The span forces come out of Newton's method to about 1e-12 N (F / EA
  // of a stretch converged to 1e-17 m); 1e-9 N moves the ratio by 4e-12.
  for (const design::PulleyDesign& q : p.pulleys) {
    EXPECT_NEAR(q.effectiveTension, M / r, 1e-9);
    EXPECT_NEAR(q.requiredRatio, (tight - centrifugal) / (slack - centrifugal), 1e-11);
    ASSERT_TRUE(q.capstanLimit && q.slipMargin && q.torqueMargin);
    EXPECT_EQ(q.friction, mu);
    EXPECT_NEAR(*q.capstanLimit, std::exp(mu * kPi), 1e-12);
    EXPECT_NEAR(*q.slipMargin, margin, 1e-11);
    EXPECT_NEAR(*q.torqueMargin, torqueMargin, 1e-10);
  }
  // The hub loads: both spans along x, so F_t + F_s - 2 m'v^2.
  for (const design::PulleyDesign& q : p.pulleys)
    EXPECT_NEAR(q.hubLoad, tight + slack - 2 * centrifugal, 1e-9);
}

// The runs' `<pulley>.slip_margin` output is the same figure: at the static
// equilibrium of unequal pulleys it equals e^{mu beta} over the tension ratio
// by hand (beta the open belt's wraps), and on the reference drive, whose
// tensioner pulley has moved with its arm, the design's (at the wraps of the
// layout with the arm at its equilibrium angle) within 1e-12.
TEST(Design, TheRunsSlipMarginIsTheDesignsAtTheEquilibrium) {
  const double r1 = 0.08, r2 = 0.03, C = 0.3, M = 2, mu = 0.5, rpm = 3000;
  const ir::Model m = compiledModel(twoPulleys(80, 30, 300, M, 0.1, mu, rpm));
  interp::InterpretedModel model(m);
  model.setOperatingPoint(rpm * kPi / 30);
  interp::InterpretedModel::State y(model.stateSize());
  std::string message;
  ASSERT_TRUE(rt::staticEquilibrium(model, y, message)) << message;
  std::vector<double> out(model.outputColumns().size());
  model.setStaticMode(true);
  model.resetModes(0, y);
  model.outputs(0, y, out.data());
  model.setStaticMode(false);
  const double v = r1 * rpm * kPi / 30, centrifugal = 0.1 * v * v;
  const double f1 = out[testing::column(model, "Crank->Alt.force")];
  const double f2 = out[testing::column(model, "Alt->Crank.force")];
  const double tight = std::max(f1, f2), slack = std::min(f1, f2);
  const double alpha = std::asin((r1 - r2) / C);
  const double ratio = (tight - centrifugal) / (slack - centrifugal);
  EXPECT_NEAR(out[testing::column(model, "Crank.slip_margin")],
              std::exp(mu * (kPi + 2 * alpha)) / ratio, 1e-12);
  EXPECT_NEAR(out[testing::column(model, "Alt.slip_margin")],
              std::exp(mu * (kPi - 2 * alpha)) / ratio, 1e-12);

  // A pulley's own coefficient (`friction` on the pulley) is the design's
  // and the run's alike.
  std::string own = twoPulleys(80, 30, 300, M, 0.1, mu, rpm);
  own.replace(own.find("load ="), 6, "friction = 0.3  load =");
  const ir::Model ownFriction = compiledModel(own);
  const design::OperatingPointDesign ownPoint = onlyPoint(design::designOf(ownFriction));
  ASSERT_EQ(ownPoint.pulleys.size(), 2u);
  EXPECT_EQ(ownPoint.pulleys[1].friction, 0.3);
  EXPECT_EQ(ownPoint.pulleys[0].friction, mu);
  EXPECT_NEAR(*ownPoint.pulleys[1].slipMargin, std::exp(0.3 * (kPi - 2 * alpha)) / ratio, 1e-12);

  const ir::Model reference = compiledModel(testing::readExample("reference.belt"));
  const design::DriveDesign d = design::designOf(reference);
  interp::InterpretedModel r(reference);
  const design::OperatingPointDesign& idle = d.points.front();
  r.setOperatingPoint(idle.crankSpeed);
  interp::InterpretedModel::State z(r.stateSize());
  ASSERT_TRUE(rt::staticEquilibrium(r, z, message)) << message;
  std::vector<double> values(r.outputColumns().size());
  r.setStaticMode(true);
  r.resetModes(0, z);
  r.outputs(0, z, values.data());
  r.setStaticMode(false);
  ASSERT_EQ(idle.pulleys.size(), 7u);
  for (const design::PulleyDesign& q : idle.pulleys) {
    ASSERT_TRUE(q.slipMargin) << q.name;
    EXPECT_NEAR(values[testing::column(r, q.name + ".slip_margin")], *q.slipMargin,
                1e-12 * *q.slipMargin)
        << q.name;
  }
}

// A run whose pulley would slip says so: the alternator of the two-pulley
// example at 13.8 N*m (design_cli_tests: its slip margin is below 1 at the
// equilibrium) warns in its operating point; at its 3 N*m it does not.
TEST(Design, ARunWhosePulleyWouldSlipWarns) {
  for (const double load : {3.0, 13.8}) {
    std::string text = testing::readExample("two-pulley.belt");
    const std::size_t at = text.find("load = ", text.find("pulley Alternator"));
    text.replace(at, text.find('\n', at) - at, "load = " + std::to_string(load) + " N*m");
    const ir::Model m = compiledModel(text);
    interp::InterpretedModel model(m);
    const std::vector<rt::AnalysisSpec> analyses = runtimeAnalyses(m);
    const rt::OperatingPointResult r =
        rt::runOperatingPoint(model, analyses.front(), analyses.front().speeds.front(), nullptr);
    ASSERT_TRUE(r.ok) << r.message;
    bool found = false;
    for (const std::string& w : r.warnings)
      found = found || w.starts_with("pulley Alternator would slip: its slip margin falls below 1 "
                                     "(to ");
    EXPECT_EQ(found, load > 10) << load;
  }
}

// Without the belt's friction coefficient: no capstan limit, no margin.
TEST(Design, WithoutAFrictionCoefficientThereAreNoSlipMargins) {
  std::string text = twoPulleys(50, 50, 300, 5);
  const std::string friction = "  friction = 0.5";
  text.replace(text.find(friction), friction.size(), "");
  const design::OperatingPointDesign p = onlyPoint(design::designOf(compiledModel(text)));
  ASSERT_TRUE(p.closes());
  for (const design::PulleyDesign& q : p.pulleys) {
    EXPECT_FALSE(q.capstanLimit);
    EXPECT_FALSE(q.slipMargin);
  }
}

// A load the capstan law cannot pass: F_s - m'v^2 = 300 - 250 - 24.7 N
// against F_t - m'v^2 = 550 - 24.7 N, a ratio of 20.74 where e^{0.5 pi} = 4.81.
TEST(Design, APulleyThatSlipsKeepsTheDesignFromClosing) {
  const design::OperatingPointDesign p =
      onlyPoint(design::designOf(compiledModel(twoPulleys(50, 50, 300, 25))));
  ASSERT_FALSE(p.closes());
  ASSERT_EQ(p.problems.size(), 2u);  // both pulleys
  EXPECT_NE(p.problems[0].find("pulley Crank slips: it needs a tension ratio of 20.74"),
            std::string::npos)
      << p.problems[0];
  EXPECT_NE(p.problems[0].find("the capstan law allows e^(μβ) = 4.81"), std::string::npos)
      << p.problems[0];
}

// A load beyond the installation tension: M / r = 800 N, twice F_0, so the
// slack span carries nothing (F_t = 800 N, F_s = 0) and both pulleys slip.
TEST(Design, ASlackSpanKeepsTheDesignFromClosing) {
  const design::OperatingPointDesign p =
      onlyPoint(design::designOf(compiledModel(twoPulleys(50, 50, 300, 40))));
  ASSERT_TRUE(p.solved);
  ASSERT_EQ(p.problems.size(), 3u);
  EXPECT_EQ(p.problems[0],
            "span Crank->Alt is slack: the installation tension is too low for the loads");
  EXPECT_EQ(p.spans[0].tension, 0);
  EXPECT_NEAR(p.spans[1].tension, 800, 1e-9);
  EXPECT_EQ(*p.pulleys[0].slipMargin, 0);
}

// An arm whose equilibrium (-82 deg) lies beyond its free-arm stop at -85
// deg: the message of the runs.
TEST(Design, AnArmPastItsStopKeepsTheDesignFromClosing) {
  const design::OperatingPointDesign p =
      onlyPoint(design::designOf(compiledModel(armDrive("stops = [-120, -85] deg"))));
  ASSERT_FALSE(p.closes());
  ASSERT_FALSE(p.problems.empty());
  EXPECT_NE(p.problems[0].find("would have to pass its"), std::string::npos) << p.problems[0];
  EXPECT_TRUE(p.solved);
}

// A drive as a catalogue states it: pulleys by pitch diameter and by
// effective diameter, the belt by its effective length, all with the belt's
// pitch offset h = 0.9 mm: pitch radii d / 2, d_e / 2 + h (inner) and
// d_e / 2 - h (back side), the pitch length L_e + 2 pi h; the design the
// same as the drive given by pitch radii and pitch length.
TEST(Design, PulleysByDiameterAndEffectiveDiameterAreTheirPitchRadii) {
  const std::string catalogue =
      "drive Catalogue {\n"
      "  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  effective_length = 908 mm\n"
      "           pitch_offset = 0.9 mm  friction = 0.8 }\n"
      "  pulley Crank { center = (0, 0) mm  diameter = 120 mm  driven }\n"
      "  pulley Alt { center = (0, 300) mm  effective_diameter = 78.2 mm  inertia = 1e-3 kg*m^2 }\n"
      "  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg\n"
      "                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg\n"
      "                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  friction = 0 N*m }\n"
      "  pulley Idler { on = T  effective_diameter = 51.8 mm  side = back  inertia = 2e-5 kg*m^2 "
      "}\n"
      "  route Crank -> Idler -> Alt\n"
      "  analysis A { speed = 2000 rpm }\n"
      "}\n";
  const ir::Model m = compiledModel(catalogue);
  ASSERT_EQ(m.pulleys.size(), 3u);
  EXPECT_EQ(m.pulleys[0].radius, 0.06);
  EXPECT_NEAR(m.pulleys[1].radius, 0.0391 + 0.0009, 1e-16);
  EXPECT_NEAR(m.pulleys[2].radius, 0.0259 - 0.0009, 1e-16);
  EXPECT_NEAR(m.belt.freeLength, 0.908 + 2 * kPi * 0.0009, 1e-15);
  std::ostringstream pitch;
  pitch.precision(17);
  pitch << "drive Catalogue {\n"
        << "  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  length = "
        << m.belt.freeLength * 1e3 << " mm  friction = 0.8 }\n"
        << "  pulley Crank { center = (0, 0) mm  radius = 60 mm  driven }\n"
        << "  pulley Alt { center = (0, 300) mm  radius = " << m.pulleys[1].radius * 1e3
        << " mm  inertia = 1e-3 kg*m^2 }\n"
        << "  tensioner T { pivot = (-70, 200) mm  arm = 50 mm  angle = -90 deg\n"
        << "                inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg\n"
        << "                spring_rate = 10 N*m/rad  spring_torque = 5 N*m  friction = 0 N*m }\n"
        << "  pulley Idler { on = T  radius = " << m.pulleys[2].radius * 1e3
        << " mm  side = back  inertia = 2e-5 kg*m^2 }\n"
        << "  route Crank -> Idler -> Alt\n"
        << "  analysis A { speed = 2000 rpm }\n"
        << "}\n";
  const design::OperatingPointDesign a = onlyPoint(design::designOf(m));
  const design::OperatingPointDesign b = onlyPoint(design::designOf(compiledModel(pitch.str())));
  ASSERT_TRUE(a.closes());
  EXPECT_NEAR(a.beltLength, b.beltLength, 1e-12);
  EXPECT_NEAR(a.tensioners[0].angle, b.tensioners[0].angle, 1e-9);
  for (std::size_t k = 0; k < a.spans.size(); ++k)
    EXPECT_NEAR(a.spans[k].tension, b.spans[k].tension, 1e-6);
}

// A tensioner in catalogue form: the free arm at -60 deg (into the belt
// from the nominal -90 deg), the load stop at -120 deg, 2 N*m at the free
// arm and 6 N*m/rad: at the nominal angle 2 + 6 pi / 6 N*m, the stops
// [-120, -60] deg. The design is the one of the drive given so.
TEST(Design, ATensionerInCatalogueFormIsItsSpringAtTheNominalAngle) {
  std::string catalogue = armDrive("free_arm = -60 deg  load_stop = -120 deg");
  const std::string spring = "spring_rate = 10 N*m/rad  spring_torque = 5 N*m";
  catalogue.replace(catalogue.find(spring), spring.size(),
                    "spring_rate = 6 N*m/rad  free_arm_torque = 2 N*m");
  const ir::Model m = compiledModel(catalogue);
  ASSERT_EQ(m.tensioners.size(), 1u);
  const ir::Tensioner& t = m.tensioners[0];
  ASSERT_TRUE(t.spring() && t.stops && t.freeArm);
  EXPECT_EQ(t.intoBelt, 1);
  EXPECT_NEAR(t.spring()->torque, 2 + 6 * kPi / 6, 1e-14);
  EXPECT_NEAR(t.stops->min, -120 * kDegree, 1e-15);
  EXPECT_NEAR(t.stops->max, -60 * kDegree, 1e-15);

  std::ostringstream explicitSpring;
  explicitSpring.precision(17);
  explicitSpring << "spring_rate = 6 N*m/rad  spring_torque = " << 2 + 6 * kPi / 6 << " N*m";
  std::string given = armDrive();
  given.replace(given.find(spring), spring.size(), explicitSpring.str());
  const design::OperatingPointDesign a = onlyPoint(design::designOf(m));
  const design::OperatingPointDesign b = onlyPoint(design::designOf(compiledModel(given)));
  ASSERT_TRUE(a.closes());
  EXPECT_NEAR(a.tensioners[0].angle, b.tensioners[0].angle, 1e-12);
  EXPECT_NEAR(*a.tensioners[0].toFreeArm, *b.tensioners[0].toFreeArm, 1e-12);
  // At the free arm the spring has its 2 N*m.
  EXPECT_NEAR(a.tensioners[0].springTorque - 6 * *a.tensioners[0].toFreeArm, 2, 1e-12);
}

}  // namespace
}  // namespace beltc
