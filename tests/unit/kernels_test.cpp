#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/format.hpp"
#include "beltc/runtime/loads.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tables.hpp"

namespace beltc::rt {
namespace {

constexpr double kPi = std::numbers::pi;

// Numbers in messages: whole where they fit, three digits where they do not
// (a range of 1e300 operating points, a crank speed of -1e+300 rpm).
TEST(Format, WholeNumbersInMessages) {
  EXPECT_EQ(formatWhole(-1713.4), "-1713");
  EXPECT_EQ(formatWhole(2.5), "3");
  EXPECT_EQ(formatWhole(-2.5), "-3");
  EXPECT_EQ(formatWhole(1e300), "1e+300");
  EXPECT_EQ(formatWhole(-1e300), "-1e+300");
  EXPECT_EQ(formatShort(0.00123456), "0.00123");
}

TEST(Tables, ClampedLinearInterpolation) {
  const std::vector<double> k = {1, 2, 4}, v = {10, 20, 0};
  EXPECT_EQ(interpolateClamped(k, v, 0), 10);
  EXPECT_EQ(interpolateClamped(k, v, 1.5), 15);
  EXPECT_EQ(interpolateClamped(k, v, 3), 10);
  EXPECT_EQ(interpolateClamped(k, v, 9), 0);
}

TEST(Tables, PeriodicInterpolationWrapsRound) {
  const std::vector<double> k = {kPi / 2, kPi}, v = {1, 3};
  EXPECT_DOUBLE_EQ(interpolatePeriodic(k, v, 2 * kPi, 0.75 * kPi), 2);
  // From the last key (pi, 3) over the wrap to the first (2.5 pi, 1).
  EXPECT_DOUBLE_EQ(interpolatePeriodic(k, v, 2 * kPi, 1.75 * kPi), 2);
  EXPECT_DOUBLE_EQ(interpolatePeriodic(k, v, 2 * kPi, -0.25 * kPi), 2);
  EXPECT_DOUBLE_EQ(interpolatePeriodic(k, v, 2 * kPi, 4 * kPi + kPi / 2), 1);
  // The mean of the triangle: (1 + 3) / 2.
  EXPECT_DOUBLE_EQ(periodicMean(k, v, 2 * kPi), 2);
}

TEST(Loads, KindsAndMeans) {
  const std::vector<double> k = {0, 1}, v = {2, 4};
  const LoadTorque constant{LoadKind::Constant, 3, {}, {}};
  EXPECT_EQ(constant.at(5, 1.0), 3);
  EXPECT_EQ(constant.mean(), 3);
  const LoadTorque overTime{LoadKind::OverTime, 0, k, v};
  EXPECT_EQ(overTime.at(0.5, 0.0), 3);
  EXPECT_EQ(overTime.at(7, 0.0), 4);  // held after the table
  EXPECT_EQ(overTime.mean(), 2);    // the value at the start
  const LoadTorque none;
  EXPECT_EQ(none.at(1, 1.0), 0);
}

TEST(Excitation, OrdersByRecurrenceEqualTheDirectSeries) {
  const double omega = 83.7758;
  const std::vector<HarmonicCoefficients> h = {harmonic(0.5, 1e-3, 0.2), harmonic(2, 0.016, 0),
                                               harmonic(4, 0.0018, -1.1), harmonic(7.5, 1e-4, 3)};
  const double orders[] = {0.5, 2, 4, 7.5}, amplitudes[] = {1e-3, 0.016, 0.0018, 1e-4},
               phases[] = {0.2, 0, -1.1, 3};
  for (double t = 0; t < 3; t += 0.0137) {
    double angle = 0, rate = 0;
    for (int i = 0; i < 4; ++i) {
      angle += amplitudes[i] * std::sin(orders[i] * omega * t + phases[i]);
      rate += amplitudes[i] * orders[i] * omega * std::cos(orders[i] * omega * t + phases[i]);
    }
    const CrankMotion m = orderExcitation(h, omega, t);
    EXPECT_NEAR(m.angle, angle, 1e-15);
    EXPECT_NEAR(m.rate, rate, 1e-12);
  }
}

TEST(Excitation, PeriodicSplineConvergesAtFourthOrder) {
  // A smooth periodic cycle sampled at n knots. The cubic spline's error is
  // bounded by 5/384 h^4 max|f(4)| (~9e-6 for n = 72 here) and falls 16-fold
  // when the knots double; its slope converges at third order.
  const double period = 4 * kPi;
  const auto f = [](double a) { return 0.016 * std::sin(2 * a) + 0.0018 * std::sin(4 * a + 0.3); };
  const auto df = [](double a) { return 0.032 * std::cos(2 * a) + 0.0072 * std::cos(4 * a + 0.3); };
  const auto maxErrors = [&](int n) {
    std::vector<double> x, y;
    for (int i = 0; i < n; ++i) {
      x.push_back(period * i / n);
      y.push_back(f(x.back()));
    }
    const PeriodicSpline s(x, y, period);
    EXPECT_DOUBLE_EQ(s.evaluate(x[5]).value, y[5]);  // interpolates the knots
    double value = 0, slope = 0;
    for (double a = -1; a < 30; a += 0.01) {  // also beyond one period, and before it
      const auto sample = s.evaluate(a);
      value = std::max(value, std::abs(sample.value - f(a)));
      slope = std::max(slope, std::abs(sample.slope - df(a)));
    }
    return std::pair{value, slope};
  };
  const auto [value72, slope72] = maxErrors(72);
  const auto [value144, slope144] = maxErrors(144);
  const double h = period / 72;
  EXPECT_LT(value72, 5.0 / 384 * std::pow(h, 4) * (0.016 * 16 + 0.0018 * 256));
  EXPECT_NEAR(value72 / value144, 16, 2);
  EXPECT_NEAR(slope72 / slope144, 8, 1.5);
}

TEST(Spans, TensionForceGuardAndEnergy) {
  const SpanParameters p = spanParameters(300, 120e3, 15, 0.2);
  EXPECT_DOUBLE_EQ(spanTension(p, 1e-4, 0.0), 300 + 120e3 * 1e-4 / 0.2);
  EXPECT_DOUBLE_EQ(spanTension(p, 0.0, 0.1), 300 + 15 * 0.1 / 0.2);
  EXPECT_EQ(spanForce(SpanMode::Slack, 100.0), 0);
  EXPECT_EQ(spanForce(SpanMode::Taut, -1.0), -1);  // until the event is located
  EXPECT_EQ(spanModeOf(-1), SpanMode::Slack);
  EXPECT_EQ(spanGuard(SpanMode::Slack, -5), 5);
  EXPECT_EQ(otherSpanMode(SpanMode::Taut), SpanMode::Slack);
  // Strain energy: the integral of the force, constant once the span is slack.
  const double slack = -300 * 0.2 / 120e3;
  EXPECT_NEAR(spanStrainEnergy(p, slack), -0.5 * 300 * 300 * 0.2 / 120e3, 1e-15);
  EXPECT_EQ(spanStrainEnergy(p, 2 * slack), spanStrainEnergy(p, slack));
  const double h = 1e-7, x = 3e-4;
  EXPECT_NEAR((spanStrainEnergy(p, x + h) - spanStrainEnergy(p, x - h)) / (2 * h),
              spanTension(p, x, 0.0), 1e-6);
}

TEST(Spans, BeltTorqueAndHubLoad) {
  // On a fixed centre: Q = r (F_leave - F_arrive).
  EXPECT_DOUBLE_EQ(beltTorque(0.05, 400.0, -1, 300, 1), 0.05 * 100);
  EXPECT_DOUBLE_EQ(coordinateAcceleration(2, 10.0, 4), 3);
  // A pulley wrapped by half a turn: both spans pull the same way.
  EXPECT_DOUBLE_EQ(hubLoad(300, 0, 1, 300, 0, -1, 0), 600);
  // Less the centrifugal part m' v^2 of each.
  EXPECT_DOUBLE_EQ(hubLoad(300, 0, 1, 300, 0, -1, 50), 500);
  // A straight pass (no wrap) carries no load.
  EXPECT_DOUBLE_EQ(hubLoad(300, 1, 0, 300, 1, 0, 0), 0);
}

}  // namespace
}  // namespace beltc::rt

