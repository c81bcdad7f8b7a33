// Tests of the hybrid-system driver simulate(): event location on the dense output, mode
// switches with and without state change, guards that dip inside one step, chattering,
// equidistant output across events, failure reports, and allocation per step.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "beltc/runtime/hybrid.hpp"
#include "beltc/runtime/integrators/bulirsch_stoer.hpp"
#include "beltc/runtime/integrators/cvode.hpp"
#include "beltc/runtime/integrators/dormand_prince.hpp"

namespace beltc_test {
long heapAllocations();  // integrator_tests.cpp
}

namespace {

using beltc::rt::BulirschStoer;
using beltc::rt::Cvode;
using beltc::rt::DormandPrince54;
using beltc::rt::EventOptions;
using beltc::rt::OutputGrid;
using beltc::rt::simulate;
using beltc::rt::SimulationResult;
using beltc::rt::Tolerances;

// smoothTolerance: the accuracy expected, at rtol = 1e-10, where a contact phase integrates
// a sinusoid (see SpringContactTimesAndContinuousOutputs for the measured values).
struct UseDormandPrince {
  static constexpr const char* name = "DOPRI5";
  template <class System>
  using Integrator = DormandPrince54<System>;
  static constexpr double smoothTolerance = 1e-8;
};
struct UseBulirschStoer {
  static constexpr const char* name = "GBS";
  template <class System>
  using Integrator = BulirschStoer<System>;
  static constexpr double smoothTolerance = 1e-8;
};
struct UseCvode {
  static constexpr const char* name = "CVODE";
  template <class System>
  using Integrator = Cvode<System>;
  static constexpr double smoothTolerance = 1e-7;
};

Tolerances tight() {
  Tolerances tol;
  tol.rtol = 1e-10;
  tol.atol = 1e-12;
  return tol;
}

// ---------------------------------------------------------------------------------------
// A bouncing ball: y = (height, velocity), one mode (flight), guard = height. The switch
// reverses the velocity with restitution e and puts the ball on the floor: it is applied
// where the guard is already (slightly) negative, and a height left below zero would fire
// the guard again at once. Event times are recorded in a fixed array (no allocation).
struct BouncingBall {
  using State = Eigen::Vector2d;
  double gravity = 9.81;
  double restitution = 0.8;
  std::array<double, 256> bounceTimes{};
  std::array<double, 256> heightAtSwitch{};
  int bounces = 0;

  int stateSize() const { return 2; }
  void rhs(double, const State& y, State& dy) const {
    dy[0] = y[1];
    dy[1] = -gravity;
  }
  int guardCount() const { return 1; }
  void guards(double, const State& y, double* g) const { g[0] = y[0]; }
  void switchModes(const std::vector<int>& fired, double t, State& y) {
    EXPECT_EQ(fired.size(), 1u);
    if (bounces < static_cast<int>(bounceTimes.size())) {
      bounceTimes[bounces] = t;
      heightAtSwitch[bounces] = y[0];
    }
    ++bounces;
    y[0] = 0.0;
    y[1] = -restitution * y[1];
  }
  std::string guardName(int) const { return "ball floor contact"; }

