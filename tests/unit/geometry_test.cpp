#include "beltc/runtime/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

#include "compiler/results.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace beltc {
namespace {

using testing::compile;
constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;

TEST(Geometry, OpenBeltOnTwoPulleysMatchesTheClosedForm) {
  const auto c = compile(testing::twoPulley());
  ASSERT_TRUE(c->model) << c->messages();
  const ir::Model& m = *c->model;
  const double d = 0.4, r1 = 0.08, r2 = 0.0275, dr = r1 - r2;
  const double l = std::sqrt(d * d - dr * dr);
  ASSERT_EQ(m.spans.size(), 2u);
  EXPECT_NEAR(m.spans[0].length, l, 1e-15);
  EXPECT_NEAR(m.spans[1].length, l, 1e-15);
  // The larger pulley wraps more than half a turn, by 2 asin((r1 - r2) / d).
  EXPECT_NEAR(m.pulleys[0].wrapAngle, kPi + 2 * std::asin(dr / d), 1e-12);
  EXPECT_NEAR(m.pulleys[1].wrapAngle, kPi - 2 * std::asin(dr / d), 1e-12);
  EXPECT_NEAR(m.belt.length, 2 * l + kPi * (r1 + r2) + 2 * dr * std::asin(dr / d), 1e-12);
  EXPECT_EQ(m.loopSense, -1);  // clockwise by convention
}

TEST(Geometry, ReferenceDriveAsDocumented) {
  // ../shared/data/reference-drive.md: wrap angles "about" (to the degree) and
  // a pitch length of about 1889 mm, belt circulating clockwise.
  const auto c = compile(testing::readExample("reference.belt"));
  ASSERT_TRUE(c->model) << c->messages();
  const ir::Model& m = *c->model;
  const std::vector<std::pair<std::string, double>> wraps = {
      {"Crank", 144}, {"TensionerPulley", 98}, {"WaterPump", 91}, {"Alternator", 114},
      {"Idler", 88},  {"SteeringPump", 103},   {"AC", 94}};
  for (const auto& [name, degrees] : wraps) {
    const auto p = std::find_if(m.pulleys.begin(), m.pulleys.end(),
                                [&](const ir::Pulley& q) { return q.name == name; });
    ASSERT_NE(p, m.pulleys.end());
    EXPECT_NEAR(p->wrapAngle / kDegree, degrees, 1.0) << name;
  }
  EXPECT_NEAR(m.belt.length, 1.889, 0.001);
  EXPECT_EQ(m.loopSense, -1);
  EXPECT_EQ(m.spans.front().name, "Crank->TensionerPulley");
  EXPECT_EQ(m.spans.back().name, "AC->Crank");
}

// A route that closes both ways (tests/errors/belt-direction.belt): the belt's
// `direction` picks the layout, each a belt loop of its own length; the two
// two-pulley mirror images, one layout, need no choice.
TEST(Geometry, TheBeltsDirectionPicksTheLayoutWhereTheRouteClosesBothWays) {
  const std::string file =
      testing::readFile(testing::sourcePath("tests/errors/belt-direction.belt"));
  const std::string belt = "tension = 300 N";
  std::map<int, double> lengths;
  for (const char* direction : {"", "clockwise", "counterclockwise"}) {
    std::string text = file;
    text.replace(text.find(belt), belt.size(),
                 belt + "  " + (*direction ? "direction = " : "") + direction);
    const auto c = compile(text);
    ASSERT_TRUE(c->model) << c->messages();
    const bool warned = c->messages().find("[W612]") != std::string::npos;
    EXPECT_EQ(warned, !*direction) << direction;
    const int sense = std::string(direction) == "counterclockwise" ? +1 : -1;
    EXPECT_EQ(c->model->loopSense, sense) << direction;
    lengths[sense] = c->model->belt.length;
  }
  EXPECT_GT(std::abs(lengths[+1] - lengths[-1]), 0.01);  // two layouts (936.4, 976.1 mm)
  const auto two = compile(testing::twoPulley());
  EXPECT_EQ(two->messages().find("[W612]"), std::string::npos) << two->messages();
}

TEST(Geometry, TangentPointsLieOnBothCirclesAndTheSpanIsTangent) {
  const auto c = compile(testing::readExample("reference.belt"));
  ASSERT_TRUE(c->model);
  for (const ir::Span& s : c->model->spans) {
    const ir::Pulley& a = c->model->pulleys[static_cast<std::size_t>(s.from)];
    const ir::Pulley& b = c->model->pulleys[static_cast<std::size_t>(s.to)];
    const double ex = std::cos(s.direction), ey = std::sin(s.direction);
    for (const auto& [p, point] : {std::pair{&a, s.leavePoint}, std::pair{&b, s.arrivePoint}}) {
      const double rx = point.x - p->center.x, ry = point.y - p->center.y;
      EXPECT_NEAR(std::hypot(rx, ry), p->radius, 1e-15) << s.name;
      EXPECT_NEAR(rx * ex + ry * ey, 0, 1e-15) << s.name;  // radius perpendicular to the span
    }
    EXPECT_NEAR(std::hypot(s.arrivePoint.x - s.leavePoint.x, s.arrivePoint.y - s.leavePoint.y),
                s.length, 1e-15);
  }
}

// Physics.md §9: with fixed centres the stretches round the loop sum to zero
// for any rotations; with a moved centre they sum to the change of the belt
// path length.
TEST(Geometry, StretchesRoundTheLoopAddUpToTheChangeOfBeltLength) {
  const std::string text = testing::readExample("reference.belt");
  const auto reference = compile(text);
  ASSERT_TRUE(reference->model);
  const ir::Model& m = *reference->model;
  const std::vector<double> u = {1e-3, -2e-3, 5e-4, 3e-3, -1e-3, 2e-4, 7e-4};
  const auto sumOfStretches = [&](double dx, double dy, std::size_t moved) {
    double sum = 0;
    for (const ir::Span& s : m.spans) {
      const ir::Pulley& a = m.pulleys[static_cast<std::size_t>(s.from)];
      const ir::Pulley& b = m.pulleys[static_cast<std::size_t>(s.to)];
      rt::Point ca{a.center.x, a.center.y}, cb{b.center.x, b.center.y};
      if (static_cast<std::size_t>(s.from) == moved) ca.x += dx, ca.y += dy;
      if (static_cast<std::size_t>(s.to) == moved) cb.x += dx, cb.y += dy;
      const double rhoA = a.rotationSense * a.radius, rhoB = b.rotationSense * b.radius;
      sum += rt::spanStretchPartials(ca, cb, rhoA, rhoB, runtimeSpanReference(s),
                                     u[static_cast<std::size_t>(s.from)],
                                     u[static_cast<std::size_t>(s.to)])
                 .stretch;
    }
    return sum;
  };
  EXPECT_NEAR(sumOfStretches(0, 0, 0), 0, 1e-18);
  // Turn the tensioner's arm by 3 deg and lay the drive out again.
  std::string moved = text;
  moved.replace(moved.find("angle = -90 deg"), 15, "angle = -87 deg");
  const auto other = compile(moved);
  ASSERT_TRUE(other->model) << other->messages();
  const std::size_t pulley = 1;  // TensionerPulley
  ASSERT_EQ(m.pulleys[pulley].name, "TensionerPulley");
  const ir::Vec2 before = m.pulleys[pulley].center, after = other->model->pulleys[pulley].center;
  EXPECT_NEAR(std::hypot(after.x - before.x, after.y - before.y),
              2 * 0.08 * std::sin(1.5 * kDegree), 1e-15);
  EXPECT_NEAR(sumOfStretches(after.x - before.x, after.y - before.y, pulley),
              other->model->belt.length - m.belt.length, 1e-14);
}

TEST(Geometry, StretchPartialsMatchFiniteDifferences) {
  const rt::Point a{0.01, -0.02}, b{0.3, 0.15};
  const double rhoA = -0.08, rhoB = 0.035;
  const auto tangent = rt::commonTangent(b.x - a.x, b.y - a.y, rhoA, rhoB);
  const rt::SpanReference reference = rt::spanReference(a, b, rhoA, rhoB);
  const auto stretchAt = [&](rt::Point pa, rt::Point pb) {
    return rt::spanStretchPartials(pa, pb, rhoA, rhoB, reference, 0, 0).stretch;
  };
  const rt::SpanStretchPartials p = rt::spanStretchPartials(a, b, rhoA, rhoB, reference, 0, 0);
  // The algebraic geometry reproduces the trigonometric one of the layout.
  EXPECT_EQ(p.stretch, 0.0);
  EXPECT_NEAR(p.length, tangent.length, 1e-16);
  EXPECT_NEAR(p.direction, tangent.direction, 1e-15);
  EXPECT_NEAR(p.unit.x, std::cos(tangent.direction), 1e-16);
  EXPECT_NEAR(p.unit.y, std::sin(tangent.direction), 1e-16);
  const double h = 1e-6;
  const auto central = [&](rt::Point da, rt::Point db) {
    return (stretchAt({a.x + da.x, a.y + da.y}, {b.x + db.x, b.y + db.y}) -
            stretchAt({a.x - da.x, a.y - da.y}, {b.x - db.x, b.y - db.y})) /
           (2 * h);
  };
  // Central differences are accurate to O(h^2) ~ 1e-12 here.
  EXPECT_NEAR(p.byLeavingCenter.x, central({h, 0}, {0, 0}), 1e-8);
  EXPECT_NEAR(p.byLeavingCenter.y, central({0, h}, {0, 0}), 1e-8);
  EXPECT_NEAR(p.byArrivingCenter.x, central({0, 0}, {h, 0}), 1e-8);
  EXPECT_NEAR(p.byArrivingCenter.y, central({0, 0}, {0, h}), 1e-8);
  // Moving the arriving centre along the span lengthens it one to one.
  EXPECT_NEAR(p.byArrivingCenter.x * p.unit.x + p.byArrivingCenter.y * p.unit.y, 1.0, 1e-15);
  EXPECT_EQ(p.byLeaving, -1.0);
  EXPECT_EQ(p.byArriving, 1.0);
}

// A span running in the -x direction has g = +-pi: as its end moves across
// the axis, atan2 jumps by 2 pi, but the span only turns a little, and its
// stretch must follow smoothly (a jump would be a force of EA * 2 pi drho / l).
TEST(Geometry, StretchIsContinuousWhereTheDirectionWrapsAround) {
  const double rhoA = 0.07, rhoB = 0.05, drho = rhoA - rhoB;
  const rt::Point a{0, 0};
  const rt::SpanReference reference = rt::spanReference(a, {-0.3, 1e-9}, rhoA, rhoB);
  const auto stretch = [&](double y) {
    return rt::spanStretchPartials(a, {-0.3, y}, rhoA, rhoB, reference, 0, 0).stretch;
  };
  // Moving the end from y = +1 um to -1 um turns the span by 2 um / 0.3 m
  // (counter-clockwise, through g = pi), which lengthens it by drho times
  // that; a wrap-around would add 2 pi drho = 0.13 m.
  EXPECT_NEAR(stretch(-1e-6) - stretch(1e-6), drho * 2e-6 / 0.3, 1e-6 * drho * 2e-6 / 0.3);
}

// The small-angle kernels against libm's long double functions: within a few
// ulp over and beyond the range of their series (where they call libm).
TEST(Geometry, AngleNearZeroMatchesTheArcTangent) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (int i = -2000; i <= 2000; ++i) {
    const double u = i * 1e-4;  // y / x from -0.2 to 0.2, the series to 0.125
    for (const double x : {1.0, 0.37, 3e-3}) {
      const double y = u * x;
      const long double exact =
          std::atan2(static_cast<long double>(y), static_cast<long double>(x));
      const double got = rt::angleNearZero(y, x);
      if (exact == 0) {
        EXPECT_EQ(got, 0.0);
        continue;
      }
      worst = std::max(worst, static_cast<double>(std::abs((got - exact) / exact)));
    }
  }
  EXPECT_LT(worst, 1.5 * eps) << worst / eps << " ulp";  // measured 0.75
  // Outside the series' range it is atan2 itself, all round the circle.
  for (const double a : {0.5, 2.0, 3.1, -1.0, -3.1})
    EXPECT_EQ(rt::angleNearZero(std::sin(a), std::cos(a)), std::atan2(std::sin(a), std::cos(a)));
}

