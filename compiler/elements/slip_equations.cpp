// Belt slip's part of a drive's equations (physics.md §6, eq. 13): per
// slip-capable pulley the belt's slip s on it (a first-order state, in the
// belt displacement u = r * rotation + s), its stuck or sliding mode, the
// slip rate that keeps eq. (13) at equality while it slides (rt::slipRate,
// over the route, so that neighbours sliding together are solved
// together), the spans' stretch rates and tensions with it, the guards of
// sticking and sliding and the one that ends a run where the belt lifts off,
// the outputs and the power the sliding takes. docs/model.md, "Belt slip".
#include <cmath>
#include <stdexcept>

#include "compiler/elements/equations.hpp"

namespace beltc::eq {

bool SlipEquations::any() const {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p)) return true;
  return false;
}

void SlipEquations::constants() {
  slips_.resize(m_.pulleys.size());
  for (const ir::Pulley& p : m_.pulleys) {
    if (!slips(p)) continue;
    // Eq. (13) needs a span on each side: a closed route gives every pulley
    // on it both (the checker refuses a pulley off the route, E504).
    if (p.routePosition < 0) throw std::logic_error("a slipping pulley off the route");
    SlipSlots& s = of(p);
    s.friction =
        b_.constant("kSlipFriction_" + p.name, p.slipFriction, "",
                    "pulley " + p.name + " slips by the capstan law (eq. 13) at mu", p.location);
    // Between fixed centres the wrap is the nominal one: e^(mu beta) once.
    const ir::Span& in = span(static_cast<int>(spanIndexOf(p, true)));
    const ir::Span& out = span(static_cast<int>(spanIndexOf(p, false)));
    if (!spanMoves(in) && !spanMoves(out))
      s.capstan = b_.constant("kCapstan_" + p.name, std::exp(p.slipFriction * p.wrapAngle), "",
                              "its capstan limit e^(mu beta) at its wrap");
  }
}

void SlipEquations::states() {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p))
      slots(p).slip =
          b_.state("kSlip_" + p.name, p.slipState, "m",
                   "the belt's slip on " + p.name + ", ahead of its surface", p.location);
}

void SlipEquations::modes() {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p))
      of(p).mode = b_.slot("slipMode_" + p.name, Type::SlipMode, Storage::Mode, "",
                           "the belt on " + p.name + ": stuck, or sliding ahead or behind");
}

// The capstan limit e^(mu beta): a constant between fixed centres, else at
// the current wrap where an arm moves a span (evaluated where it is used:
// by the guards, and in the route only while the pulley slides, so that the
// right-hand side of a stuck drive does not pay for the wrap's atan2).
NodeId SlipEquations::capstan(const ir::Pulley& p) {
  if (of(p).capstan >= 0) return ref(of(p).capstan);
  const auto [inX, inY] = spanDirection(spanIndexOf(p, true));
  const auto [outX, outY] = spanDirection(spanIndexOf(p, false));
  return call(
      Kernel::CapstanLimit,
      {ref(of(p).friction),
       call(Kernel::CurrentWrap,
            {inX, inY, outX, outY, b_.number(p.rotationSense, Type::Integer), num(p.wrapAngle)})});
}

void SlipEquations::withRates(bool (*which)(const ir::Pulley&), SlotId SlipSlots::*rate,
                              const std::string& prefix, const std::string& what) {
  for (std::size_t k = 0; k < m_.spans.size(); ++k) {
    const ir::Span& s = m_.spans[k];
    const bool from = which(pulley(s.from)), to = which(pulley(s.to));
    if (!from && !to) continue;
    SpanSlots& sp = spans_[k];
    NodeId stretchRate = ref(sp.stretchRate);
    if (to) stretchRate = call(Kernel::Add, {stretchRate, ref(of(pulley(s.to)).*rate)});
    if (from) stretchRate = call(Kernel::Subtract, {stretchRate, ref(of(pulley(s.from)).*rate)});
    const std::string id = spanId(s);
    sp.stretchRate = b_.kinematic(prefix + "StretchRate_" + id, stretchRate, "m/s",
                                  s.name + ": its stretch rate and tension " + what);
    sp.tension = b_.kinematic(
        prefix + "Tension_" + id,
        call(Kernel::SpanTension, {ref(sp.parameters), ref(sp.stretch), ref(sp.stretchRate)}), "N");
  }
}