  // Closed form for a drop from height 1 at rest.
  double firstImpact() const { return std::sqrt(2.0 / gravity); }
  double impactTime(int k) const {  // k = 0, 1, ...
    double t = firstImpact(), speed = gravity * firstImpact();
    for (int i = 0; i < k; ++i) {
      speed *= restitution;
      t += 2.0 * speed / gravity;
    }
    return t;
  }
  double height(double t) const {
    if (t <= firstImpact()) return 1.0 - 0.5 * gravity * t * t;
    double start = firstImpact(), speed = gravity * firstImpact();
    for (;;) {
      speed *= restitution;
      const double flight = 2.0 * speed / gravity;
      if (t <= start + flight) {
        const double s = t - start;
        return speed * s - 0.5 * gravity * s * s;
      }
      start += flight;
    }
  }
};

template <class Method>
class HybridWithEachIntegrator : public ::testing::Test {};
using Methods = ::testing::Types<UseDormandPrince, UseBulirschStoer, UseCvode>;
TYPED_TEST_SUITE(HybridWithEachIntegrator, Methods);

TYPED_TEST(HybridWithEachIntegrator, BouncingBallEventTimesMatchTheClosedForm) {
  BouncingBall ball;
  typename TypeParam::template Integrator<BouncingBall> integrator(ball, tight());
  std::vector<double> times;
  double worstOutput = 0.0;
  const SimulationResult result =
      simulate(integrator, ball, 0.0, BouncingBall::State(1.0, 0.0), 3.0,
               OutputGrid{0.0, 0.01, 301}, [&](double t, const BouncingBall::State& y) {
                 times.push_back(t);
                 worstOutput = std::max(worstOutput, std::abs(y[0] - ball.height(t)));
               });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(result.timeReached, 3.0);
  // 6 impacts before t = 3 (the 7th is at 3.17).
  ASSERT_EQ(ball.bounces, 6);
  EXPECT_EQ(result.events, 6);
  EXPECT_EQ(result.stats.restarts, 6);
  double worstImpact = 0.0;
  for (int k = 0; k < ball.bounces; ++k) {
    worstImpact = std::max(worstImpact, std::abs(ball.bounceTimes[k] - ball.impactTime(k)));
  }
  std::printf(
      "[ measured ] %s bouncing ball: impact times error %.2e, output error %.2e, %ld steps\n",
      TypeParam::name, worstImpact, worstOutput, result.stats.steps);
  for (int k = 0; k < ball.bounces; ++k) {
    // Measured <= 3e-11 (DOPRI5, GBS: exact on parabolas, the error is the location
    // tolerance accumulated over the bounces) and 1.3e-10 (CVODE).
    EXPECT_NEAR(ball.bounceTimes[k], ball.impactTime(k), 1e-9) << "impact " << k;
    // The switch is applied just past the crossing: the guard there is strictly negative,
    // and by no more than the location tolerance times the impact speed.
    EXPECT_LT(ball.heightAtSwitch[k], 0.0);
    EXPECT_GT(ball.heightAtSwitch[k], -1e-9);
  }
  ASSERT_EQ(times.size(), 301u);
  EXPECT_LE(worstOutput, 1e-8);  // outputs follow the piecewise parabola across impacts
}

// A ball that breaks on the floor: its switch sets haltReason() (hybrid.hpp), which ends
// the simulation at the impact with that message, outputs delivered up to there.
struct BreakingBall : BouncingBall {
  std::string halt;
  void switchModes(const std::vector<int>&, double, State&) { halt = "the ball broke"; }
  std::string haltReason() const { return halt; }
};

TYPED_TEST(HybridWithEachIntegrator, HaltReasonEndsTheSimulationAtTheEvent) {
  BreakingBall ball;
  typename TypeParam::template Integrator<BreakingBall> integrator(ball, tight());
  double lastOutput = -1;
  const SimulationResult result =
      simulate(integrator, ball, 0.0, BouncingBall::State(1.0, 0.0), 3.0,
               OutputGrid{0.0, 0.01, 301},
               [&](double t, const BouncingBall::State&) { lastOutput = t; });
  ASSERT_FALSE(result.ok);
  EXPECT_EQ(result.message, "the ball broke");
  EXPECT_NEAR(result.timeReached, ball.firstImpact(), 1e-9);
  EXPECT_EQ(result.events, 1);
  EXPECT_LE(lastOutput, result.timeReached);
  EXPECT_GT(lastOutput, result.timeReached - 0.01);
  // A state already past the event at the start halts before the first step.
  BreakingBall fallen;
  typename TypeParam::template Integrator<BreakingBall> again(fallen, tight());
  const SimulationResult atStart =
      simulate(again, fallen, 0.0, BouncingBall::State(-0.1, 0.0), 1.0, OutputGrid{},
               [](double, const BouncingBall::State&) {});
  EXPECT_FALSE(atStart.ok);
  EXPECT_EQ(atStart.message, "the ball broke");
  EXPECT_EQ(atStart.timeReached, 0.0);
}

// ---------------------------------------------------------------------------------------
// A one-sided spring without state change at the switches: a mass flies freely between two
// contact springs at x = +-L (stiffness omega^2 per unit mass) that only push. Free mode:
// guards L - x (right contact) and x + L (left contact); in contact the guard is the
// negation, x - L or -L - x; the other guard is inactive (+1).
enum class ContactMode { Free, Right, Left };

template <class S>
struct SpringContactsOf {
  using State = S;
  using Mode = ContactMode;
  double halfGap = 0.5, omega = 10.0;
  Mode mode = Mode::Free;
  std::vector<double> switchTimes;
  std::vector<double> firedGuardValues;

