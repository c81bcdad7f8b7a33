#include "compiler/lower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/geometry.hpp"
#include "beltc/runtime/integrators/common.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/results.hpp"

namespace beltc {
namespace {

constexpr double kPi = std::numbers::pi;

rt::Point point(const ir::Vec2& v) {
  return {v.x, v.y};
}

std::string millimetres(double metres) {
  std::ostringstream s;
  s.precision(4);
  s << metres * 1000 << " mm";
  return s.str();
}

std::string degreesText(double rad) {
  std::ostringstream s;
  s.precision(3);
  s << rad * 180 / kPi << " deg";
  return s.str();
}

class Lowering {
 public:
  Lowering(ir::Model& model, Diagnostics& diagnostics) : m_(model), diagnostics_(diagnostics) {}

  bool run() {
    const int errors = diagnostics_.errorCount();
    if (m_.rigOnly) {
      rigsAlone();
      for (ir::Tensioner& t : m_.tensioners)
        if (t.intoBelt != 0) checkSpring(t);
      return diagnostics_.errorCount() == errors;
    }
    checkOverlaps();
    if (diagnostics_.errorCount() == errors) layOutBelt();
    if (diagnostics_.errorCount() == errors) checkTensioners();
    if (diagnostics_.errorCount() == errors) rigsInTheDrive();
    if (diagnostics_.errorCount() > errors) return false;
    assignCoordinates();
    const ir::Pulley& crank = m_.pulleys[static_cast<std::size_t>(m_.crank)];
    const int strokes = crank.excitation >= 0
                            ? m_.excitations[static_cast<std::size_t>(crank.excitation)].strokes
                            : 4;
    m_.cycleAngle = strokes == 4 ? 4 * kPi : 2 * kPi;
    checkStiffness();
    return diagnostics_.errorCount() == errors;
  }

 private:
  // An explicit integrator's step is bounded by the fastest motion, whatever
  // the tolerance: |lambda| h below about 3.3 for Dormand-Prince, 2.5 with its
  // step-size control (the drive of tests/errors/stiff-pulley.belt with a
  // 1e-7 kg*m^2 pulley, |lambda| = 5.7e5 /s over 22 cycles, 3.3 s: 837 976
  // steps, the estimate 7.55e5; Bulirsch-Stoer takes fewer, longer steps,
  // 349 744). A pulley of
  // inertia J between spans of lengths l_a, l_b turns against the stiffness
  // r^2 EA (1/l_a + 1/l_b) and the damping r^2 DA (1/l_a + 1/l_b): |lambda|
  // is about the larger of sqrt(k/J) and c/J. An analysis that would need
  // more than a million such steps per operating point gets a warning, one
  // that would need more than the run's step limit an error.
  void checkStiffness() {
    const std::size_t n = m_.route.size();
    double fastest = 0;
    const ir::Pulley* which = nullptr;
    for (std::size_t k = 0; k < n; ++k) {
      const ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(m_.route[k])];
      if (p.prescribed || !(p.inertia > 0)) continue;
      const auto span = [&](std::size_t i) {
        return rt::spanParameters(m_.belt.tension, m_.belt.stiffness, m_.belt.damping,
                                  m_.spans[i].length);
      };
      const rt::SpanParameters in = span((k + n - 1) % n), out = span(k);
      const double r2 = p.radius * p.radius;
      const double rate = std::max(
          std::sqrt(r2 * (in.stiffnessPerLength + out.stiffnessPerLength) / p.inertia),
          r2 * (in.dampingPerLength + out.dampingPerLength) / p.inertia);
      if (rate > fastest) fastest = rate, which = &p;
    }
    if (!which) return;
    for (const ir::Analysis& a : m_.analyses) {
      if (a.integrator == ir::IntegratorKind::Cvode) continue;
      double longest = 0;  // s per operating point
      for (const double speed : a.speeds) {
        const double cycle = m_.cycleAngle / speed;
        longest = std::max(longest, seconds(a.settle, cycle) + seconds(a.record, cycle));
      }
      const double steps = longest * fastest / 2.5;
      if (steps <= kStiffSteps) continue;
      // Beyond the limit the run would fail after stepping to it: an error now.
      const bool beyond = steps > static_cast<double>(rt::Tolerances{}.maxSteps);
      diagnostics_.report(beyond ? Code::BeyondTheStepLimit : Code::StiffForExplicitIntegrator,
                          a.location,
                          "analysis `" + a.name + "` would need of the order of " +
                              rt::formatShort(steps) + " steps per operating point (" +
                              (beyond ? "more than a run may take, " : "a run stops at ") +
                              rt::formatShort(static_cast<double>(rt::Tolerances{}.maxSteps)) +
                              "): pulley `" + which->name + "` responds on its spans within " +
                              rt::formatShort(1 / fastest) +
                              " s, which an explicit integrator must resolve; check its "
                              "inertia, or use `integrator = cvode`");
      diagnostics_.note(which->location, "`" + which->name + "` is declared here");
    }
  }
  static constexpr double kStiffSteps = 1e6;

