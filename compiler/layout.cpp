#include "compiler/layout.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/results.hpp"

namespace beltc::layout {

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

rt::Point armCentre(const ir::Tensioner& t, double angle) {
  return rt::armPosition(point(t.pivot), t.armLength, angle).center;
}

double alongAxis(const ir::Tensioner& t, double direction) {
  const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, t.nominalAngle);
  return arm.perAngle.x * std::cos(direction) + arm.perAngle.y * std::sin(direction);
}

bool discsOverlap(rt::Point a, rt::Point b, const ir::Pulley& p, const ir::Pulley& q) {
  return rt::contactGuard(a, b, p.radius + q.radius) < 0;
}

int pulleyOnSpan(const ir::Model& m, const std::pair<rt::Point, rt::Point>& segment, int from,
                 int to, double& distance) {
  for (std::size_t j = 0; j < m.pulleys.size(); ++j) {
    if (static_cast<int>(j) == from || static_cast<int>(j) == to) continue;
    const ir::Pulley& other = m.pulleys[j];
    distance = rt::distanceToSegment(point(other.center), segment.first, segment.second);
    if (distance < other.radius * (1 - 1e-9)) return static_cast<int>(j);
  }
  return -1;
}

bool spanSegment(const ir::Model& m, const ir::Span& s, int moved, rt::Point center,
                 std::pair<rt::Point, rt::Point>& segment) {
  const ir::Pulley& a = m.pulleys[static_cast<std::size_t>(s.from)];
  const ir::Pulley& b = m.pulleys[static_cast<std::size_t>(s.to)];
  const double rhoA = sense(a, m.loopSense) * a.radius;
  const double rhoB = sense(b, m.loopSense) * b.radius;
  const rt::Point ca = s.from == moved ? center : point(a.center);
  const rt::Point cb = s.to == moved ? center : point(b.center);
  const rt::Tangent<double> tangent = rt::commonTangent(cb.x - ca.x, cb.y - ca.y, rhoA, rhoB);
  if (!tangent.exists) return false;
  segment = {rt::tangentPoint(ca, rhoA, tangent.direction),
             rt::tangentPoint(cb, rhoB, tangent.direction)};
  return true;
}

std::vector<rt::Point> nominalCentres(const ir::Model& m) {
  std::vector<rt::Point> centres;
  for (const ir::Pulley& p : m.pulleys) centres.push_back(point(p.center));
  return centres;
}

namespace {
const ir::Pulley& pulleyAt(const ir::Model& m, std::size_t routePosition) {
  return m.pulleys[static_cast<std::size_t>(m.route[routePosition % m.route.size()])];
}
}  // namespace

bool spanTangents(const ir::Model& m, int loopSense, const std::vector<rt::Point>& centres,
                  std::vector<rt::Tangent<double>>& tangents) {
  tangents.clear();
  bool ok = true;
  for (std::size_t k = 0; k < m.route.size(); ++k) {
    const std::size_t from = static_cast<std::size_t>(m.route[k]);
    const std::size_t to = static_cast<std::size_t>(m.route[(k + 1) % m.route.size()]);
    const ir::Pulley& a = m.pulleys[from];
    const ir::Pulley& b = m.pulleys[to];
    tangents.push_back(
        rt::commonTangent(centres[to].x - centres[from].x, centres[to].y - centres[from].y,
                          sense(a, loopSense) * a.radius, sense(b, loopSense) * b.radius));
    ok = ok && tangents.back().exists;
  }
  return ok;
}

std::pair<rt::Point, rt::Point> spanEnds(const ir::Model& m, int loopSense,
                                         const std::vector<rt::Point>& centres, std::size_t k,
                                         const rt::Tangent<double>& tangent) {
  const std::size_t n = m.route.size();
  const std::size_t from = static_cast<std::size_t>(m.route[k % n]);
  const std::size_t to = static_cast<std::size_t>(m.route[(k + 1) % n]);
  const ir::Pulley& a = m.pulleys[from];
  const ir::Pulley& b = m.pulleys[to];
  return {rt::tangentPoint(centres[from], sense(a, loopSense) * a.radius, tangent.direction),
          rt::tangentPoint(centres[to], sense(b, loopSense) * b.radius, tangent.direction)};
}

double wrapAt(const ir::Model& m, int loopSense, const std::vector<rt::Tangent<double>>& tangents,
              std::size_t k) {
  const std::size_t n = m.route.size();
  return rt::wrapAngle(sense(pulleyAt(m, k), loopSense), tangents[(k + n - 1) % n].direction,
                       tangents[k].direction);
}

double beltLength(const ir::Model& m, int loopSense,
                  const std::vector<rt::Tangent<double>>& tangents) {
  const std::size_t n = m.route.size();
  double length = 0;
  for (std::size_t k = 0; k < n; ++k) length += tangents[k].length;
  for (std::size_t k = 0; k < n; ++k)
    length += pulleyAt(m, k).radius * wrapAt(m, loopSense, tangents, k);
  return length;
}

double takeUp(const ir::Model& m, const ir::Tensioner& t, double angle,
              std::vector<rt::Point> centres) {
  const rt::ArmPosition arm = rt::armPosition(point(t.pivot), t.armLength, angle);
  centres[static_cast<std::size_t>(t.pulley)] = arm.center;
  double lengthening = 0;
  for (const ir::Span& s : m.spans) {
    if (s.from != t.pulley && s.to != t.pulley) continue;
    const ir::Pulley& a = m.pulleys[static_cast<std::size_t>(s.from)];
    const ir::Pulley& b = m.pulleys[static_cast<std::size_t>(s.to)];
    const rt::SpanStretchPartials partials = rt::spanStretchPartials(
        centres[static_cast<std::size_t>(s.from)], centres[static_cast<std::size_t>(s.to)],
        sense(a, m.loopSense) * a.radius, sense(b, m.loopSense) * b.radius, runtimeSpanReference(s),
        0, 0);
    const rt::Point byCenter =
        s.from == t.pulley ? partials.byLeavingCenter : partials.byArrivingCenter;
    lengthening += byCenter.x * arm.perAngle.x + byCenter.y * arm.perAngle.y;
  }
  return lengthening;
}

double freeArmStop(const ir::Tensioner& t) {
  return t.intoBelt > 0 ? t.stops->max : t.stops->min;
}

double loadStop(const ir::Tensioner& t) {
  return t.intoBelt > 0 ? t.stops->min : t.stops->max;
}

namespace {
double freeSpanLength(const ir::Model& m) {
  double length = 0;
  for (const ir::Span& s : m.spans) length += s.length;
  return length;
}
}  // namespace

double installationTension(const ir::Model& m, double freeLength) {
  return m.belt.stiffness * (m.belt.length - freeLength) / freeSpanLength(m);
}

double freeLength(const ir::Model& m, double tension) {
  return m.belt.length - tension * freeSpanLength(m) / m.belt.stiffness;
}

std::vector<double> anglesWithinStops(const ir::Tensioner& t) {
  const double range = std::min(t.stops->max - t.stops->min, 2 * kPi);
  const int steps = std::max(1, static_cast<int>(std::ceil(range / (0.1 * kPi / 180))));
  std::vector<double> angles;
  for (int k = 0; k <= steps; ++k) angles.push_back(t.stops->min + range * k / steps);
  return angles;
}

}  // namespace beltc::layout