  int stateSize() const { return 2; }
  void rhs(double, const State& y, State& dy) const {
    dy[0] = y[1];
    dy[1] = mode == Mode::Right  ? -omega * omega * (y[0] - halfGap)
            : mode == Mode::Left ? -omega * omega * (y[0] + halfGap)
                                 : 0.0;
  }
  int guardCount() const { return 2; }
  void guards(double, const State& y, double* g) const {
    switch (mode) {
      case Mode::Free:
        g[0] = halfGap - y[0];
        g[1] = y[0] + halfGap;
        break;
      case Mode::Right:
        g[0] = y[0] - halfGap;
        g[1] = 1.0;
        break;
      case Mode::Left:
        g[0] = 1.0;
        g[1] = -halfGap - y[0];
        break;
    }
  }
  void switchModes(const std::vector<int>& fired, double t, State& y) {
    ASSERT_EQ(fired.size(), 1u);
    double g[2];
    guards(t, y, g);
    firedGuardValues.push_back(g[fired[0]]);
    switchTimes.push_back(t);
    if (mode == Mode::Free) {
      mode = fired[0] == 0 ? Mode::Right : Mode::Left;
    } else {
      mode = Mode::Free;
    }
  }
  std::string guardName(int k) const {
    return k == 0 ? "span Crank->Alt right contact" : "left contact";
  }

  // Closed form from x = 0, v = 1 > 0: flights of 2L (first L) at speed 1, contacts of
  // half a period pi/omega.
  double contactDuration() const { return std::numbers::pi / omega; }
  double switchTime(int k) const {  // enter, leave, enter, leave, ...
    const double firstContact = halfGap;
    const int contact = k / 2;
    return firstContact + contact * (contactDuration() + 2.0 * halfGap) +
           (k % 2) * contactDuration();
  }
  double position(double t) const {
    double start = 0.0, x = 0.0, v = 1.0;
    double phaseEnd = halfGap;  // end of the first flight
    bool inContact = false;
    for (;;) {
      if (t <= phaseEnd) {
        const double s = t - start;
        if (!inContact) return x + v * s;
        const double side = v > 0 ? halfGap : -halfGap;
        return side + (v / omega) * std::sin(omega * s);
      }
      // advance to the next phase
      x = inContact ? x : x + v * (phaseEnd - start);
      if (inContact) v = -v;
      start = phaseEnd;
      inContact = !inContact;
      phaseEnd = start + (inContact ? contactDuration() : 2.0 * halfGap);
    }
  }
};

using SpringContacts = SpringContactsOf<Eigen::Vector2d>;

TYPED_TEST(HybridWithEachIntegrator, SpringContactTimesAndContinuousOutputs) {
  SpringContacts model;
  typename TypeParam::template Integrator<SpringContacts> integrator(model, tight());
  const OutputGrid grid{0.0, 0.005, 1001};
  long outputs = 0;
  double worst = 0.0;
  double previousTime = -1.0;
  const SimulationResult result =
      simulate(integrator, model, 0.0, SpringContacts::State(0.0, 1.0), 5.0, grid,
               [&](double t, const SpringContacts::State& y) {
                 // Exactly on the grid, by multiplication, increasing.
                 EXPECT_EQ(t, grid.first + static_cast<double>(outputs) * grid.interval);
                 EXPECT_GT(t, previousTime);
                 previousTime = t;
                 ++outputs;
                 worst = std::max(worst, std::abs(y[0] - model.position(t)));
               });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(outputs, 1001);
  // 0.5 enter, 0.814 leave, 1.814 enter, 2.128 leave, 3.128, 3.442, 4.442, 4.757.
  ASSERT_EQ(model.switchTimes.size(), 8u);
  double worstSwitch = 0.0;
  for (std::size_t k = 0; k < model.switchTimes.size(); ++k) {
    // Measured: DOPRI5 5.6e-10, GBS 2.1e-9, CVODE 2.0e-8 (outputs: 6.5e-10, 2.4e-9,
    // 2.3e-8): the contact phases integrate a sinusoid at rtol 1e-10, the flights are exact.
    EXPECT_NEAR(model.switchTimes[k], model.switchTime(static_cast<int>(k)),
                TypeParam::smoothTolerance)
        << k;
    worstSwitch = std::max(worstSwitch,
                           std::abs(model.switchTimes[k] - model.switchTime(static_cast<int>(k))));
    EXPECT_LT(model.firedGuardValues[k], 0.0);  // applied where the guard is negative
  }
  // Outputs before, between and after the switches follow one continuous trajectory.
  EXPECT_LE(worst, TypeParam::smoothTolerance);
  std::printf("[ measured ] %s spring contacts: contact times error %.2e, output error %.2e\n",
              TypeParam::name, worstSwitch, worst);
}

TYPED_TEST(HybridWithEachIntegrator, GuardNegativeAtTheStartFiresBeforeTheFirstStep) {
  SpringContacts model;  // free mode, but the mass starts inside the right contact
  typename TypeParam::template Integrator<SpringContacts> integrator(model, tight());
  std::vector<double> firstOutput;
  const SimulationResult result =
      simulate(integrator, model, 0.0, SpringContacts::State(0.6, 0.0), 0.1,
               OutputGrid{0.0, 0.1, 2}, [&](double t, const SpringContacts::State& y) {
                 if (t == 0.0) firstOutput = {y[0], y[1]};
               });
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_GE(model.switchTimes.size(), 1u);
  EXPECT_EQ(model.switchTimes[0], 0.0);
  EXPECT_EQ(model.mode, SpringContacts::Mode::Right);
  EXPECT_EQ(firstOutput, (std::vector<double>{0.6, 0.0}));
  EXPECT_EQ(result.events, 1);
}

// The driver does the same arithmetic for fixed- and dynamic-size State: outputs and event
// times are bitwise identical (the generated program is compared against the interpreter).
template <class Integrator>
void checkHybridFixedAgainstDynamic() {
  using Fixed = SpringContactsOf<Eigen::Vector2d>;
  using Dynamic = SpringContactsOf<Eigen::VectorXd>;
  Fixed fixedModel;
  Dynamic dynamicModel;
  typename Integrator::template Integrator<Fixed> fixed(fixedModel, tight());
  typename Integrator::template Integrator<Dynamic> dynamic(dynamicModel, tight());
  std::vector<double> fixedOutputs, dynamicOutputs;
  Eigen::VectorXd start(2);
  start << 0.0, 1.0;
  const OutputGrid grid{0.0, 0.01, 501};
  const SimulationResult a =
      simulate(fixed, fixedModel, 0.0, Eigen::Vector2d(0.0, 1.0), 5.0, grid,
               [&](double, const Eigen::Vector2d& y) { fixedOutputs.push_back(y[0]); });
  const SimulationResult b =
      simulate(dynamic, dynamicModel, 0.0, start, 5.0, grid,
               [&](double, const Eigen::VectorXd& y) { dynamicOutputs.push_back(y[0]); });
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(fixedModel.switchTimes, dynamicModel.switchTimes);
  EXPECT_EQ(fixedOutputs, dynamicOutputs);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.rhsEvaluations, b.stats.rhsEvaluations);
}