TEST(Geometry, RotatedMatchesTheSineAndCosineOfTheSum) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (const double a0 : {-kPi / 2, 0.0, 0.3, 2.5, -3.0}) {
    const rt::Direction reference = rt::direction(a0);
    for (int i = -400; i <= 400; ++i) {
      const double d = i * 1e-3;  // -0.4 to 0.4 rad, the series to 0.25
      const long double sum = static_cast<long double>(a0) + d;
      const rt::Direction got = rt::rotated(reference, d);
      worst = std::max({worst, static_cast<double>(std::abs(got.cos - std::cos(sum))),
                        static_cast<double>(std::abs(got.sin - std::sin(sum)))});
    }
  }
  // The reference direction is itself rounded (half an ulp in each component).
  EXPECT_LT(worst, 2 * eps) << worst / eps << " ulp";  // measured 0.88
}

// The pulleys an arm's pulley can touch (contact guards): sampling the arm
// all round its pivot, the discs overlap somewhere exactly for the listed ones.
TEST(Geometry, ContactsAreThePulleysTheArmCanReach) {
  const auto c = compile(testing::readExample("reference.belt"));
  ASSERT_TRUE(c->model) << c->messages();
  const ir::Model& m = *c->model;
  ASSERT_EQ(m.tensioners.size(), 1u);
  const ir::Tensioner& t = m.tensioners[0];
  const ir::Pulley& own = m.pulleys[static_cast<std::size_t>(t.pulley)];
  std::vector<int> reached;
  for (std::size_t i = 0; i < m.pulleys.size(); ++i) {
    if (static_cast<int>(i) == t.pulley) continue;
    const ir::Pulley& other = m.pulleys[i];
    for (int k = 0; k < 36000; ++k) {
      const double a = k * 0.01 * kDegree;
      const double x = t.pivot.x + t.armLength * std::cos(a) - other.center.x;
      const double y = t.pivot.y + t.armLength * std::sin(a) - other.center.y;
      if (std::hypot(x, y) < own.radius + other.radius) {
        reached.push_back(static_cast<int>(i));
        break;
      }
    }
  }
  EXPECT_EQ(t.contacts, reached);
  ASSERT_EQ(reached.size(), 1u);
  EXPECT_EQ(m.pulleys[static_cast<std::size_t>(reached[0])].name, "WaterPump");
}

