#include "compiler/lower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/geometry.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/feasibility.hpp"
#include "compiler/layout.hpp"
#include "compiler/results.hpp"

namespace beltc {
namespace {

using layout::armCentre;
using layout::discsOverlap;
using layout::kPi;
using layout::point;
using layout::sense;

// The transformation: each step completes a part of the model and says
// (E601, E603, E605) where it cannot.
class Lowering {
 public:
  Lowering(ir::Model& model, Diagnostics& diagnostics) : m_(model), diagnostics_(diagnostics) {}

  // The loop sense, the spans and the wrap angles; false (E601, E603) if
  // the route has no belt loop.
  bool layOutBelt() {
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
      return false;
    }
    // The senses the route closes in: a belt loop that does not cross itself
    // nor run through a pulley (one that only runs through a pulley is the
    // fallback, so that the error says which span and which pulley).
    // Clockwise first: it is the reference drive's convention.
    int fallback = 0;
    std::vector<int> closing;
    for (const int candidate : {-1, +1}) {
      spanDirections(candidate, tangents);
      if (!isBeltLoop(candidate, tangents) || crosses(tangents, candidate)) continue;
      if (!runsThroughAPulley(tangents, candidate))
        closing.push_back(candidate);
      else if (fallback == 0)
        fallback = candidate;
    }
    if (closing.empty() && fallback == 0) {
      diagnostics_.report(Code::NotABeltLoop,
                          m_.pulleys[static_cast<std::size_t>(m_.route[0])].routeLocation,
                          "the route does not form a belt loop: with the pulleys in this order and "
                          "on these sides, the belt would cross itself or bend the wrong way round "
                          "a pulley (an inner pulley must lie on the loop, a back-side pulley must "
                          "press the belt into it); check the order of the route and each "
                          "pulley's `side`");
      return false;
    }
    const int given = m_.belt.direction;
    const auto name = [](int sense) { return sense > 0 ? "counter-clockwise" : "clockwise"; };
    int loopSense = closing.empty() ? fallback : closing.front();
    // Given a sense it does not close in (where it only runs through a
    // pulley that way, the check of the spans says so).
    if (given != 0 && std::find(closing.begin(), closing.end(), given) == closing.end() &&
        !(closing.empty() && fallback == given)) {
      diagnostics_.report(
          Code::NotABeltLoop, m_.belt.directionLocation,
          std::string("the route does not close with the belt running ") + name(given) +
              (closing.empty() ? std::string()
                               : std::string("; it closes with the belt running ") + name(-given)));
      diagnostics_.note(m_.pulleys[static_cast<std::size_t>(m_.route[0])].routeLocation,
                        "the route");
      return false;
    }
    if (given != 0) loopSense = given;
    if (given == 0 && closing.size() == 2) {
      // Mirror images (every two-pulley drive) have one layout: no warning.
      const auto lengthOf = [&](int sense) {
        spanDirections(sense, tangents);
        return beltLength(sense, tangents);
      };
      const double clockwise = lengthOf(-1), other = lengthOf(+1);
      if (std::abs(clockwise - other) > 1e-9 * clockwise) {
        diagnostics_.report(
            Code::BothSensesClose, m_.pulleys[static_cast<std::size_t>(m_.route[0])].routeLocation,
            "the route closes with the belt running either way: clockwise (taken, belt " +
                rt::formatShort(clockwise * 1e3, 5) + " mm) or counter-clockwise (belt " +
                rt::formatShort(other * 1e3, 5) +
                " mm); give the belt's `direction = clockwise` or `counterclockwise`");
        diagnostics_.note(m_.belt.location, "the belt");
      }
    }
    m_.loopSense = loopSense;
    spanDirections(loopSense, tangents);
    buildSpans(tangents);
    return true;
  }