TEST(HybridFixedAndDynamic, DormandPrinceBitwiseIdentical) {
  checkHybridFixedAgainstDynamic<UseDormandPrince>();
}
TEST(HybridFixedAndDynamic, BulirschStoerBitwiseIdentical) {
  checkHybridFixedAgainstDynamic<UseBulirschStoer>();
}

// ---------------------------------------------------------------------------------------
// A guard that dips below zero and comes back within one large step: y' = 1 (so y = t,
// integrated exactly), guard (y - 5)^2 - 1/4, negative on (4.5, 5.5); inside, the guard is
// its negation. initialStep = 10 makes the first step cover [0, 10] at once, where the
// guard is positive at both ends.
struct DippingGuard {
  using State = Eigen::Matrix<double, 1, 1>;
  bool inside = false;
  std::vector<double> switchTimes;
  int stateSize() const { return 1; }
  void rhs(double, const State&, State& dy) const { dy[0] = 1.0; }
  int guardCount() const { return 1; }
  void guards(double, const State& y, double* g) const {
    const double outsideGuard = (y[0] - 5.0) * (y[0] - 5.0) - 0.25;
    g[0] = inside ? -outsideGuard : outsideGuard;
  }
  void switchModes(const std::vector<int>&, double t, State&) {
    inside = !inside;
    switchTimes.push_back(t);
  }
  std::string guardName(int) const { return "window"; }
};

template <class Method>
class HybridWithExplicitIntegrator : public ::testing::Test {};
using ExplicitMethods = ::testing::Types<UseDormandPrince, UseBulirschStoer>;
TYPED_TEST_SUITE(HybridWithExplicitIntegrator, ExplicitMethods);