void SlipEquations::kinematics() {
  if (!any()) return;
  // Creep where the belt sticks: by the strain of the arriving span.
  for (const ir::Pulley& p : m_.pulleys) {
    if (!creeps(p)) continue;
    const std::size_t in = spanIndexOf(p, true);
    SlipSlots& s = of(p);
    s.creep = b_.kinematic(
        "creep_" + p.name,
        b_.select(
            isStatic(), num(0.0),
            call(Kernel::CreepRate, {ref(spans_[in].parameters), ref(spans_[in].stretch),
                                     call(Kernel::Add, {ref(c_.beltSpeed), ref(slots(p).du)})})),
        "m/s", "the belt's creep on " + p.name + " by its arriving span's strain");
    s.creeping = b_.kinematic("creeping_" + p.name,
                              b_.select(call(Kernel::Slips, {ref(s.mode)}), num(0.0), ref(s.creep)),
                              "m/s", "its creep while the belt sticks, 0 while it slides");
  }
  withRates(&SlipEquations::creeps, &SlipSlots::creeping, "creeping", "with the creep");
  // The route as rt::slipRate takes it: each pulley, and the span that
  // leaves it, with its tension before the sliding rates.
  std::vector<NodeId> links;
  for (std::size_t k = 0; k < m_.spans.size(); ++k) {
    const ir::Pulley& p = pulley(m_.route[k]);
    const SpanSlots& sp = spans_[k];
    links.push_back(call(
        Kernel::MakeSlipLink,
        {slips(p) ? ref(of(p).mode) : b_.number(0, Type::SlipMode),
         !slips(p) ? num(1.0)
         : of(p).capstan >= 0
             ? ref(of(p).capstan)
             : b_.select(call(Kernel::Slips, {ref(of(p).mode)}), capstan(p), num(1.0)),
         ref(sp.tension), ref(sp.mode), call(Kernel::SpanDampingPerLength, {ref(sp.parameters)})}));
  }
  ring_ = b_.kinematic("slipRing", b_.list(Type::SlipLinkList, std::move(links)), "",
                       "the route for the slip rates: each pulley's slip mode and capstan "
                       "limit, the span leaving it (eq. 13)");
  for (const ir::Pulley& p : m_.pulleys) {
    if (!slips(p)) continue;
    SlipSlots& s = of(p);
    s.slide = b_.kinematic(
        "slipRate_" + p.name,
        b_.select(
            isStatic(), num(0.0),
            call(Kernel::SlipRate, {ref(ring_), ref(c_.centrifugal), integer(p.routePosition)})),
        "m/s", "ds/dt on " + p.name + ": 0 stuck, sliding what keeps eq. (13) at equality");
    s.rate = creeps(p) ? b_.kinematic("slipAndCreepRate_" + p.name,
                                      call(Kernel::Add, {ref(s.creeping), ref(s.slide)}), "m/s",
                                      "ds/dt in all: its creep or its sliding")
                       : s.slide;
  }
  // The spans next to a slip-capable pulley: eq. (3)'s u_b - u_a with the
  // sliding rates, and eq. (6) with that.
  withRates(&SlipEquations::slips, &SlipSlots::slide, "slipping", "with the slip rates");
}

void SlipEquations::rhs(Block& r) {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p))
      b_.derivative(r, slots(p).slip, ref(of(p).rate),
                    p.name + ": ds/dt, the belt's slip rate (eq. 13)", p.location);
}

void SlipEquations::guards() {
  for (const ir::Pulley& p : m_.pulleys) {
    if (!slips(p)) continue;
    const SlipSlots& s = of(p);
    const NodeId in = force(spanIndexOf(p, true)), out = force(spanIndexOf(p, false));
    // Eq. (13): stuck, the lesser margin of the two ways; sliding, the slip
    // rate. (One guard: the wrap's atan2 once per evaluation.)
    Guard& slip = guard(
        "kGuard_" + p.name + "_Slip",
        call(Kernel::SlipGuard,
             {ref(s.mode), in, out, ref(c_.centrifugal), capstan(p),
              s.creep < 0 ? ref(s.slide) : call(Kernel::Subtract, {ref(s.slide), ref(s.creep)})}),
        call(Kernel::SlipGuardName, {b_.text(p.name), ref(s.mode)}), p.location);
    b_.compute(slip.onSwitch);
    b_.set(
        slip.onSwitch, s.mode,
        call(Kernel::SlipModeAfterSwitch, {ref(s.mode), in, out, ref(c_.centrifugal), capstan(p)}));
    Guard& g = guard("kGuard_" + p.name + "_LiftsOff",
                     call(Kernel::SlipHaltGuard,
                          {ref(ring_), ref(c_.centrifugal), integer(p.routePosition), in, out}),
                     call(Kernel::SlipHaltGuardName, {b_.text(p.name)}), p.location);
    g.halts = true;
    b_.compute(g.onSwitch);
    b_.set(g.onSwitch, p_.halt,
           located(p.location, call(Kernel::SlipHaltMessage,
                                    {ref(ring_), integer(p.routePosition), b_.text(p.name),
                                     ref(p_.time), in, out, ref(c_.centrifugal)})));
  }
}

void SlipEquations::reset(Block& r) {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p)) b_.set(r, of(p).mode, b_.number(0, Type::SlipMode));
}

void SlipEquations::outputs() {
  for (const ir::Pulley& p : m_.pulleys) {
    if (!slips(p)) continue;
    const SlipSlots& s = of(p);
    const std::size_t in = spanIndexOf(p, true), out = spanIndexOf(p, false);
    output(p.name + ".slip", "%", 100.0, rt::Statistic::MinMeanMax,
           call(Kernel::Divide, {ref(s.rate), ref(c_.beltSpeed)}));
    output(p.name + ".slip_distance", "mm", 1e3, rt::Statistic::MinMax, ref(slots(p).slip));
    output(p.name + ".slipping", "1", 1.0, rt::Statistic::Fraction,
           call(Kernel::SlippingFraction, {ref(s.mode)}), {}, {},
           "pulley " + p.name + " slips {fraction} of the time");
    // Sliding, the friction force times the slip speed; creeping, what the
    // creep arc takes (rt::creepDissipation).
    const NodeId sliding = call(Kernel::SlipDissipation, {force(in), force(out), ref(s.rate)});
    output(p.name + ".slip_power", "W", 1.0, rt::Statistic::MinMeanMax,
           !creeps(p)
               ? sliding
               : b_.select(call(Kernel::Slips, {ref(s.mode)}), sliding,
                           call(Kernel::CreepDissipation,
                                {ref(spans_[in].parameters), force(in), force(out),
                                 call(Kernel::Add, {ref(c_.beltSpeed), ref(slots(p).du)})})));
  }
}

void SlipEquations::dissipation(Block& d, SlotId sum) {
  for (const ir::Pulley& p : m_.pulleys)
    if (slips(p))
      b_.accumulate(d, sum,
                    call(Kernel::SlipDissipation, {force(spanIndexOf(p, true)),
                                                   force(spanIndexOf(p, false)), ref(of(p).rate)}));
}

}  // namespace beltc::eq