  void buildSpans(const std::vector<rt::Tangent<double>>& tangents) {
    const std::size_t n = m_.route.size();
    const std::vector<rt::Point> centres = layout::nominalCentres(m_);
    m_.spans.clear();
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
      const auto [leave, arrive] = layout::spanEnds(m_, m_.loopSense, centres, k, tangents[k]);
      s.leavePoint = {leave.x, leave.y};
      s.arrivePoint = {arrive.x, arrive.y};
      s.location = a.routeLocation;
      m_.spans.push_back(std::move(s));
    }
    for (std::size_t k = 0; k < n; ++k) {
      ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(m_.route[k])];
      p.rotationSense = sense(p, m_.loopSense);
      p.wrapAngle = layout::wrapAt(m_, m_.loopSense, tangents, k);
    }
    m_.belt.length = beltLength(m_.loopSense, tangents);
  }

  // A belt given by its unstretched length L_free: the installation tension
  // of the nominal layout (length L), F_0 = EA (L - L_free) / sum l_0, as the
  // spans carry the strain and the wraps none (eq. 6); the arms' springs then
  // find the tension in the static equilibrium. It must be installable:
  // longer than the layout with the arms at their load stops (shorter, it
  // cannot be put on) and shorter than with them at their take-up stops
  // (longer, nothing tensions it); without arms, shorter than the layout;
  // and, for now, shorter than the nominal layout (below).
  bool tensionFromLength() {
    ir::Belt& belt = m_.belt;
    if (!(belt.freeLength > 0)) return true;
    const auto mm = [](double m) { return rt::formatShort(m * 1e3, 6) + " mm"; };
    const std::string what =
        "a belt of " + mm(belt.freeLength) + " (pitch, unstretched) cannot be installed: ";
    if (m_.tensioners.empty() && belt.freeLength >= belt.length) {
      diagnostics_.report(
          Code::OutOfRange, belt.lengthLocation,
          what + "the layout is " + mm(belt.length) + " long and has no arm to take it up");
      return false;
    }
    // With every arm at its load stop (side 0) or its take-up stop (side 1);
    // where one arm has no stops, the layout has no such bound at all.
    const bool stopped = !m_.tensioners.empty() &&
                         std::all_of(m_.tensioners.begin(), m_.tensioners.end(),
                                     [](const ir::Tensioner& t) { return t.stops && t.intoBelt; });
    double limits[2] = {0, 0};
    for (int side = 0; stopped && side < 2; ++side) {
      std::vector<std::pair<ir::Pulley*, ir::Vec2>> moved;
      for (const ir::Tensioner& t : m_.tensioners) {
        const double angle = side == 1 ? layout::freeArmStop(t) : layout::loadStop(t);
        ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(t.pulley)];
        moved.push_back({&p, p.center});
        const rt::Point at = rt::armPosition(point(t.pivot), t.armLength, angle).center;
        p.center = {at.x, at.y};
      }
      // Where the stop takes a pulley off the belt, the layout bounds nothing.
      std::vector<rt::Tangent<double>> tangents;
      if (spanDirections(m_.loopSense, tangents) && isBeltLoop(m_.loopSense, tangents) &&
          !crosses(tangents, m_.loopSense))
        limits[side] = beltLength(m_.loopSense, tangents);
      for (const auto& [p, center] : moved) p->center = center;
    }
    const bool tooShort = limits[0] > 0 && belt.freeLength <= limits[0];
    const bool tooLong = limits[1] > 0 && belt.freeLength >= limits[1];
    if (tooShort || tooLong) {
      const std::string load = mm(limits[0]) + " long with the arms at their load stops";
      const std::string takeUp = mm(limits[1]) + " long with the arms at their take-up stops";
      diagnostics_.report(
          Code::OutOfRange, belt.lengthLocation,
          what + "the layout is " +
              (limits[0] > 0 && limits[1] > 0 ? load + " and " + takeUp + "; it must lie between"
               : tooShort                     ? load + "; it must be longer"
                                              : takeUp + "; it must be shorter"));
      return false;
    }
    // The static equilibrium starts from the nominal layout: a belt that
    // hangs slack there leaves the pulleys nothing to balance (Newton's
    // method would find the Jacobian singular).
    if (belt.freeLength >= belt.length) {
      diagnostics_.report(Code::OutOfRange, belt.lengthLocation,
                          "a belt of " + mm(belt.freeLength) +
                              " (pitch, unstretched) hangs slack in the nominal layout (" +
                              mm(belt.length) +
                              "): give the arms nominal angles at which it is taut, nearer their "
                              "working position");
      return false;
    }
    belt.tension = layout::installationTension(m_, belt.freeLength);
    // The range a given `tension` has (belt.cpp).
    if (belt.tension < 1 || belt.tension > 1e5) {
      diagnostics_.report(Code::OutOfRange, belt.lengthLocation,
                          "a belt of " + mm(belt.freeLength) +
                              " (pitch, unstretched) on a layout of " + mm(belt.length) +
                              " would be installed at " + rt::formatShort(belt.tension, 4) +
                              " N, outside 1 to 100000 N (an installation tension)");
      return false;
    }
    return true;
  }

  // Which way each arm presses its pulley into the belt: the sense of
  // rotation that lengthens the belt path (E605 if neither does), and the
  // strut's nominal length.
  void armSenses() {
    for (ir::Tensioner& t : m_.tensioners) {
      const ir::Pulley& p = m_.pulleys[static_cast<std::size_t>(t.pulley)];
      const double lengthening = layout::takeUp(m_, t, t.nominalAngle, layout::nominalCentres(m_));
      if (std::abs(lengthening) < 1e-3 * t.armLength) {
        diagnostics_.report(Code::InfeasibleArm, t.location,
                            "the arm of tensioner `" + t.name + "` moves pulley `" + p.name +
                                "` along the belt, not into it: at the nominal angle a turn of the "
                                "arm hardly changes the belt length; turn the arm");
        continue;
      }
      t.intoBelt = lengthening > 0 ? 1 : -1;
      catalogueForm(t);
      strutLength(t);
    }
  }

  // A tensioner in catalogue form: its free arm must lie into the belt from
  // the nominal angle (E605), where the spring turns the arm without a
  // belt; a spring given by its torque M_f there has, at the nominal angle,
  // M_0 = M_f + k (the turn from the free arm out to the nominal angle)
  // (physics.md §3: M(angle) = M_0 - k (angle - nominal), into the belt).
  void catalogueForm(ir::Tensioner& t) {
    if (!t.freeArm) return;
    const double turn = t.intoBelt * (*t.freeArm - t.nominalAngle);
    if (!(turn > 0)) {
      diagnostics_.report(Code::InfeasibleArm, t.stops->location,
                          "the free arm of tensioner `" + t.name + "` at " +
                              layout::degreesText(*t.freeArm) +
                              " lies out of the belt from its nominal angle (" +
                              layout::degreesText(t.nominalAngle) +
                              "): the arm presses its pulley into the belt turning " +
                              (t.intoBelt > 0 ? "counter-clockwise" : "clockwise") +
                              ", so the free arm is the stop on that side (are `free_arm` and "
                              "`load_stop` swapped?)");
      return;
    }
    if (ir::TorsionSpring* spring = std::get_if<ir::TorsionSpring>(&t.type))
      if (spring->torqueAtFreeArm) spring->torque = *spring->torqueAtFreeArm + spring->rate * turn;
  }

  // A hydraulic tensioner's nominal strut length; E605 if it has none.
  void strutLength(ir::Tensioner& t) {
    ir::HydraulicStrut* s = t.strut();
    if (!s) return;
    const rt::StrutGeometry strut =
        rt::strutGeometry(point(t.pivot), s->attachment, t.nominalAngle, point(s->anchor));
    if (!(strut.length > 1e-6)) {
      diagnostics_.report(Code::InfeasibleArm, t.location,
                          "the strut of tensioner `" + t.name +
                              "` has no length: its anchor is the attachment point on the arm");
      return;
    }
    s->length = strut.length;
  }

  // The pulleys each arm's pulley could touch (ir::Tensioner::contacts).
  void findContacts() {
    for (std::size_t j = 0; j < m_.tensioners.size(); ++j) {
      ir::Tensioner& t = m_.tensioners[j];
      for (std::size_t i = 0; i < m_.pulleys.size(); ++i) {
        const ir::Pulley& other = m_.pulleys[i];
        if (static_cast<int>(i) == t.pulley) continue;
        const double reach = m_.pulleys[static_cast<std::size_t>(t.pulley)].radius + other.radius;
        if (other.tensioner < 0) {
          // The arm circle's nearest point to the other centre is | |c_o - pivot| - L | away.
          const double d = std::hypot(other.center.x - t.pivot.x, other.center.y - t.pivot.y);
          if (std::abs(d - t.armLength) < reach) t.contacts.push_back(static_cast<int>(i));
        } else if (static_cast<std::size_t>(other.tensioner) > j) {
          const ir::Tensioner& u = m_.tensioners[static_cast<std::size_t>(other.tensioner)];
          const double d = std::hypot(u.pivot.x - t.pivot.x, u.pivot.y - t.pivot.y);
          if (d < t.armLength + u.armLength + reach) t.contacts.push_back(static_cast<int>(i));
        }
      }
    }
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
        if (!layout::spanSegment(m_, s, t.pulley, c, segment)) continue;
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

  // In a drive a rig's axis defaults to the direction the pulley moves when
  // it is pressed into the belt.
  void rigAxes() {
    for (ir::Rig& rig : m_.rigs) {
      const ir::Tensioner& t = m_.tensioners[static_cast<std::size_t>(rig.tensioner)];
      if (rig.directionGiven) continue;
      const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, t.nominalAngle);
      rig.direction = std::atan2(t.intoBelt * arm.perAngle.y, t.intoBelt * arm.perAngle.x);
    }
  }

  // Without a belt, the rig's axis says which way is "into the belt"; rigs
  // pressing the pulley in opposite senses are E605.
  void rigSense(const ir::Rig& rig) {
    ir::Tensioner& t = m_.tensioners[static_cast<std::size_t>(rig.tensioner)];
    const int into = layout::alongAxis(t, rig.direction) > 0 ? 1 : -1;
    if (t.intoBelt != 0 && t.intoBelt != into) {
      diagnostics_.report(Code::InfeasibleArm, rig.location,
                          "rigs test tensioner `" + t.name +
                              "` along axes that press its pulley "
                              "in opposite senses");
      return;
    }
    t.intoBelt = into;
  }

  void assignCoordinates() {
    m_.stateLayout.clear();
    int q = 0;
    for (ir::Pulley& p : m_.pulleys) p.coordinate = p.prescribed ? -1 : q++;
    for (ir::Tensioner& t : m_.tensioners) t.coordinate = q++;
    for (ir::Rotor& r : m_.rotors) r.coordinate = r.prescribed ? -1 : q++;
    m_.coordinateCount = q;
    int z = 0;
    for (ir::Tensioner& t : m_.tensioners)
      if (t.hydraulic()) t.internalState = 2 * q + z++;
    for (ir::Pulley& p : m_.pulleys)
      if (p.slip == ir::SlipModel::Capstan || p.slip == ir::SlipModel::Creep)
        p.slipState = 2 * q + z++;
    m_.internalStateCount = z;
    for (const ir::Pulley& p : m_.pulleys)
      if (p.coordinate >= 0) m_.stateLayout.push_back({p.coordinate, p.name, "rotation", "rad"});
    for (const ir::Tensioner& t : m_.tensioners)
      m_.stateLayout.push_back({t.coordinate, t.name, "arm angle", "rad"});
    for (const ir::Rotor& r : m_.rotors)
      if (r.coordinate >= 0) m_.stateLayout.push_back({r.coordinate, r.name, "rotation", "rad"});
    for (const ir::Pulley& p : m_.pulleys)
      if (p.coordinate >= 0)
        m_.stateLayout.push_back({q + p.coordinate, p.name, "rotation rate", "rad/s"});
    for (const ir::Tensioner& t : m_.tensioners)
      m_.stateLayout.push_back({q + t.coordinate, t.name, "arm angle rate", "rad/s"});
    for (const ir::Rotor& r : m_.rotors)
      if (r.coordinate >= 0)
        m_.stateLayout.push_back({q + r.coordinate, r.name, "rotation rate", "rad/s"});
    for (const ir::Tensioner& t : m_.tensioners)
      if (t.internalState >= 0)
        m_.stateLayout.push_back({t.internalState, t.name, "damper force", "N"});
    for (const ir::Pulley& p : m_.pulleys)
      if (p.slipState >= 0) m_.stateLayout.push_back({p.slipState, p.name, "belt slip", "m"});
  }

  // The engine cycle the analyses record: two crank turns for a four-stroke
  // engine, one for a two-stroke.
  void cycleAngle() {
    const int strokes =
        m_.excitation >= 0 ? m_.excitations[static_cast<std::size_t>(m_.excitation)].strokes : 4;
    m_.cycleAngle = strokes == 4 ? 4 * kPi : 2 * kPi;
  }

 private:
  const ir::Pulley& pulleyAt(std::size_t routePosition) const {
    return m_.pulleys[static_cast<std::size_t>(m_.route[routePosition % m_.route.size()])];
  }

  double beltLength(int loopSense, const std::vector<rt::Tangent<double>>& tangents) const {
    return layout::beltLength(m_, loopSense, tangents);
  }

  // Directions of all spans for a loop sense, the pulleys at their centres
  // (an arm's where the step has put it); false if a tangent is missing.
  bool spanDirections(int loopSense, std::vector<rt::Tangent<double>>& tangents) const {
    return layout::spanTangents(m_, loopSense, layout::nominalCentres(m_), tangents);
  }

  // The loop closes with one full turn of the belt direction:
  // sum over inner pulleys of the wrap minus sum over back pulleys = 2 pi.
  bool isBeltLoop(int loopSense, const std::vector<rt::Tangent<double>>& tangents) const {
    const std::size_t n = m_.route.size();
    double turning = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const ir::Pulley& p = pulleyAt(k);
      const double wrap = layout::wrapAt(m_, loopSense, tangents, k);
      turning += p.side == ir::Side::Inner ? wrap : -wrap;
    }
    return std::abs(turning - 2 * kPi) < 1e-6;
  }

  // The straight part of each span, for a loop sense.
  std::vector<std::pair<rt::Point, rt::Point>> spanSegments(
      const std::vector<rt::Tangent<double>>& tangents, int loopSense) const {
    std::vector<std::pair<rt::Point, rt::Point>> segments;
    const std::vector<rt::Point> centres = layout::nominalCentres(m_);
    for (std::size_t k = 0; k < tangents.size(); ++k)
      segments.push_back(layout::spanEnds(m_, loopSense, centres, k, tangents[k]));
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

  bool runsThroughAPulley(const std::vector<rt::Tangent<double>>& tangents, int loopSense) const {
    const auto segments = spanSegments(tangents, loopSense);
    double distance = 0;
    for (std::size_t k = 0; k < segments.size(); ++k)
      if (layout::pulleyOnSpan(m_, segments[k], m_.route[k], m_.route[(k + 1) % m_.route.size()],
                               distance) >= 0)
        return true;
    return false;
  }

  ir::Model& m_;
  Diagnostics& diagnostics_;
};

}  // namespace

