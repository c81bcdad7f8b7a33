// Gross slip between belt and pulley by the capstan law (physics.md §6,
// paper eq. 13): each slip-capable pulley's mode, the belt's slip rate while
// it slides, the guards that switch between sticking and sliding, and what
// a run reports of it. docs/model.md, "Belt slip", derives the slip rate.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/scalar.hpp"
#include "beltc/runtime/span.hpp"

namespace beltc::rt {

// Stuck: the belt moves with the pulley's surface, ds/dt = 0. Forward: the
// belt runs ahead of the surface (ds/dt > 0), its leaving span the tight
// one: a driven pulley that slips. Back: it lags (ds/dt < 0), its arriving
// span tight: a driving pulley (the crank) that slips.
enum class SlipMode : unsigned char { Stuck, Forward, Back };

// One pulley of the route and the span that leaves it, in route order: the
// pulley's mode (Stuck for a pulley that cannot slip) and capstan limit
// e^{mu beta} at its current wrap, and the span's tension without the slip
// rates (eq. 6 with ds/dt = 0), its mode and its DA / l_0. The arriving span
// of entry j is entry j - 1's (cyclically). (T: the state's scalar type,
// geometry.hpp.)
template <class T>
struct BasicSlipLink {
  SlipMode mode;
  T capstan;
  T tension;
  SpanMode span;
  double dampingPerLength;
};
using SlipLink = BasicSlipLink<double>;

namespace detail {
inline std::size_t before(std::size_t j, std::size_t n) {
  return j == 0 ? n - 1 : j - 1;
}
inline std::size_t after(std::size_t j, std::size_t n) {
  return j + 1 == n ? 0 : j + 1;
}
template <class T>
bool slides(const BasicSlipLink<T>& l) {
  return l.mode != SlipMode::Stuck;
}
}  // namespace detail

// The slip rate ds/dt of pulley j (physics.md §6). A chain of neighbouring
// sliding pulleys a..b lies between two stuck ones; its spans a-1..b each
// carry F_k = F0_k + D_k (ds_{k+1}/dt - ds_k/dt) (eq. 6, the stuck ends'
// ds/dt = 0), and at each sliding pulley eq. (13) holds with equality,
// G_out = R G_in with G = F - m'v^2 and R = e^{mu beta} (Forward) or its
// inverse (Back). So G_k = P_k G_0 with P_k the product of R up to span k,
// and the spans' stretch rates add up to zero along the chain:
// sum (F_k - F0_k) / D_k = 0 gives G_0 = sum (F0_k - m'v^2) / D_k /
// sum P_k / D_k exactly, from which ds/dt follows span by span. 0 for a
// stuck pulley, and where the chain has a slack span or no stuck end
// (slipHaltGuard ends the run there).
template <StateScalar T>
T slipRate(std::span<const BasicSlipLink<T>> ring,
           const std::type_identity_t<T>& centrifugalTension, int pulley) {
  const std::size_t n = ring.size(), j = static_cast<std::size_t>(pulley);
  if (!detail::slides(ring[j])) return T(0.0);
  std::size_t first = j, steps = 0;
  while (detail::slides(ring[detail::before(first, n)])) {
    first = detail::before(first, n);
    if (++steps == n) return T(0.0);  // every pulley slides: no stuck end
  }
  // The chain's spans: the one arriving at `first` (P = 1), then each
  // sliding pulley's leaving span, P times that pulley's R.
  const std::size_t start = detail::before(first, n);
  const auto ratioAfter = [&](const T& ratio, std::size_t k) {
    if (k == start) return ratio;
    return ring[k].mode == SlipMode::Forward ? T(ratio * ring[k].capstan)
                                             : T(ratio / ring[k].capstan);
  };
  T ratio(1.0), sumTension(0.0), sumRatio(0.0);
  for (std::size_t k = start;; k = detail::after(k, n)) {
    const BasicSlipLink<T>& span = ring[k];
    if (span.span != SpanMode::Taut || !(span.dampingPerLength > 0)) return T(0.0);
    ratio = ratioAfter(ratio, k);
    sumTension = sumTension + (span.tension - centrifugalTension) / span.dampingPerLength;
    sumRatio = sumRatio + ratio / span.dampingPerLength;
    if (!detail::slides(ring[detail::after(k, n)])) break;
  }
  const T g0 = sumTension / sumRatio;
  // Span by span from the chain's start: ds_{k+1} = ds_k + (F_k - F0_k) / D_k.
  T rate(0.0);
  ratio = T(1.0);
  for (std::size_t k = start;; k = detail::after(k, n)) {
    ratio = ratioAfter(ratio, k);
    rate = rate + (centrifugalTension + ratio * g0 - ring[k].tension) / ring[k].dampingPerLength;
    if (detail::after(k, n) == j) return rate;
  }
}

// Creep (docs/model.md, "Creep"): where the belt sticks it still creeps
// by its strain. Adhering where it arrives, the belt's flow is the pulley's
// surface speed over 1 + eps_in, eps = F / EA the strain of the arriving
// span's elastic part (clamped at 0: a slack span is unstretched), so the
// belt runs at (v + r dtheta/dt)(1 + eps_0)/(1 + eps_in) in the model's
// measure of belt at the installation strain eps_0 = F_0 / EA, and ds/dt =
// -(v + r dtheta/dt)(F_in - F_0) / (EA + F_in).
template <StateScalar T>
T creepRate(const SpanParameters& arriving, const T& stretch,
            const std::type_identity_t<T>& surfaceSpeed) {
  const T elastic = arriving.tension + arriving.stiffnessPerLength * stretch;
  const T force = elastic > 0 ? elastic : T(0.0);
  return -surfaceSpeed * (force - arriving.tension) / (arriving.stiffness + force);
}

// The power a creeping pulley's friction takes: over the creep arc the
// belt's speed relative to the surface rises from 0 to q (eps_out - eps_in)
// as its force goes from F_in to F_out, q = (v + r dtheta/dt) / (1 + eps_in)
// its flow, so the friction takes q (F_out - F_in)^2 / (2 EA) >= 0. Summed
// over the route in steady state, with every pulley creeping, that is the
// creep's (F_out - F_in) ds/dt summed exactly (docs/model.md), which the
// model dissipates, but shared among the pulleys as the creep arcs take it.
inline double creepDissipation(const SpanParameters& arriving, double forceArriving,
                               double forceLeaving, double surfaceSpeed) {
  const double flow = surfaceSpeed * arriving.stiffness / (arriving.stiffness + forceArriving);
  const double difference = forceLeaving - forceArriving;
  return flow * difference * difference / (2 * arriving.stiffness);
}

// The guard of pulley j (>= 0 while its mode holds). Stuck: the lesser
// margin of eq. (13), with its leaving span tight, (F_in - m'v^2)
// e^{mu beta} - (F_out - m'v^2), or with its arriving span tight; sliding
// forward: ds/dt (it comes to rest where that reaches 0); back: -ds/dt.
namespace detail {
constexpr double slipMargins(double forceArriving, double forceLeaving, double centrifugalTension,
                             double capstan, bool leavingTight) {
  const double in = forceArriving - centrifugalTension, out = forceLeaving - centrifugalTension;
  return leavingTight ? in * capstan - out : out * capstan - in;
}
}  // namespace detail
constexpr double slipGuard(SlipMode mode, double forceArriving, double forceLeaving,
                           double centrifugalTension, double capstan, double rate) {
  if (mode == SlipMode::Forward) return rate;
  if (mode == SlipMode::Back) return -rate;
  const double ahead =
      detail::slipMargins(forceArriving, forceLeaving, centrifugalTension, capstan, true);
  const double behind =
      detail::slipMargins(forceArriving, forceLeaving, centrifugalTension, capstan, false);
  return ahead < behind ? ahead : behind;
}

inline std::string slipGuardName(std::string_view pulley, SlipMode mode) {
  return "pulley " + std::string(pulley) +
         (mode == SlipMode::Stuck ? " slipping" : " sticking again");
}

// Stuck, it slides the way its lesser margin says (the one that crossed
// zero); sliding, its slip rate came to zero, where eq. (13) holds with
// equality and the belt sticks (the stuck margin rises from 0 as the slip
// rate falls through it: docs/model.md).
constexpr SlipMode slipModeAfterSwitch(SlipMode mode, double forceArriving, double forceLeaving,
                                       double centrifugalTension, double capstan) {
  if (mode != SlipMode::Stuck) return SlipMode::Stuck;
  return detail::slipMargins(forceArriving, forceLeaving, centrifugalTension, capstan, true) <
                 detail::slipMargins(forceArriving, forceLeaving, centrifugalTension, capstan,
                                     false)
             ? SlipMode::Forward
             : SlipMode::Back;
}

constexpr bool slips(SlipMode mode) {
  return mode != SlipMode::Stuck;
}

// Why a sliding pulley j is beyond the model, if it is: a span next to it
// slack, or its chain of sliding pulleys reaching round the whole belt (no
// stuck pulley: the belt's position is undetermined, as the model has no
// belt inertia); LiftOff where only its slack side's force can tell.
namespace detail {
enum class Halt { None, SlackSpan, EverySliding, LiftOff };
template <class T>
Halt haltCause(std::span<const BasicSlipLink<T>> ring, std::size_t j) {
  if (!slides(ring[j])) return Halt::None;
  if (ring[before(j, ring.size())].span != SpanMode::Taut || ring[j].span != SpanMode::Taut)
    return Halt::SlackSpan;
  for (const BasicSlipLink<T>& l : ring)
    if (!slides(l)) return Halt::LiftOff;
  return Halt::EverySliding;
}
}  // namespace detail

// The guard that ends a run where the model no longer holds (haltCause), or
// where a sliding pulley's slack side carries no more than m'v^2: the belt
// lifts off and eq. (13) passes no force.
template <class T>
double slipHaltGuard(std::span<const BasicSlipLink<T>> ring, double centrifugalTension, int pulley,
                     double forceArriving, double forceLeaving) {
  const std::size_t j = static_cast<std::size_t>(pulley);
  switch (detail::haltCause(ring, j)) {
    case detail::Halt::None:
      return 1.0;
    case detail::Halt::LiftOff:
      return (ring[j].mode == SlipMode::Forward ? forceArriving : forceLeaving) -
             centrifugalTension;
    default:
      return -1.0;
  }
}

inline std::string slipHaltGuardName(std::string_view pulley) {
  return "the belt lifting off pulley " + std::string(pulley) + " as it slips";
}

// Why the run ends where pulley j's halt guard fired.
template <class T>
std::string slipHaltMessage(std::span<const BasicSlipLink<T>> ring, int pulley,
                            std::string_view name, double t, double forceArriving,
                            double forceLeaving, double centrifugalTension) {
  const std::size_t j = static_cast<std::size_t>(pulley);
  std::string why;
  switch (detail::haltCause(ring, j)) {
    case detail::Halt::SlackSpan:
      why = "a span next to it slack: the capstan law passes no force there";
      break;
    case detail::Halt::EverySliding:
      why =
          "every pulley of the route slipping at once: with no belt inertia in the model the "
          "belt's motion is undetermined";
      break;
    default:
      why = "its slack side at " +
            formatShort(ring[j].mode == SlipMode::Forward ? forceArriving : forceLeaving, 4) +
            " N, no more than the belt's centrifugal tension m'v^2 = " +
            formatShort(centrifugalTension, 4) +
            " N: the belt lifts off and the capstan law passes no force there";
  }
  return "at t = " + formatShort(t, 6) + " s pulley " + std::string(name) + " slips with " + why +
         "; beltc does not model the belt past this";
}

// What a run reports: 1 while the pulley slides (the `slipping` output);
// the power the sliding takes, (F_out - F_in) ds/dt, the friction force on
// the wrapped belt times the slip speed (>= 0).
constexpr double slippingIndicator(SlipMode mode) {
  return slips(mode) ? 1.0 : 0.0;
}
constexpr double slipDissipation(double forceArriving, double forceLeaving, double rate) {
  return rate == 0 ? 0.0 : (forceLeaving - forceArriving) * rate;
}

}  // namespace beltc::rt