// The spans and pulleys an arm can bring together (clearance guards),
// against a sweep of the arm in steps of 0.01 deg from its nominal angle each
// way until its pulley touches a fixed one: every pair that touches in the
// sweep is guarded, and every guarded pair comes within 1 mm. The drive whose
// idler reaches the opposite span lists that span; the reference drive's
// tensioner can bring none together.
TEST(Geometry, ClearancesAreTheSpansAndPulleysTheArmCanBringTogether) {
  const auto swept = [](const ir::Model& m, const ir::Tensioner& t) {
    const ir::Pulley& own = m.pulleys[static_cast<std::size_t>(t.pulley)];
    std::vector<double> nearest(m.spans.size() * m.pulleys.size(),
                                std::numeric_limits<double>::infinity());
    for (const int way : {-1, 1}) {
      for (int k = 0; k <= 18000; ++k) {
        const double a = t.nominalAngle + way * k * 0.01 * kDegree;
        const rt::Point c{t.pivot.x + t.armLength * std::cos(a),
                          t.pivot.y + t.armLength * std::sin(a)};
        bool touches = false;
        for (const ir::Pulley& o : m.pulleys)
          if (&o != &own && std::hypot(o.center.x - c.x, o.center.y - c.y) < o.radius + own.radius)
            touches = true;
        if (touches) break;
        const auto centre = [&](int i) {
          const ir::Pulley& p = m.pulleys[static_cast<std::size_t>(i)];
          return i == t.pulley ? c : rt::Point{p.center.x, p.center.y};
        };
        for (std::size_t s = 0; s < m.spans.size(); ++s) {
          const ir::Span& span = m.spans[s];
          const ir::Pulley& pa = m.pulleys[static_cast<std::size_t>(span.from)];
          const ir::Pulley& pb = m.pulleys[static_cast<std::size_t>(span.to)];
          const rt::Point ca = centre(span.from), cb = centre(span.to);
          const double ra = pa.rotationSense * pa.radius, rb = pb.rotationSense * pb.radius;
          const auto tangent = rt::commonTangent(cb.x - ca.x, cb.y - ca.y, ra, rb);
          if (!tangent.exists) continue;
          const rt::Point ta = rt::tangentPoint(ca, ra, tangent.direction);
          const rt::Point tb = rt::tangentPoint(cb, rb, tangent.direction);
          for (std::size_t i = 0; i < m.pulleys.size(); ++i) {
            if (static_cast<int>(i) == span.from || static_cast<int>(i) == span.to) continue;
            double& d = nearest[s * m.pulleys.size() + i];
            d = std::min(d, rt::distanceToSegment(centre(static_cast<int>(i)), ta, tb) -
                                m.pulleys[i].radius);
          }
        }
      }
    }
    return nearest;
  };
  const auto spanContact = compile(
      testing::readFile(testing::sourcePath("tests/differential/drives/span-contact.belt")));
  const auto reference = compile(testing::readExample("reference.belt"));
  for (const auto* c : {&spanContact, &reference}) {
    ASSERT_TRUE((*c)->model) << (*c)->messages();
    const ir::Model& m = *(*c)->model;
    const ir::Tensioner& t = m.tensioners[0];
    const std::vector<double> nearest = swept(m, t);
    for (std::size_t s = 0; s < m.spans.size(); ++s)
      for (std::size_t i = 0; i < m.pulleys.size(); ++i) {
        const double d = nearest[s * m.pulleys.size() + i];
        const bool moves = m.spans[s].from == t.pulley || m.spans[s].to == t.pulley ||
                           static_cast<int>(i) == t.pulley;
        const bool listed =
            std::find(t.clearances.begin(), t.clearances.end(),
                      ir::Tensioner::Clearance{static_cast<int>(s), static_cast<int>(i)}) !=
            t.clearances.end();
        if (moves && d < 0) {
          EXPECT_TRUE(listed) << m.spans[s].name << " " << m.pulleys[i].name;
        }
        if (listed) {
          EXPECT_LT(d, 1e-3) << m.spans[s].name << " " << m.pulleys[i].name;
        }
      }
  }
  const ir::Model& m = *spanContact->model;
  ASSERT_EQ(m.tensioners[0].clearances.size(), 2u);
  const ir::Tensioner::Clearance opposite = m.tensioners[0].clearances[1];
  EXPECT_EQ(m.spans[static_cast<std::size_t>(opposite.span)].name, "Alt->Crank");
  EXPECT_EQ(m.pulleys[static_cast<std::size_t>(opposite.pulley)].name, "Idler");
  EXPECT_TRUE(reference->model->tensioners[0].clearances.empty());
}

TEST(Geometry, SegmentsCross) {
  EXPECT_TRUE(rt::segmentsCross({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_FALSE(rt::segmentsCross({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_FALSE(rt::segmentsCross({0, 0}, {1, 0}, {1, 0}, {2, 1}));  // touching ends
}

}  // namespace
}  // namespace beltc