  const ir::Pulley& pulleyAt(std::size_t routePosition) const {
    return m_.pulleys[static_cast<std::size_t>(m_.route[routePosition % m_.route.size()])];
  }

  void checkOverlaps() {
    for (std::size_t i = 0; i < m_.pulleys.size(); ++i) {
      for (std::size_t j = i + 1; j < m_.pulleys.size(); ++j) {
        const ir::Pulley& a = m_.pulleys[i];
        const ir::Pulley& b = m_.pulleys[j];
        const double d = std::hypot(b.center.x - a.center.x, b.center.y - a.center.y);
        if (d < a.radius + b.radius) {
          diagnostics_.report(Code::OverlappingPulleys, b.location,
                              "pulleys `" + a.name + "` and `" + b.name +
                                  "` overlap: their centres are " + millimetres(d) +
                                  " apart, their radii add up to " +
                                  millimetres(a.radius + b.radius));
          diagnostics_.note(a.location, "`" + a.name + "` is declared here");
        }
      }
    }
  }

  // Directions of all spans for a loop sense; false if a tangent is missing.
  bool spanDirections(int loopSense, std::vector<rt::Tangent<double>>& tangents) const {
    tangents.clear();
    bool ok = true;
    for (std::size_t k = 0; k < m_.route.size(); ++k) {
      const ir::Pulley& a = pulleyAt(k);
      const ir::Pulley& b = pulleyAt(k + 1);
      const double rhoA = sense(a, loopSense) * a.radius;
      const double rhoB = sense(b, loopSense) * b.radius;
      tangents.push_back(
          rt::commonTangent(b.center.x - a.center.x, b.center.y - a.center.y, rhoA, rhoB));
      ok = ok && tangents.back().exists;
    }
    return ok;
  }

  static int sense(const ir::Pulley& p, int loopSense) {
    return p.side == ir::Side::Inner ? loopSense : -loopSense;
  }

  // The loop closes with one full turn of the belt direction:
  // sum over inner pulleys of the wrap minus sum over back pulleys = 2 pi.
  bool isBeltLoop(int loopSense, const std::vector<rt::Tangent<double>>& tangents) const {
    const std::size_t n = m_.route.size();
    double turning = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const ir::Pulley& p = pulleyAt(k);
      const double wrap = rt::wrapAngle(sense(p, loopSense), tangents[(k + n - 1) % n].direction,
                                        tangents[k].direction);
      turning += p.side == ir::Side::Inner ? wrap : -wrap;
    }
    return std::abs(turning - 2 * kPi) < 1e-6;
  }

  void layOutBelt() {
    std::vector<rt::Tangent<double>> tangents;
    if (!spanDirections(-1, tangents)) {
      for (std::size_t k = 0; k < tangents.size(); ++k) {
        if (tangents[k].exists) continue;
        const ir::Pulley& a = pulleyAt(k);
        const ir::Pulley& b = pulleyAt(k + 1);
        diagnostics_.report(Code::NoCommonTangent, a.routeLocation,
                            "the span from `" + a.name + "` to `" + b.name +
                                "` has no common tangent: one pulley lies inside the other's reach "
                                "for the sides given (inner/back)");
        diagnostics_.note(b.routeLocation, "next pulley of the route");
      }
      return;
    }
    // Clockwise first: for two-pulley drives both senses are valid mirror
    // images, and clockwise is the convention of the reference drive. A
    // sense whose belt only runs through a pulley is kept as the fallback, so
    // that the error says which span and which pulley.
    int loopSense = 0, fallback = 0;
    for (const int candidate : {-1, +1}) {
      spanDirections(candidate, tangents);
      if (!isBeltLoop(candidate, tangents) || crosses(tangents, candidate)) continue;
      if (!runsThroughAPulley(tangents, candidate)) {
        loopSense = candidate;
        break;
      }
      if (fallback == 0) fallback = candidate;
    }
    if (loopSense == 0) loopSense = fallback;
    if (loopSense == 0) {
      diagnostics_.report(Code::NotABeltLoop,
                          m_.pulleys[static_cast<std::size_t>(m_.route[0])].routeLocation,
                          "the route does not form a belt loop: with the pulleys in this order and "
                          "on these sides, the belt would cross itself or bend the wrong way round "
                          "a pulley (an inner pulley must lie on the loop, a back-side pulley must "
                          "press the belt into it); check the order of the route and each "
                          "pulley's `side`");
      return;
    }
    m_.loopSense = loopSense;
    spanDirections(loopSense, tangents);
    buildSpans(tangents);
  }

