#include "compiler/feasibility.hpp"

#include <algorithm>
#include <cmath>

#include "beltc/runtime/coupling.hpp"
#include "beltc/runtime/format.hpp"
#include "beltc/runtime/integrators/common.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/layout.hpp"
#include "compiler/lower.hpp"
#include "compiler/results.hpp"

namespace beltc {

using layout::armCentre;
using layout::degreesText;
using layout::discsOverlap;
using layout::kPi;
using layout::millimetres;
using layout::point;

// The arm angles, between the stops, at which something happens.
struct Feasibility::AngleRange {
  bool empty = true;
  double first = 0, last = 0;
  void add(double angle) {
    if (empty) first = angle;
    empty = false;
    last = angle;
  }
};

void Feasibility::overlaps() {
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

void Feasibility::spans() {
  for (const ir::Span& s : m_.spans) {
    const ir::Pulley& a = m_.pulleys[static_cast<std::size_t>(s.from)];
    const ir::Pulley& b = m_.pulleys[static_cast<std::size_t>(s.to)];
    double distance = 0;
    const int j = layout::pulleyOnSpan(m_, {point(s.leavePoint), point(s.arrivePoint)}, s.from,
                                       s.to, distance);
    if (j < 0) continue;
    const ir::Pulley& other = m_.pulleys[static_cast<std::size_t>(j)];
    diagnostics_.report(Code::SpanThroughPulley, a.routeLocation,
                        "the span from `" + a.name + "` to `" + b.name + "` runs through pulley `" +
                            other.name + "` (" + millimetres(distance) +
                            " from its centre, radius " + millimetres(other.radius) + ")");
    diagnostics_.note(other.location, "`" + other.name + "` is declared here");
  }
  for (const int k : m_.route) {
    const ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(k)];
    if (p.wrapAngle < kMinimumWrapDegrees * kPi / 180) {
      diagnostics_.report(Code::SmallWrapAngle, p.routeLocation,
                          "the belt wraps pulley `" + p.name + "` by only " +
                              degreesText(p.wrapAngle) +
                              "; it can hardly transmit torque or guide the belt");
    }
  }
}

void Feasibility::spring(const ir::Tensioner& t) {
  if (const ir::TorsionSpring* spring = t.spring()) {
    if (spring->torque < 0)
      diagnostics_.report(Code::SpringPullsOut, t.springLocation,
                          "the spring of tensioner `" + t.name +
                              "` pulls the pulley out of the belt (a positive torque presses "
                              "it in)");
    return;
  }
  const ir::HydraulicStrut& s = *t.strut();
  if (!(s.length > 0)) return;  // lowering said so
  const rt::StrutGeometry strut =
      rt::strutGeometry(point(t.pivot), s.attachment, t.nominalAngle, point(s.anchor));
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

// A warning at the tensioner's stops about what happens within them, for
// arm angles `range`, with a note at the pulley concerned.
void Feasibility::warnWithinStops(Code code, const ir::Tensioner& t, const std::string& what,
                                  const AngleRange& range, const std::string& consequence,
                                  const ir::Pulley& other) {
  diagnostics_.report(code, t.stops->location,
                      "within its stops, the arm of tensioner `" + t.name + "` " + what +
                          " (arm angles " + degreesText(range.first) + " to " +
                          degreesText(range.last) + "); " + consequence);
  diagnostics_.note(other.location, "`" + other.name + "` is declared here");
}

void Feasibility::withinStops(const ir::Tensioner& t) {
  if (!t.stops) return;
  spansWithinStops(t);
  const ir::Pulley& own = m_.pulleys[static_cast<std::size_t>(t.pulley)];
  for (const int i : t.contacts) {
    const ir::Pulley& other = m_.pulleys[static_cast<std::size_t>(i)];
    if (other.tensioner < 0) {
      contactWithinStops(t, own, other);
    } else {
      const ir::Tensioner& u = m_.tensioners[static_cast<std::size_t>(other.tensioner)];
      if (u.stops) armsMeetWithinStops(t, own, u, other);
    }
  }
}

// Whether the stops let the arm bring its pulley into a fixed pulley: the
// arm swept between them in steps of at most 0.1 deg, both stops included.
void Feasibility::contactWithinStops(const ir::Tensioner& t, const ir::Pulley& own,
                                     const ir::Pulley& other) {
  AngleRange touching;
  for (const double angle : layout::anglesWithinStops(t)) {
    if (discsOverlap(armCentre(t, angle), point(other.center), own, other)) touching.add(angle);
  }
  if (!touching.empty)
    warnWithinStops(Code::ContactWithinStops, t,
                    "can bring pulley `" + own.name + "` into pulley `" + other.name + "`",
                    touching, "a run that gets there ends with the contact", other);
}

// Whether two arms' stops let their pulleys meet: both swept between their
// stops.
void Feasibility::armsMeetWithinStops(const ir::Tensioner& t, const ir::Pulley& own,
                                      const ir::Tensioner& u, const ir::Pulley& other) {
  const std::vector<double> mine = layout::anglesWithinStops(t),
                            theirs = layout::anglesWithinStops(u);
  std::vector<rt::Point> centres;
  for (const double b : theirs) centres.push_back(armCentre(u, b));
  for (const double a : mine) {
    const rt::Point c = armCentre(t, a);
    for (std::size_t k = 0; k < centres.size(); ++k) {
      if (!discsOverlap(c, centres[k], own, other)) continue;
      diagnostics_.report(Code::ContactWithinStops, t.stops->location,
                          "within their stops, the arms of tensioners `" + t.name + "` and `" +
                              u.name + "` can bring pulleys `" + own.name + "` and `" + other.name +
                              "` into each other (for one, with `" + t.name + "` at " +
                              degreesText(a) + " and `" + u.name + "` at " +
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
void Feasibility::spansWithinStops(const ir::Tensioner& t) {
  for (const ir::Span& s : m_.spans) {
    if (s.from != t.pulley && s.to != t.pulley) continue;
    int through = -1;
    AngleRange crossing;
    for (const double angle : layout::anglesWithinStops(t)) {
      std::pair<rt::Point, rt::Point> segment;
      // Without a tangent the pulleys overlap: W607's case.
      if (!layout::spanSegment(m_, s, t.pulley, armCentre(t, angle), segment)) continue;
      double distance = 0;
      const int j = layout::pulleyOnSpan(m_, segment, s.from, s.to, distance);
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

bool Feasibility::rigAxis(const ir::Rig& rig) {
  const ir::Tensioner& t = m_.tensioners[static_cast<std::size_t>(rig.tensioner)];
  if (std::abs(layout::alongAxis(t, rig.direction)) < 1e-3 * t.armLength) {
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
void Feasibility::rigWithinStops(const ir::Rig& rig, const ir::Tensioner& t) {
  const rt::TensionerParameters parameters = runtimeTensioner(t);
  for (const double a : rig.amplitudes) {
    for (const double phase : {0.5 * kPi, 1.5 * kPi}) {
      const double angle = rt::rigMotion(parameters, rig.direction, a, 1.0, phase).angle;
      if (angle >= t.stops->min && angle <= t.stops->max) continue;
      diagnostics_.report(Code::RigPastStops, rig.location,
                          "at " + millimetres(a) + " rig `" + rig.name +
                              "` drives the arm of tensioner `" + t.name + "` past its " +
                              (angle < t.stops->min ? "lower" : "upper") + " stop (to " +
                              degreesText(angle) + "): the forces it records include the stop's");
      diagnostics_.note(t.stops->location, "the stops");
      return;
    }
  }
}

void Feasibility::untested() {
  for (std::size_t i = 0; i < m_.tensioners.size(); ++i)
    if (std::none_of(m_.rigs.begin(), m_.rigs.end(),
                     [&](const ir::Rig& r) { return r.tensioner == static_cast<int>(i); }))
      diagnostics_.report(Code::UnusedElement, m_.tensioners[i].location,
                          "tensioner `" + m_.tensioners[i].name + "` is not tested by any rig");
}

namespace {
// An analysis that would need more than this many steps of an explicit
// integrator per operating point gets warning W610.
constexpr double kStiffSteps = 1e6;
}  // namespace

// An explicit integrator's step is bounded by the fastest motion, whatever
// the tolerance: |lambda| h below about 3.3 for Dormand-Prince, 2.5 with its
// step-size control (the drive of tests/errors/stiff-pulley.belt with a
// 1e-7 kg*m^2 pulley, |lambda| = 5.7e5 /s over 22 cycles, 3.3 s: 837 976
// steps, the estimate 7.55e5; Bulirsch-Stoer takes fewer, longer steps,
// 349 744). A pulley of inertia J between spans of lengths l_a, l_b turns
// against the stiffness r^2 EA (1/l_a + 1/l_b) and the damping
// r^2 DA (1/l_a + 1/l_b): |lambda| is about the larger of sqrt(k/J) and c/J.
// A coupling between bodies of inertias J_a and J_b (a prescribed body: 1/J =
// 0) turns them against each other with |lambda| about the larger of
// sqrt(k / J) and d / J, 1/J = 1/J_a + 1/J_b; a clutch's k is its engaged
// stiffness where it passes the constant loads of the rotors that turn with
// its pulley (a clutch that drives a belt pulley, a crank decoupler's: the
// belt's torque there from the other pulleys' constant loads), d k psi^e /
// d psi = e c psi^(e-1) (at least 1 N*m: a clutch without such loads still
// engages).
// An analysis that would need more than a million such steps per operating
// point gets a warning, one that would need more than the run's step limit
// an error.
void Feasibility::stiffness() {
  const std::size_t n = m_.route.size();
  double fastest = 0;
  std::string which;  // "pulley `Alt` responds on its spans"
  std::string name;
  Location where;
  for (std::size_t k = 0; k < n; ++k) {
    const ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(m_.route[k])];
    if (p.prescribed || !(p.inertia > 0)) continue;
    const auto span = [&](std::size_t i) {
      return rt::spanParameters(m_.belt.tension, m_.belt.stiffness, m_.belt.damping,
                                m_.spans[i].length);
    };
    const rt::SpanParameters in = span((k + n - 1) % n), out = span(k);
    const double r2 = p.radius * p.radius;
    const double rate =
        std::max(std::sqrt(r2 * (in.stiffnessPerLength + out.stiffnessPerLength) / p.inertia),
                 r2 * (in.dampingPerLength + out.dampingPerLength) / p.inertia);
    if (rate > fastest)
      fastest = rate, which = "pulley `" + p.name + "` responds on its spans", name = p.name,
      where = p.location;
  }
  const auto inverseInertia = [&](const ir::Body& b) {
    return ir::prescribed(m_, b) ? 0.0 : 1 / ir::inertiaOf(m_, b);
  };
  for (const ir::Coupling& c : m_.couplings) {
    const double perInertia = inverseInertia(c.driving) + inverseInertia(c.driven);
    double stiffness = c.rate, damping = c.damping;
    if (c.kind == ir::Coupling::Kind::OneWayClutch) {
      const auto constant = [](const ir::LoadTorque& l) {
        return l.kind == ir::LoadTorque::Kind::Constant ? std::abs(l.constant) : 0.0;
      };
      // The rotors' loads behind its pulley; to a belt pulley (a crank
      // decoupler), the belt's torque there: the others' loads by the radii.
      const auto behind = [&](int pulley) {
        double torque = 0;
        for (const ir::Rotor& r : m_.rotors)
          if (r.pulley == pulley) torque += constant(r.load);
        return torque;
      };
      double torque = 0;
      if (c.driven.kind == ir::Body::Kind::Pulley) {
        const double radius = m_.pulleys[static_cast<std::size_t>(c.driven.index)].radius;
        for (std::size_t i = 0; i < m_.pulleys.size(); ++i)
          if (static_cast<int>(i) != c.driven.index)
            torque += radius / m_.pulleys[i].radius *
                      (constant(m_.pulleys[i].load) + behind(static_cast<int>(i)));
      } else {
        torque = behind(c.driving.kind == ir::Body::Kind::Pulley
                            ? c.driving.index
                            : m_.rotors[static_cast<std::size_t>(c.driving.index)].pulley);
      }
      stiffness = rt::clutchStiffnessAt({c.stiffness, c.exponent, c.dragViscous, c.dragCoulomb},
                                        std::max(torque, 1.0));
      damping = c.dragViscous;
    }
    const double rate = std::max(std::sqrt(stiffness * perInertia), damping * perInertia);
    if (rate > fastest)
      fastest = rate,
      which = std::string(c.keyword()) + " `" + c.name + "` turns its bodies against each other",
      name = c.name, where = c.location;
  }
  if (which.empty()) return;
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
                            "): " + which + " within " + rt::formatShort(1 / fastest) +
                            " s, which an explicit integrator must resolve; check its "
                            "inertia, or use `integrator = cvode`");
    diagnostics_.note(where, "`" + name + "` is declared here");
  }
}

}  // namespace beltc
