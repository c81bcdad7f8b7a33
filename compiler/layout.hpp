// What lowering (lower.cpp) and the feasibility checks (feasibility.cpp)
// both ask of a laid-out drive: where an arm puts its pulley, which pulley a
// span runs through, the arm angles between the stops, and how their
// messages write lengths and angles.
#pragma once

#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "beltc/runtime/geometry.hpp"
#include "compiler/ir.hpp"

namespace beltc::layout {

inline constexpr double kPi = std::numbers::pi;

inline rt::Point point(const ir::Vec2& v) {
  return {v.x, v.y};
}

// "12.5 mm", "-95 deg": a message's length and angle, to 4 and 3 digits.
std::string millimetres(double metres);
std::string degreesText(double rad);

// The sense in which the belt turns round pulley `p` for a loop sense:
// an inner pulley the loop's, a back-side pulley the other.
inline int sense(const ir::Pulley& p, int loopSense) {
  return p.side == ir::Side::Inner ? loopSense : -loopSense;
}

// Where an arm at `angle` puts its pulley's centre.
rt::Point armCentre(const ir::Tensioner& t, double angle);

// The component of the arm's motion along a rig's axis `direction`, per radian.
double alongAxis(const ir::Tensioner& t, double direction);

// Whether two pulleys' discs overlap, by the run's contact guard.
bool discsOverlap(rt::Point a, rt::Point b, const ir::Pulley& p, const ir::Pulley& q);

// The pulley of `m` a straight segment passes through (not `from` or `to`),
// or -1; `distance` is then its centre's distance from the segment.
int pulleyOnSpan(const ir::Model& m, const std::pair<rt::Point, rt::Point>& segment, int from,
                 int to, double& distance);

// The straight part of span s with pulley `moved` (on an arm) at `center`
// and the others at their nominal centres; false without a common tangent.
bool spanSegment(const ir::Model& m, const ir::Span& s, int moved, rt::Point center,
                 std::pair<rt::Point, rt::Point>& segment);

// The pulleys' centres as the model holds them, by pulley index: the
// nominal layout's (an arm's pulley at the arm's nominal angle), or where a
// step of the lowering has moved an arm's pulley (the stops, for a belt's
// length).
std::vector<rt::Point> nominalCentres(const ir::Model& m);

// The common tangents of the route's spans (the k-th leaves route[k]) for a
// loop sense with the pulleys at `centres`; false if one has none.
bool spanTangents(const ir::Model& m, int loopSense, const std::vector<rt::Point>& centres,
                  std::vector<rt::Tangent<double>>& tangents);

// The tangent points of the k-th span (leaving, arriving) for its tangent.
std::pair<rt::Point, rt::Point> spanEnds(const ir::Model& m, int loopSense,
                                         const std::vector<rt::Point>& centres, std::size_t k,
                                         const rt::Tangent<double>& tangent);

// The wrap angle of the pulley at route position k, between its spans' tangents.
double wrapAt(const ir::Model& m, int loopSense, const std::vector<rt::Tangent<double>>& tangents,
              std::size_t k);

// The pitch length of the belt for a loop sense and its spans' tangents: the
// spans, then the wraps.
double beltLength(const ir::Model& m, int loopSense,
                  const std::vector<rt::Tangent<double>>& tangents);

// The take-up of arm t: d(belt length) / d(arm angle), m/rad, with the arm
// at `angle` and the other pulleys at `centres`. Each
// span at the pulley lengthens by its unit vector of travel dotted with the
// centre's motion (arriving) or shortens by it (leaving): geometry.hpp,
// spanStretchPartials.
double takeUp(const ir::Model& m, const ir::Tensioner& t, double angle,
              std::vector<rt::Point> centres);

// An arm's free arm, the stop into the belt (where its spring turns it
// without a belt), and its load stop, the stop out of the belt. Both need
// the stops and the arm's sense into the belt.
double freeArmStop(const ir::Tensioner& t);
double loadStop(const ir::Tensioner& t);

// A belt installed at `tension` F_0 in the nominal layout of pitch length L_0
// and the belt's unstretched length L: F_0 = EA (L_0 - L) / sum l_0, the
// spans carrying the strain, the wraps none (eq. 6); each from the other.
double installationTension(const ir::Model& m, double freeLength);
double freeLength(const ir::Model& m, double tension);

// The arm angles between a tensioner's stops, in steps of at most 0.1 deg,
// both stops included (one turn at most: the position repeats).
std::vector<double> anglesWithinStops(const ir::Tensioner& t);

}  // namespace beltc::layout