TYPED_TEST(HybridWithExplicitIntegrator, GuardDippingInsideOneStepIsDetected) {
  DippingGuard model;
  Tolerances tol;
  tol.initialStep = 10.0;
  typename TypeParam::template Integrator<DippingGuard> integrator(model, tol);
  const SimulationResult result = simulate(integrator, model, 0.0, DippingGuard::State(0.0), 10.0,
                                           OutputGrid{}, [](double, const auto&) {});
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(model.switchTimes.size(), 2u);
  EXPECT_NEAR(model.switchTimes[0], 4.5, 1e-10);
  EXPECT_NEAR(model.switchTimes[1], 5.5, 1e-10);
  EXPECT_LE(result.stats.steps, 3);  // [0,10] containing the dip, [4.5,10], [5.5,10]
}

TEST(HybridDormandPrince, TheDenseOutputDegreeSetsTheLeastNumberOfSamples) {
  // With no interior samples asked for, the driver still samples each step as many
  // times as the dense output's degree (4 for DOPRI5, at t = 2.5, 5, 7.5 and 10 here),
  // and finds the dip round t = 5.
  DippingGuard model;
  Tolerances tol;
  tol.initialStep = 10.0;
  DormandPrince54<DippingGuard> integrator(model, tol);
  EventOptions options;
  options.interiorGuardSamples = 0;
  const SimulationResult result = simulate(
      integrator, model, 0.0, DippingGuard::State(0.0), 10.0, OutputGrid{},
      [](double, const auto&) {}, options);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(model.switchTimes.size(), 2u);
  EXPECT_NEAR(model.switchTimes[0], 4.5, 1e-9);
  EXPECT_NEAR(model.switchTimes[1], 5.5, 1e-9);
}

// ---------------------------------------------------------------------------------------
// Chattering.

// The guard 1 - t fires at t = 1 and stays negative in both modes: every switch at t = 1
// is followed by another at the same instant.
struct Toggle {
  using State = Eigen::Matrix<double, 1, 1>;
  int mode = 0;
  int stateSize() const { return 1; }
  void rhs(double, const State&, State& dy) const { dy[0] = 0.0; }
  int guardCount() const { return 1; }
  void guards(double t, const State&, double* g) const { g[0] = 1.0 - t; }
  void switchModes(const std::vector<int>&, double, State&) { mode = 1 - mode; }
  std::string guardName(int) const { return "clutch OAP engage"; }
};