#include "beltc/runtime/linear.hpp"

namespace beltc::rt {
namespace {

TEST(Linear, LuSolvesWithPivoting) {
  DenseLu lu;
  ASSERT_TRUE(lu.factor(3, {0, 2, 1, 1, 1, 1, 4, -1, 2}));  // a zero first pivot
  std::vector<double> b = {5, 5, 9};                        // x = (1, 1, 3)
  lu.solve(b);
  EXPECT_NEAR(b[0], 1, 1e-14);
  EXPECT_NEAR(b[1], 1, 1e-14);
  EXPECT_NEAR(b[2], 3, 1e-14);
  EXPECT_FALSE(lu.factor(2, {1, 2, 2, 4}));
}

TEST(Linear, NewtonConvergesOnBadlyScaledNonlinearEquations) {
  // x^3 = 8 and 1e6 (y - x) = 0, from far away: the root (2, 2).
  std::vector<double> x = {10, -5};
  const NewtonResult r = solveNewton(x, [](const std::vector<double>& v, std::vector<double>& out) {
    out = {v[0] * v[0] * v[0] - 8, 1e6 * (v[1] - v[0])};
    return true;
  });
  ASSERT_TRUE(r.converged) << r.why;
  EXPECT_NEAR(x[0], 2, 1e-12);
  EXPECT_NEAR(x[1], 2, 1e-12);
  EXPECT_LT(r.iterations, 20);
  std::vector<double> none = {1};
  const NewtonResult failed =
      solveNewton(none, [](const std::vector<double>& v, std::vector<double>& out) {
        out = {v[0] * v[0] + 1};  // no real root
        return true;
      });
  EXPECT_FALSE(failed.converged);
  EXPECT_FALSE(failed.why.empty());
}

}  // namespace
}  // namespace beltc::rt