bool lowerModel(ir::Model& model, Diagnostics& diagnostics) {
  Lowering lower(model, diagnostics);
  Feasibility check(model, diagnostics);
  const int errors = diagnostics.errorCount();
  const auto clean = [&] { return diagnostics.errorCount() == errors; };
  if (model.rigOnly) {
    for (const ir::Rig& rig : model.rigs)
      if (check.rigAxis(rig)) lower.rigSense(rig);
    check.untested();
    for (ir::Tensioner& t : model.tensioners) {
      if (t.intoBelt == 0) continue;
      lower.catalogueForm(t);
      lower.strutLength(t);
      check.spring(t);
    }
    return clean();
  }
  check.overlaps();
  if (!clean()) return false;
  if (!lower.layOutBelt()) return false;
  check.spans();
  if (!clean()) return false;
  lower.armSenses();
  if (!lower.tensionFromLength()) return false;
  for (const ir::Tensioner& t : model.tensioners)
    if (t.intoBelt != 0) check.spring(t);
  lower.findContacts();
  for (const ir::Tensioner& t : model.tensioners) check.withinStops(t);
  lower.findClearances();
  if (!clean()) return false;
  lower.rigAxes();
  for (const ir::Rig& rig : model.rigs) check.rigAxis(rig);
  if (!clean()) return false;
  lower.assignCoordinates();
  lower.cycleAngle();
  check.stiffness();
  return clean();
}

}  // namespace beltc