  void buildSpans(const std::vector<rt::Tangent<double>>& tangents) {
    const std::size_t n = m_.route.size();
    m_.spans.clear();
    double beltLength = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const ir::Pulley& a = pulleyAt(k);
      const ir::Pulley& b = pulleyAt(k + 1);
      ir::Span s;
      s.name = a.name + "->" + b.name;
      s.from = m_.route[k];
      s.to = m_.route[(k + 1) % n];
      s.length = tangents[k].length;
      s.direction = tangents[k].direction;
      const rt::SpanReference reference =
          rt::spanReference(point(a.center), point(b.center), sense(a, m_.loopSense) * a.radius,
                            sense(b, m_.loopSense) * b.radius);
      s.unit = {reference.unit.x, reference.unit.y};
      const rt::Point leave =
          rt::tangentPoint(point(a.center), sense(a, m_.loopSense) * a.radius, s.direction);
      const rt::Point arrive =
          rt::tangentPoint(point(b.center), sense(b, m_.loopSense) * b.radius, s.direction);
      s.leavePoint = {leave.x, leave.y};
      s.arrivePoint = {arrive.x, arrive.y};
      s.location = a.routeLocation;
      beltLength += s.length;
      double distance = 0;
      if (const int j = pulleyOnSpan({leave, arrive}, s.from, s.to, distance); j >= 0) {
        const ir::Pulley& other = m_.pulleys[static_cast<std::size_t>(j)];
        diagnostics_.report(Code::SpanThroughPulley, a.routeLocation,
                            "the span from `" + a.name + "` to `" + b.name +
                                "` runs through pulley `" + other.name + "` (" +
                                millimetres(distance) + " from its centre, radius " +
                                millimetres(other.radius) + ")");
        diagnostics_.note(other.location, "`" + other.name + "` is declared here");
      }
      m_.spans.push_back(std::move(s));
    }
    for (std::size_t k = 0; k < n; ++k) {
      ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(m_.route[k])];
      p.rotationSense = sense(p, m_.loopSense);
      p.wrapAngle = rt::wrapAngle(p.rotationSense, m_.spans[(k + n - 1) % n].direction,
                                  m_.spans[k].direction);
      beltLength += p.radius * p.wrapAngle;
      if (p.wrapAngle < kMinimumWrapDegrees * kPi / 180) {
        diagnostics_.report(Code::SmallWrapAngle, p.routeLocation,
                            "the belt wraps pulley `" + p.name + "` by only " +
                                degreesText(p.wrapAngle) +
                                "; it can hardly transmit torque or guide the belt");
      }
    }
    m_.belt.length = beltLength;
  }

  // The straight part of each span, for a loop sense.
  std::vector<std::pair<rt::Point, rt::Point>> spanSegments(
      const std::vector<rt::Tangent<double>>& tangents, int loopSense) const {
    std::vector<std::pair<rt::Point, rt::Point>> segments;
    for (std::size_t k = 0; k < tangents.size(); ++k) {
      const ir::Pulley& a = pulleyAt(k);
      const ir::Pulley& b = pulleyAt(k + 1);
      segments.emplace_back(
          rt::tangentPoint(point(a.center), sense(a, loopSense) * a.radius, tangents[k].direction),
          rt::tangentPoint(point(b.center), sense(b, loopSense) * b.radius, tangents[k].direction));
    }
    return segments;
  }

  // Whether any two spans of the layout cross each other.
  bool crosses(const std::vector<rt::Tangent<double>>& tangents, int loopSense) const {
    const auto segments = spanSegments(tangents, loopSense);
    for (std::size_t i = 0; i < segments.size(); ++i)
      for (std::size_t j = i + 1; j < segments.size(); ++j)
        if (rt::segmentsCross(segments[i].first, segments[i].second, segments[j].first,
                              segments[j].second))
          return true;
    return false;
  }

  // The pulley a span passes through (not one of its ends), or -1.
  int pulleyOnSpan(const std::pair<rt::Point, rt::Point>& segment, int from, int to,
                   double& distance) const {
    for (std::size_t j = 0; j < m_.pulleys.size(); ++j) {
      if (static_cast<int>(j) == from || static_cast<int>(j) == to) continue;
      const ir::Pulley& other = m_.pulleys[j];
      distance = rt::distanceToSegment(point(other.center), segment.first, segment.second);
      if (distance < other.radius * (1 - 1e-9)) return static_cast<int>(j);
    }
    return -1;
  }

  bool runsThroughAPulley(const std::vector<rt::Tangent<double>>& tangents, int loopSense) const {
    const auto segments = spanSegments(tangents, loopSense);
    double distance = 0;
    for (std::size_t k = 0; k < segments.size(); ++k)
      if (pulleyOnSpan(segments[k], m_.route[k], m_.route[(k + 1) % m_.route.size()], distance) >=
          0)
        return true;
    return false;
  }

  // Which way each arm presses its pulley into the belt (the sense of rotation
  // that lengthens the belt path), the strut's nominal length, and whether
  // the springs push the right way.
  void checkTensioners() {
    for (ir::Tensioner& t : m_.tensioners) {
      const ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(t.pulley)];
      const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, t.nominalAngle);
      double lengthening = 0;  // d(belt path length) / d(arm angle)
      for (const ir::Span& s : m_.spans) {
        if (s.from != t.pulley && s.to != t.pulley) continue;
        const ir::Pulley& a = m_.pulleys[static_cast<std::size_t>(s.from)];
        const ir::Pulley& b = m_.pulleys[static_cast<std::size_t>(s.to)];
        const rt::SpanStretchPartials partials = rt::spanStretchPartials(
            point(a.center), point(b.center), sense(a, m_.loopSense) * a.radius,
            sense(b, m_.loopSense) * b.radius, runtimeSpanReference(s), 0, 0);
        const rt::Point byCenter =
            s.from == t.pulley ? partials.byLeavingCenter : partials.byArrivingCenter;
        lengthening += byCenter.x * arm.perAngle.x + byCenter.y * arm.perAngle.y;
      }
      if (std::abs(lengthening) < 1e-3 * t.armLength) {
        diagnostics_.report(Code::InfeasibleArm, t.location,
                            "the arm of tensioner `" + t.name + "` moves pulley `" + p.name +
                                "` along the belt, not into it: at the nominal angle a turn of the "
                                "arm hardly changes the belt length; turn the arm");
        continue;
      }
      t.intoBelt = lengthening > 0 ? 1 : -1;
      checkSpring(t);
    }
    findContacts();
    findClearances();
  }

  // Where an arm at `angle` puts its pulley's centre.
  static rt::Point armCentre(const ir::Tensioner& t, double angle) {
    return rt::armPosition(point(t.pivot), t.armLength, angle).center;
  }

  // Whether two pulleys' discs overlap, by the run's contact guard.
  static bool discsOverlap(rt::Point a, rt::Point b, const ir::Pulley& p, const ir::Pulley& q) {
    return rt::contactGuard(a, b, p.radius + q.radius) < 0;
  }

  // The arm angles, between the stops, at which something happens.
  struct AngleRange {
    bool empty = true;
    double first = 0, last = 0;
    void add(double angle) {
      if (empty) first = angle;
      empty = false;
      last = angle;
    }
  };

  // A warning at the tensioner's stops about what happens within them, for
  // arm angles `range`, with a note at the pulley concerned.
  void warnWithinStops(Code code, const ir::Tensioner& t, const std::string& what,
                       const AngleRange& range, const std::string& consequence,
                       const ir::Pulley& other) {
    diagnostics_.report(code, t.stops->location,
                        "within its stops, the arm of tensioner `" + t.name + "` " + what +
                            " (arm angles " + degreesText(range.first) + " to " +
                            degreesText(range.last) + "); " + consequence);
    diagnostics_.note(other.location, "`" + other.name + "` is declared here");
  }

  // Whether the stops let the arm bring its pulley into a fixed pulley: the
  // arm swept between them in steps of at most 0.1 deg, both stops included.
  void contactWithinStops(const ir::Tensioner& t, const ir::Pulley& own, const ir::Pulley& other) {
    AngleRange touching;
    for (const double angle : anglesWithinStops(t)) {
      if (discsOverlap(armCentre(t, angle), point(other.center), own, other)) touching.add(angle);
    }
    if (!touching.empty)
      warnWithinStops(Code::ContactWithinStops, t,
                      "can bring pulley `" + own.name + "` into pulley `" + other.name + "`",
                      touching, "a run that gets there ends with the contact", other);
  }

  // The arm angles between a tensioner's stops, in steps of at most 0.1 deg,
  // both stops included (one turn at most: the position repeats).
  static std::vector<double> anglesWithinStops(const ir::Tensioner& t) {
    const double range = std::min(t.stops->max - t.stops->min, 2 * kPi);
    const int steps = std::max(1, static_cast<int>(std::ceil(range / (0.1 * kPi / 180))));
    std::vector<double> angles;
    for (int k = 0; k <= steps; ++k) angles.push_back(t.stops->min + range * k / steps);
    return angles;
  }

  // Whether two arms' stops let their pulleys meet: both swept between their
  // stops.
  void armsMeetWithinStops(const ir::Tensioner& t, const ir::Pulley& own, const ir::Tensioner& u,
                           const ir::Pulley& other) {
    const std::vector<double> mine = anglesWithinStops(t), theirs = anglesWithinStops(u);
    std::vector<rt::Point> centres;
    for (const double b : theirs)
      centres.push_back(armCentre(u, b));
    for (const double a : mine) {
      const rt::Point c = armCentre(t, a);
      for (std::size_t k = 0; k < centres.size(); ++k) {
        if (!discsOverlap(c, centres[k], own, other)) continue;
        diagnostics_.report(Code::ContactWithinStops, t.stops->location,
                            "within their stops, the arms of tensioners `" + t.name + "` and `" +
                                u.name + "` can bring pulleys `" + own.name + "` and `" +
                                other.name + "` into each other (for one, with `" + t.name +
                                "` at " + degreesText(a) + " and `" + u.name + "` at " +
                                degreesText(theirs[k]) +
                                "); a run that gets there ends with the contact");
        diagnostics_.note(u.stops->location, "the stops of `" + u.name + "`");
        return;
      }
    }
  }

  // Whether the stops let the arm move one of its pulley's spans through a
  // third pulley (the belt would then touch a pulley it is not routed over):
  // the span's straight part at each arm angle between the stops, the other
  // pulleys at their nominal centres.
  void spansWithinStops(const ir::Tensioner& t) {
    for (const ir::Span& s : m_.spans) {
      if (s.from != t.pulley && s.to != t.pulley) continue;
      int through = -1;
      AngleRange crossing;
      for (const double angle : anglesWithinStops(t)) {
        std::pair<rt::Point, rt::Point> segment;
        if (!spanSegment(s, t.pulley, armCentre(t, angle), segment)) continue;  // the pulleys overlap: W607's case
        double distance = 0;
        const int j = pulleyOnSpan(segment, s.from, s.to, distance);
        if (j < 0 || (through >= 0 && j != through)) continue;
        through = j;
        crossing.add(angle);
      }
      if (through >= 0)
        warnWithinStops(Code::SpanThroughPulleyWithinStops, t,
                        "moves the span `" + s.name + "` through pulley `" +
                            m_.pulleys[static_cast<std::size_t>(through)].name + "`",
                        crossing,
                        "the belt would touch a pulley it is not routed over; a run that gets "
                        "there ends with the contact",
                        m_.pulleys[static_cast<std::size_t>(through)]);
    }
  }

  // The straight part of span s with pulley `moved` (on an arm) at `center`
  // and the others at their nominal centres; false without a common tangent.
  bool spanSegment(const ir::Span& s, int moved, rt::Point center,
                   std::pair<rt::Point, rt::Point>& segment) const {
    const ir::Pulley& a = m_.pulleys[static_cast<std::size_t>(s.from)];
    const ir::Pulley& b = m_.pulleys[static_cast<std::size_t>(s.to)];
    const double rhoA = sense(a, m_.loopSense) * a.radius;
    const double rhoB = sense(b, m_.loopSense) * b.radius;
    const rt::Point ca = s.from == moved ? center : point(a.center);
    const rt::Point cb = s.to == moved ? center : point(b.center);
    const rt::Tangent<double> tangent = rt::commonTangent(cb.x - ca.x, cb.y - ca.y, rhoA, rhoB);
    if (!tangent.exists) return false;
    segment = {rt::tangentPoint(ca, rhoA, tangent.direction),
               rt::tangentPoint(cb, rhoB, tangent.direction)};
    return true;
  }

  // The arm angles an arm can reach from its nominal angle, in steps of
  // kSweepStep, before its pulley touches a fixed pulley (which ends a run):
  // at most half a turn each way. The stops are not a limit here: the arm
  // presses into them.
  static constexpr double kSweepStep = 0.1 * kPi / 180;
  std::vector<double> reachableAngles(const ir::Tensioner& t) const {
    const ir::Pulley& own = m_.pulleys[static_cast<std::size_t>(t.pulley)];
    const auto touches = [&](double angle) {
      const rt::Point c = armCentre(t, angle);
      return std::any_of(m_.pulleys.begin(), m_.pulleys.end(), [&](const ir::Pulley& other) {
        return other.tensioner < 0 && discsOverlap(c, point(other.center), own, other);
      });
    };
    std::vector<double> angles{t.nominalAngle};
    const int steps = static_cast<int>(std::lround(kPi / kSweepStep));
    for (const int way : {-1, 1})
      for (int k = 1; k <= steps; ++k) {
        const double angle = t.nominalAngle + way * k * kSweepStep;
        if (touches(angle)) break;
        angles.push_back(angle);
      }
    return angles;
  }

  // The least clearance (distance less the pulley's radius) of each span and
  // pulley, indexed span * pulleys + pulley, over the angles arm t can reach,
  // the others at their nominal centres: the spans with an end on the arm's
  // pulley against the fixed pulleys, the other spans against the arm's
  // pulley; infinity for the pairs not swept.
  std::vector<double> sweptClearances(const ir::Tensioner& t) const {
    const std::size_t pulleys = m_.pulleys.size();
    std::vector<double> nearest(m_.spans.size() * pulleys, std::numeric_limits<double>::infinity());
    for (const double angle : reachableAngles(t)) {
      const rt::Point c = armCentre(t, angle);
      for (std::size_t k = 0; k < m_.spans.size(); ++k) {
        const ir::Span& s = m_.spans[k];
        const bool moving = s.from == t.pulley || s.to == t.pulley;
        std::pair<rt::Point, rt::Point> segment;
        if (!spanSegment(s, t.pulley, c, segment)) continue;
        for (std::size_t i = 0; i < pulleys; ++i) {
          const ir::Pulley& o = m_.pulleys[i];
          if (static_cast<int>(i) == s.from || static_cast<int>(i) == s.to) continue;
          if (moving ? o.tensioner >= 0 : static_cast<int>(i) != t.pulley) continue;
          const double d =
              rt::distanceToSegment(moving ? point(o.center) : c, segment.first, segment.second);
          nearest[k * pulleys + i] = std::min(nearest[k * pulleys + i], d - o.radius);
        }
      }
    }
    return nearest;
  }

  // The spans and pulleys off their route that each arm can bring together
  // (ir::Tensioner::clearances): those that come within the pulley's radius
  // in the sweep, or within the margin: between two samples no point of a
  // span moves more than about (L + r) times the step. Where two arms are
  // involved, the pair is guarded without a sweep (by the first tensioner).
  void findClearances() {
    const auto armOf = [&](int pulley) {
      return m_.pulleys[static_cast<std::size_t>(pulley)].tensioner;
    };
    for (std::size_t j = 0; j < m_.tensioners.size(); ++j) {
      ir::Tensioner& t = m_.tensioners[j];
      const double margin =
          2 * (t.armLength + m_.pulleys[static_cast<std::size_t>(t.pulley)].radius) * kSweepStep;
      const std::vector<double> nearest = sweptClearances(t);
      for (std::size_t k = 0; k < m_.spans.size(); ++k) {
        const ir::Span& s = m_.spans[k];
        for (std::size_t i = 0; i < m_.pulleys.size(); ++i) {
          if (static_cast<int>(i) == s.from || static_cast<int>(i) == s.to) continue;
          // The arms in the pair (one pulley each, so distinct): the first
          // owns the guard, another is named in its message.
          std::vector<int> arms;
          for (const int a : {armOf(s.from), armOf(s.to), m_.pulleys[i].tensioner})
            if (a >= 0) arms.push_back(a);
          std::sort(arms.begin(), arms.end());
          const int first = arms.empty() ? -1 : arms.front();
          const int other = arms.size() > 1 ? arms[1] : -1;
          if (first != static_cast<int>(j)) continue;
          if (other >= 0 || nearest[k * m_.pulleys.size() + i] < margin)
            t.clearances.push_back({static_cast<int>(k), static_cast<int>(i), other});
        }
      }
    }
  }

  // The pulleys each arm's pulley could touch (ir::Tensioner::contacts).
  void findContacts() {
    for (std::size_t j = 0; j < m_.tensioners.size(); ++j) {
      ir::Tensioner& t = m_.tensioners[j];
      if (t.stops) spansWithinStops(t);
      const ir::Pulley& own = m_.pulleys[static_cast<std::size_t>(t.pulley)];
      for (std::size_t i = 0; i < m_.pulleys.size(); ++i) {
        const ir::Pulley& other = m_.pulleys[i];
        if (static_cast<int>(i) == t.pulley) continue;
        const double reach = own.radius + other.radius;
        if (other.tensioner < 0) {
          // The arm circle's nearest point to the other centre is | |c_o - pivot| - L | away.
          const double d = std::hypot(other.center.x - t.pivot.x, other.center.y - t.pivot.y);
          if (std::abs(d - t.armLength) < reach) {
            t.contacts.push_back(static_cast<int>(i));
            if (t.stops) contactWithinStops(t, own, other);
          }
        } else if (static_cast<std::size_t>(other.tensioner) > j) {
          const ir::Tensioner& u = m_.tensioners[static_cast<std::size_t>(other.tensioner)];
          const double d = std::hypot(u.pivot.x - t.pivot.x, u.pivot.y - t.pivot.y);
          if (d < t.armLength + u.armLength + reach) {
            t.contacts.push_back(static_cast<int>(i));
            if (t.stops && u.stops) armsMeetWithinStops(t, own, u, other);
          }
        }
      }
    }
  }

  // Whether the spring (or the strut) presses the pulley into the belt, and
  // the strut's nominal length.
  void checkSpring(ir::Tensioner& t) {
    if (const ir::TorsionSpring* spring = t.spring()) {
      if (spring->torque < 0)
        diagnostics_.report(Code::SpringPullsOut, t.springLocation,
                            "the spring of tensioner `" + t.name +
                                "` pulls the pulley out of the belt (a positive torque presses "
                                "it in)");
      return;
    }
    ir::HydraulicStrut& s = *t.strut();
    const rt::StrutGeometry strut =
        rt::strutGeometry(point(t.pivot), s.attachment, t.nominalAngle, point(s.anchor));
    if (!(strut.length > 1e-6)) {
      diagnostics_.report(Code::InfeasibleArm, t.location,
                          "the strut of tensioner `" + t.name +
                              "` has no length: its anchor is the attachment point on the arm");
      return;
    }
    s.length = strut.length;
    // dx/d(angle) = a sin(angle between strut and arm): without that lever
    // the strut cannot turn the arm (and the sign test below would read noise).
    if (std::abs(strut.lengthPerAngle) < 1e-3 * s.attachment) {
      diagnostics_.report(Code::InfeasibleArm, t.location,
                          "the strut of tensioner `" + t.name +
                              "` lies along its arm at the nominal angle: it has no lever to turn "
                              "the arm; move the anchor off the arm's line");
      return;
    }
    // A strut pushing apart turns the arm with F dx/d(angle).
    if (s.preload * strut.lengthPerAngle * t.intoBelt < 0)
      diagnostics_.report(Code::SpringPullsOut, t.springLocation,
                          "the strut spring of tensioner `" + t.name +
                              "` pulls the pulley out of the belt: as the strut extends, the arm "
                              "turns away from the belt; move the anchor to the other side");
  }

  // The component of the arm's motion along a rig's axis, per radian.
  static double alongAxis(const ir::Tensioner& t, double direction) {
    const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, t.nominalAngle);
    return arm.perAngle.x * std::cos(direction) + arm.perAngle.y * std::sin(direction);
  }

  // A rig moves the pulley along its axis: the arm must move along it, and
  // reach every amplitude.
  bool checkRigAxis(const ir::Rig& rig, const ir::Tensioner& t) {
    if (std::abs(alongAxis(t, rig.direction)) < 1e-3 * t.armLength) {
      diagnostics_.report(Code::InfeasibleArm, rig.location,
                          "rig `" + rig.name + "` moves the pulley of tensioner `" + t.name +
                              "` across its arm's motion: the arm cannot follow its axis");
      return false;
    }
    const double c = std::cos(t.nominalAngle - rig.direction);
    for (const double a : rig.amplitudes) {
      if (std::abs(c) + a / t.armLength <= 1) continue;
      diagnostics_.report(Code::InfeasibleArm, rig.location,
                          "rig `" + rig.name + "` asks for " + millimetres(a) +
                              " along its axis; the arm of tensioner `" + t.name +
                              "` cannot reach that far");
      return false;
    }
    if (t.stops) rigWithinStops(rig, t);
    return true;
  }

  // A rig that pushes the arm onto its stops measures the stops, not the
  // tensioner: the arm's angle at +-A (rigMotion at a quarter and three
  // quarters of a period) against the stops.
  void rigWithinStops(const ir::Rig& rig, const ir::Tensioner& t) {
    const rt::TensionerParameters parameters = runtimeTensioner(t);
    for (const double a : rig.amplitudes) {
      for (const double phase : {0.5 * kPi, 1.5 * kPi}) {
        const double angle = rt::rigMotion(parameters, rig.direction, a, 1.0, phase).angle;
        if (angle >= t.stops->min && angle <= t.stops->max) continue;
        diagnostics_.report(Code::RigPastStops, rig.location,
                            "at " + millimetres(a) + " rig `" + rig.name + "` drives the arm of "
                                "tensioner `" + t.name + "` past its " +
                                (angle < t.stops->min ? "lower" : "upper") + " stop (to " +
                                degreesText(angle) + "): the forces it records include the stop's");
        diagnostics_.note(t.stops->location, "the stops");
        return;
      }
    }
  }

  // In a drive the axis defaults to the direction the pulley moves when it is
  // pressed into the belt.
  void rigsInTheDrive() {
    for (ir::Rig& rig : m_.rigs) {
      const ir::Tensioner& t = m_.tensioners[static_cast<std::size_t>(rig.tensioner)];
      if (!rig.directionGiven) {
        const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, t.nominalAngle);
        rig.direction = std::atan2(t.intoBelt * arm.perAngle.y, t.intoBelt * arm.perAngle.x);
      }
      checkRigAxis(rig, t);
    }
  }

  // Without a belt, the rig's axis says which way is "into the belt".
  void rigsAlone() {
    for (const ir::Rig& rig : m_.rigs) {
      ir::Tensioner& t = m_.tensioners[static_cast<std::size_t>(rig.tensioner)];
      if (!checkRigAxis(rig, t)) continue;
      const int into = alongAxis(t, rig.direction) > 0 ? 1 : -1;
      if (t.intoBelt != 0 && t.intoBelt != into) {
        diagnostics_.report(Code::InfeasibleArm, rig.location,
                            "rigs test tensioner `" + t.name +
                                "` along axes that press its pulley "
                                "in opposite senses");
        continue;
      }
      t.intoBelt = into;
    }
    for (std::size_t i = 0; i < m_.tensioners.size(); ++i)
      if (std::none_of(m_.rigs.begin(), m_.rigs.end(),
                       [&](const ir::Rig& r) { return r.tensioner == static_cast<int>(i); }))
        diagnostics_.report(Code::UnusedElement, m_.tensioners[i].location,
                            "tensioner `" + m_.tensioners[i].name + "` is not tested by any rig");
  }

  void assignCoordinates() {
    m_.stateLayout.clear();
    int q = 0;
    for (ir::Pulley& p : m_.pulleys) p.coordinate = p.prescribed ? -1 : q++;
    for (ir::Tensioner& t : m_.tensioners) t.coordinate = q++;
    m_.coordinateCount = q;
    int z = 0;
    for (ir::Tensioner& t : m_.tensioners)
      if (t.hydraulic()) t.internalState = 2 * q + z++;
    m_.internalStateCount = z;
    for (const ir::Pulley& p : m_.pulleys)
      if (p.coordinate >= 0) m_.stateLayout.push_back({p.coordinate, p.name, "rotation", "rad"});
    for (const ir::Tensioner& t : m_.tensioners)
      m_.stateLayout.push_back({t.coordinate, t.name, "arm angle", "rad"});
    for (const ir::Pulley& p : m_.pulleys)
      if (p.coordinate >= 0)
        m_.stateLayout.push_back({q + p.coordinate, p.name, "rotation rate", "rad/s"});
    for (const ir::Tensioner& t : m_.tensioners)
      m_.stateLayout.push_back({q + t.coordinate, t.name, "arm angle rate", "rad/s"});
    for (const ir::Tensioner& t : m_.tensioners)
      if (t.internalState >= 0)
        m_.stateLayout.push_back({t.internalState, t.name, "damper force", "N"});
  }

  ir::Model& m_;
  Diagnostics& diagnostics_;
};

}  // namespace

bool lowerModel(ir::Model& model, Diagnostics& diagnostics) {
  Lowering lowering(model, diagnostics);
  return lowering.run();
}

}  // namespace beltc