// ---------------------------------------------------------------- tensioners

#include "beltc/runtime/rig.hpp"
#include "beltc/runtime/tensioner.hpp"

namespace beltc::rt {
namespace {

constexpr double kTensionerDegree = std::numbers::pi / 180;

TEST(Tensioner, StrutKinematicsMatchFiniteDifferences) {
  const Point pivot{-0.05, 0.2}, anchor{-0.15, 0.14};
  const double angle = -80 * kTensionerDegree, h = 1e-6;
  const StrutGeometry s = strutGeometry(pivot, 0.06, angle, anchor);
  const ArmPosition p = armPosition(pivot, 0.06, angle);
  EXPECT_NEAR(s.length, std::hypot(p.center.x - anchor.x, p.center.y - anchor.y), 1e-16);
  const double central = (strutGeometry(pivot, 0.06, angle + h, anchor).length -
                          strutGeometry(pivot, 0.06, angle - h, anchor).length) /
                         (2 * h);
  EXPECT_NEAR(s.lengthPerAngle, central, 1e-9);  // O(h^2) ~ 1e-13
}

TEST(Tensioner, FrictionModesAndGuards) {
  const Friction f{0.3, 0.2};  // loading (out of the belt), unloading (into it)
  for (const int into : {1, -1}) {
    // At rest: held while the push into the belt stays within [-0.3, 0.2].
    EXPECT_EQ(modeAtRest(f, into, into * 0.19), ArmMode::Stuck);
    EXPECT_EQ(modeAtRest(f, into, into * 0.21), ArmMode::SlidingIn);
    EXPECT_EQ(modeAtRest(f, into, -into * 0.29), ArmMode::Stuck);
    EXPECT_EQ(modeAtRest(f, into, -into * 0.31), ArmMode::SlidingOut);
    // Stuck: the friction balances the rest; its guards cross zero at the limits.
    EXPECT_EQ(frictionTorque(f, ArmMode::Stuck, into, 0.1), -0.1);
    EXPECT_NEAR(frictionGuard(f, ArmMode::Stuck, 0, into, 0, into * 0.2), 0, 1e-16);
    EXPECT_NEAR(frictionGuard(f, ArmMode::Stuck, 1, into, 0, -into * 0.3), 0, 1e-16);
    // Sliding: the friction opposes the motion; the guard is the rate.
    EXPECT_EQ(frictionTorque(f, ArmMode::SlidingIn, into, 5.0), -into * 0.2);
    EXPECT_EQ(frictionTorque(f, ArmMode::SlidingOut, into, 5.0), into * 0.3);
    EXPECT_GT(frictionGuard(f, ArmMode::SlidingIn, 0, into, into * 1e-3, 0), 0);
    EXPECT_LT(frictionGuard(f, ArmMode::SlidingIn, 0, into, -into * 1e-3, 0), 0);
    EXPECT_EQ(modeOfRate(f, into, into * 1e-3, 0), ArmMode::SlidingIn);
    EXPECT_EQ(modeOfRate(f, into, -into * 1e-3, 0), ArmMode::SlidingOut);
    // The power lost is the friction times the speed.
    EXPECT_EQ(frictionDissipation(f, ArmMode::SlidingOut, -2.0), 0.6);
  }
}

TEST(Tensioner, HuntCrossleyStopsPushOutAndNeverPull) {
  const StopParameters p{-0.1, 0.1, 1e4, 300};
  EXPECT_EQ(stopModeOf(p, 0.0), StopMode::Free);
  EXPECT_EQ(stopTorque(p, StopMode::Free, 0.0, 1.0), 0.0);
  // 1 mrad into the upper stop, moving in: k d + c d v, pushing back (clockwise).
  EXPECT_NEAR(stopTorque(p, StopMode::AtMax, 0.101, 2.0), -(1e4 * 1e-3 + 300 * 1e-3 * 2), 1e-12);
  // Leaving fast: the damping would pull; the contact gives no torque instead.
  EXPECT_EQ(stopTorque(p, StopMode::AtMax, 0.101, -100.0), 0.0);
  // The lower stop pushes counter-clockwise.
  EXPECT_GT(stopTorque(p, StopMode::AtMin, -0.101, -1.0), 0);
  // Guards: reaching the stop at the limit angle, leaving it at the same place.
  EXPECT_EQ(stopGuard(p, StopMode::Free, 1, 0.1), 0.0);
  EXPECT_EQ(stopGuard(p, StopMode::AtMax, 1, 0.1), 0.0);
  EXPECT_EQ(switchStop(StopMode::Free, 1), StopMode::AtMax);
  EXPECT_EQ(switchStop(StopMode::AtMax, 1), StopMode::Free);
  EXPECT_NEAR(stopEnergy(p, StopMode::AtMax, 0.101), 0.5 * 1e4 * 1e-6, 1e-15);
}

TEST(Tensioner, CheckValveAndMaxwellRate) {
  const StrutParameters p{400, 15e3, 0.1, 2e6, 8e3};
  // Open while extending, closed while pressed together or still loaded.
  EXPECT_EQ(valveModeOf(0.0, 0.01), ValveMode::Open);
  EXPECT_EQ(valveModeOf(0.0, -0.01), ValveMode::Closed);
  EXPECT_EQ(valveModeOf(5.0, 0.01), ValveMode::Closed);
  // At rest it stays open: it closes at a contraction of 1 um/s.
  EXPECT_EQ(valveModeOf(0.0, 0.0), ValveMode::Open);
  EXPECT_EQ(valveModeOf(0.0, -0.9e-6), ValveMode::Open);
  EXPECT_EQ(valveModeOf(0.0, -1.1e-6), ValveMode::Closed);
  EXPECT_GT(valveGuard(ValveMode::Open, 0.0, -0.9e-6), 0.0);
  EXPECT_LT(valveGuard(ValveMode::Open, 0.0, -1.1e-6), 0.0);
  EXPECT_EQ(hydraulicForceRate(p, ValveMode::Open, 0.0, -0.01), 0.0);
  // dF/dt = c (-dx/dt - F/d), eqs 11-12.
  EXPECT_NEAR(hydraulicForceRate(p, ValveMode::Closed, 80.0, -0.01), 2e6 * (0.01 - 0.01), 1e-9);
  EXPECT_EQ(strutSpringForce(p, 0.1), 400.0);
  EXPECT_NEAR(strutSpringForce(p, 0.099), 415.0, 1e-9);
  EXPECT_NEAR(hydraulicDissipation(p, ValveMode::Closed, 80.0), 0.8, 1e-15);
}

TEST(Tensioner, InfeasibleArmPositionsAreNamed) {
  const StopParameters stops{-1.6, -1.5, 1e4, 300};
  const PulleyDisc own{"Idler", {0, 0}, 0.03};
  const std::vector<PulleyDisc> others = {{"Pump", {0.1, 0}, 0.05}, {"Alt", {0.05, 0.01}, 0.03}};
  EXPECT_EQ(armInfeasibility("T", &stops, -1.55, own, std::span(others.data(), 1)), "");
  const std::string beyond = armInfeasibility("T", &stops, -1.4, own, std::span(others.data(), 1));
  EXPECT_NE(beyond.find("would have to pass its upper end stop"), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("-80 deg"), std::string::npos) << beyond;
  const std::string through = armInfeasibility("T", nullptr, -1.4, own, others);
  EXPECT_NE(through.find("move pulley Idler through pulley Alt"), std::string::npos) << through;
}

// The clearance guard is the squared distance from the pulley's centre to the
// span's straight part, less its radius squared: the segment from the
// tangent point (eq. 1) along the span, checked against the tangent point and
// the segment distance of geometry.hpp at points before, beside and beyond it.
TEST(Tensioner, ClearanceGuardIsTheSquaredDistanceToTheSpan) {
  for (const double rho : {-0.05, 0.03}) {
    for (const double g : {-2.5, -0.3, 0.0, 1.2, 3.0}) {
      const Point c{0.01, -0.02}, e{std::cos(g), std::sin(g)};
      const double l = 0.2, r = 0.025;
      const Point a = tangentPoint(c, rho, g), b{a.x + l * e.x, a.y + l * e.y};
      for (const double along : {-0.1, 0.0, 0.07, 0.2, 0.35})
        for (const double across : {-0.04, 0.0, 0.01, 0.03}) {
          const Point p{a.x + along * e.x - across * e.y, a.y + along * e.y + across * e.x};
          const double d = distanceToSegment(p, a, b);
          EXPECT_NEAR(clearanceGuard(c, rho, e, l, p, r), d * d - r * r, 1e-15);
        }
    }
  }
  EXPECT_EQ(clearanceGuardName("Alt->Crank", "Idler"), "span Alt->Crank touching Idler");
  const std::string why = clearanceMessage("T", "Alt->Crank", "Idler", -0.95, 0.0447);
  EXPECT_EQ(why,
            "at t = 0.0447 s span Alt->Crank touches pulley Idler, moved by the arm of tensioner "
            "T (the arm at -54 deg): the belt model has no contact with a pulley it is not routed "
            "over; end stops would keep the arm clear");
  EXPECT_EQ(clearanceMessage("T1", "I2->I1", "Alt", -0.95, 0.0447, "T2"),
            "at t = 0.0447 s span I2->I1 touches pulley Alt, moved by the arms of tensioners T1 "
            "and T2 (the arm of T1 at -54 deg): the belt model has no contact with a pulley it is "
            "not routed over; end stops would keep the arm clear");
}

// The rig's prescribed arm motion: the pulley centre at s along the axis,
// and the angle's rate and acceleration consistent with it.
TEST(Tensioner, RigMotionFollowsTheAxis) {
  TensionerParameters t;
  t.pivot = {-0.05, 0.2};
  t.armLength = 0.08;
  t.nominalAngle = -90 * kTensionerDegree;
  const double direction = 10 * kTensionerDegree, amplitude = 2e-3,
               omega = 2 * std::numbers::pi * 7;
  const auto along = [&](double angle) {
    const ArmPosition p = armPosition(t.pivot, t.armLength, angle);
    const ArmPosition p0 = armPosition(t.pivot, t.armLength, t.nominalAngle);
    return (p.center.x - p0.center.x) * std::cos(direction) +
           (p.center.y - p0.center.y) * std::sin(direction);
  };
  const double h = 1e-6;
  for (const double time : {0.01, 0.03, 0.05, 0.11}) {
    const RigMotion m = rigMotion(t, direction, amplitude, omega, time);
    EXPECT_NEAR(along(m.angle), m.displacement, 1e-15);
    const RigMotion before = rigMotion(t, direction, amplitude, omega, time - h);
    const RigMotion after = rigMotion(t, direction, amplitude, omega, time + h);
    EXPECT_NEAR(m.rate, (after.angle - before.angle) / (2 * h), 1e-7 * std::abs(m.rate) + 1e-9);
    EXPECT_NEAR(m.acceleration, (after.rate - before.rate) / (2 * h),
                1e-6 * std::abs(m.acceleration) + 1e-6);
    EXPECT_NEAR(m.leverage, (along(m.angle + h) - along(m.angle - h)) / (2 * h), 1e-10);
  }
}

}  // namespace
}  // namespace beltc::rt