TEST(Chattering, SwitchesAtOneInstantAreReported) {
  Toggle model;
  DormandPrince54<Toggle> integrator(model, Tolerances{});
  long outputs = 0;
  const SimulationResult result =
      simulate(integrator, model, 0.0, Toggle::State(0.0), 2.0, OutputGrid{0.0, 0.25, 9},
               [&](double, const Toggle::State&) { ++outputs; });
  EXPECT_FALSE(result.ok);
  std::printf("[ measured ] %s\n", result.message.c_str());
  EXPECT_NE(result.message.find("chattering"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("clutch OAP engage"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("t = 1"), std::string::npos) << result.message;
  EXPECT_NEAR(result.timeReached, 1.0, 1e-11);
  EXPECT_EQ(result.events, 50);
  EXPECT_EQ(outputs, 5);  // 0, 0.25, 0.5, 0.75, 1.0 were delivered before the event
}

TEST(Chattering, ZenoBallIsReportedNotLoopedForever) {
  // Restitution 0.5: the impacts accumulate at t = 3 sqrt(2/g) = 1.3546 s.
  BouncingBall ball;
  ball.restitution = 0.5;
  BulirschStoer<BouncingBall> integrator(ball, tight());
  const SimulationResult result = simulate(integrator, ball, 0.0, BouncingBall::State(1.0, 0.0),
                                           3.0, OutputGrid{}, [](double, const auto&) {});
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.message.find("chattering"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("ball floor contact"), std::string::npos) << result.message;
  const double accumulation = 3.0 * std::sqrt(2.0 / ball.gravity);
  std::printf(
      "[ measured ] Zeno ball: %s; stopped %.2e from the accumulation point after %ld "
      "events\n",
      result.message.c_str(), result.timeReached - accumulation, result.events);
  EXPECT_NEAR(result.timeReached, accumulation, 1e-8);
  EXPECT_LT(result.events, 1000);
}

// ---------------------------------------------------------------------------------------
// Simultaneous guards fire together.
struct TwinGuards {
  using State = Eigen::Vector2d;
  std::vector<std::vector<int>> firings;
  bool switched = false;
  int stateSize() const { return 2; }
  void rhs(double, const State&, State& dy) const { dy.setConstant(1.0); }
  int guardCount() const { return 3; }
  void guards(double, const State& y, double* g) const {
    // Guards 0 and 2 cross at y = 2 (t = 2) in the same instant, guard 1 never.
    g[0] = switched ? 1.0 : 2.0 - y[0];
    g[1] = 1.0;
    g[2] = switched ? 1.0 : 4.0 - 2.0 * y[1];
  }
  void switchModes(const std::vector<int>& fired, double, State&) {
    firings.push_back(fired);
    switched = true;
  }
  std::string guardName(int k) const { return "twin " + std::to_string(k); }
};

TEST(Events, GuardsCrossingTogetherFireTogether) {
  TwinGuards model;
  DormandPrince54<TwinGuards> integrator(model, tight());
  const SimulationResult result = simulate(integrator, model, 0.0, TwinGuards::State(0.0, 0.0), 3.0,
                                           OutputGrid{}, [](double, const auto&) {});
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(model.firings.size(), 1u);
  EXPECT_EQ(model.firings[0], (std::vector<int>{0, 2}));
}

struct NonFiniteGuard {
  using State = Eigen::Matrix<double, 1, 1>;
  int stateSize() const { return 1; }
  void rhs(double, const State&, State& dy) const { dy[0] = 1.0; }
  int guardCount() const { return 1; }
  void guards(double, const State& y, double* g) const { g[0] = std::sqrt(1.0 - y[0]); }
  void switchModes(const std::vector<int>&, double, State&) {}
  std::string guardName(int) const { return "belt slack"; }
};

TEST(Events, NonFiniteGuardIsReported) {
  NonFiniteGuard model;
  DormandPrince54<NonFiniteGuard> integrator(model, Tolerances{});
  const SimulationResult result = simulate(integrator, model, 0.0, NonFiniteGuard::State(0.0), 3.0,
                                           OutputGrid{}, [](double, const auto&) {});
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.message.find("'belt slack' is not finite"), std::string::npos) << result.message;
}

// ---------------------------------------------------------------------------------------
// Output grid and failures.

struct Harmonic {
  using State = Eigen::Vector2d;
  int stateSize() const { return 2; }
  void rhs(double, const State& y, State& dy) const {
    dy[0] = y[1];
    dy[1] = -y[0];
  }
};

TEST(Outputs, OnlyGridTimesInsideTheIntervalAreDelivered) {
  Harmonic model;
  DormandPrince54<Harmonic> integrator(model, tight());
  std::vector<double> times;
  double worst = 0.0;
  // Grid -1, -0.9, ..., 3.9 over the simulated interval [0.3, 2.05].
  const SimulationResult result =
      simulate(integrator, model, 0.3, Harmonic::State(std::cos(0.3), -std::sin(0.3)), 2.05,
               OutputGrid{-1.0, 0.1, 50}, [&](double t, const Harmonic::State& y) {
                 times.push_back(t);
                 worst = std::max(worst, std::abs(y[0] - std::cos(t)));
               });
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_FALSE(times.empty());
  // -1 + 13 * 0.1 = 0.30000000000000004 is the first at or after t0 (-1 + 12 * 0.1 =
  // 0.2000000000000002 is before it), -1 + 30 * 0.1 = 2 the last one at or before 2.05.
  EXPECT_EQ(times.front(), -1.0 + 13.0 * 0.1);
  EXPECT_EQ(times.back(), -1.0 + 30.0 * 0.1);
  EXPECT_EQ(times.size(), 18u);
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(result.events, 0);
}

TEST(Outputs, AGridTimeRoundedJustPastTheEndIsStillDelivered) {
  Harmonic model;
  DormandPrince54<Harmonic> integrator(model, tight());
  std::vector<double> times;
  // 3 * 0.1 = 0.30000000000000004 > 0.3 = tEnd by one ulp.
  const SimulationResult result =
      simulate(integrator, model, 0.0, Harmonic::State(1.0, 0.0), 0.3, OutputGrid{0.0, 0.1, 4},
               [&](double t, const Harmonic::State&) { times.push_back(t); });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.1, 0.2, 3.0 * 0.1}));
}

TEST(Outputs, InvalidGridIsReported) {
  Harmonic model;
  DormandPrince54<Harmonic> integrator(model, Tolerances{});
  const SimulationResult result = simulate(integrator, model, 0.0, Harmonic::State(1.0, 0.0), 1.0,
                                           OutputGrid{0.0, -0.1, 5}, [](double, const auto&) {});
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.message.find("interval"), std::string::npos);
}

struct BlowUp {
  using State = Eigen::Matrix<double, 1, 1>;
  int stateSize() const { return 1; }
  void rhs(double, const State& y, State& dy) const { dy[0] = y[0] * y[0]; }
};

TYPED_TEST(HybridWithEachIntegrator, IntegratorFailureKeepsTheOutputsDelivered) {
  BlowUp model;
  Tolerances tol;
  tol.rtol = tol.atol = 1e-8;
  typename TypeParam::template Integrator<BlowUp> integrator(model, tol);
  std::vector<double> times;
  double worst = 0.0;
  ::testing::internal::CaptureStderr();
  const SimulationResult result =
      simulate(integrator, model, 0.0, BlowUp::State(1.0), 2.0, OutputGrid{0.0, 0.01, 201},
               [&](double t, const BlowUp::State& y) {
                 times.push_back(t);
                 if (t <= 0.99) worst = std::max(worst, std::abs(y[0] * (1.0 - t) - 1.0));
               });
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_FALSE(result.ok);
  EXPECT_FALSE(result.message.empty());
  // The numerical pole is within the global error of t = 1 (see integrator_tests.cpp).
  EXPECT_NEAR(result.timeReached, 1.0, 1e-5);
  // Every output up to the time reached was delivered, none after.
  long expected = 0;
  while (expected < 201 && 0.01 * static_cast<double>(expected) <= result.timeReached) ++expected;
  ASSERT_EQ(static_cast<long>(times.size()), expected);
  EXPECT_LE(times.back(), result.timeReached);
  EXPECT_LE(worst, 1e-4);  // relative error of y = 1/(1-t), which reaches 100 at t = 0.99
}

TEST(Simulate, PlainSystemWithoutGuards) {
  Harmonic model;
  BulirschStoer<Harmonic> integrator(model, tight());
  double worst = 0.0;
  long outputs = 0;
  const SimulationResult result =
      simulate(integrator, model, 0.0, Harmonic::State(1.0, 0.0), 10.0, OutputGrid{0.0, 0.1, 101},
               [&](double t, const Harmonic::State& y) {
                 ++outputs;
                 worst = std::max(worst, std::abs(y[0] - std::cos(t)));
               });
  ASSERT_TRUE(result.ok) << result.message;
  EXPECT_EQ(outputs, 101);
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(result.events, 0);
  EXPECT_EQ(result.stats.restarts, 0);
}

// ---------------------------------------------------------------------------------------
// simulate() allocates its guard buffers once: the allocation count does not depend on the
// number of steps and events (fixed-size State; the observer does not allocate).
template <class Integrator>
long allocationsOfSimulation(double end) {
  BouncingBall ball;
  Integrator integrator(ball, tight());
  double sum = 0.0;
  const long before = beltc_test::heapAllocations();
  const SimulationResult result =
      simulate(integrator, ball, 0.0, BouncingBall::State(1.0, 0.0), end,
               OutputGrid{0.0, 0.001, static_cast<long>(end / 0.001) + 1},
               [&](double, const BouncingBall::State& y) { sum += y[0]; });
  const long after = beltc_test::heapAllocations();
  EXPECT_TRUE(result.ok) << result.message;
  EXPECT_GT(sum, 0.0);
  return after - before;
}

TEST(Allocation, SimulateDoesNotAllocatePerStepOrEvent) {
  const long shortRun = allocationsOfSimulation<DormandPrince54<BouncingBall>>(0.5);  // no event
  const long longRun = allocationsOfSimulation<DormandPrince54<BouncingBall>>(3.0);   // 6 events
  EXPECT_EQ(shortRun, longRun);
  const long shortGbs = allocationsOfSimulation<BulirschStoer<BouncingBall>>(0.5);
  const long longGbs = allocationsOfSimulation<BulirschStoer<BouncingBall>>(3.0);
  EXPECT_EQ(shortGbs, longGbs);
}

}  // namespace
