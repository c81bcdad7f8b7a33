// The spans' part of a drive's equations (physics.md §2, eqs 1-6): each
// span's parameters and nominal geometry, its taut or slack mode and the
// guard that switches it, its stretch, stretch rate and tension (between
// fixed centres and where an end moves with an arm), its force as an output,
// its strain energy and the power its damping takes.
#include "compiler/elements/equations.hpp"

namespace beltc::eq {

void SpanEquations::constants() {
  spans_.resize(m_.spans.size());
  for (std::size_t k = 0; k < m_.spans.size(); ++k) spanConstants(k);
}

void SpanEquations::spanConstants(std::size_t k) {
  const ir::Span& s = m_.spans[k];
  const ir::Belt& belt = m_.belt;
  SpanSlots& sp = spans_[k];
  const std::string id = spanId(s);
  sp.moves = spanMoves(s);
  sp.parameters =
      b_.constant("kParameters_" + id,
                  call(Kernel::SpanParametersOf,
                       {num(belt.tension), num(belt.stiffness), num(belt.damping), num(s.length)}),
                  "", "span " + s.name + ": F_0 [N], EA [N], DA [N*s], l_0 [m]", s.location);
  const rt::SpanReference reference = runtimeSpanReference(s);
  if (sp.moves) {
    sp.reference =
        b_.constant("kReference_" + id,
                    call(Kernel::MakeSpanReference,
                         {call(Kernel::SpanLength, {ref(sp.parameters)}), num(reference.direction),
                          call(Kernel::MakePoint, {num(reference.unit.x), num(reference.unit.y)})}),
                    "", "its nominal geometry (an end moves)");
  } else {
    sp.directionX =
        b_.constant("kDirectionX_" + id, reference.unit.x, "", "its unit vector of belt travel");
    sp.directionY = b_.constant("kDirectionY_" + id, reference.unit.y);
  }
}

void SpanEquations::modes() {
  for (std::size_t k = 0; k < m_.spans.size(); ++k)
    spans_[k].mode = b_.slot("mode_" + spanId(span(static_cast<int>(k))), Type::SpanMode,
                             Storage::Mode, "", "taut or slack");
}

void SpanEquations::kinematics() {
  for (std::size_t k = 0; k < m_.spans.size(); ++k) spanKinematics(k);
}

// d(stretch)/d(centre) times the centre's velocity, for an end on an arm.
NodeId SpanEquations::plusCenterVelocity(NodeId sum, SlotId partials, const ir::Pulley& p,
                                         bool leaving) {
  if (p.tensioner < 0) return sum;
  const PulleySlots& s = slots(p);
  const NodeId byCenter =
      call(leaving ? Kernel::PartialsByLeavingCenter : Kernel::PartialsByArrivingCenter,
           {ref(partials)});
  const NodeId perAngle = call(Kernel::PositionPerAngle, {ref(s.armPosition)});
  for (const Kernel axis : {Kernel::PointX, Kernel::PointY}) {
    const NodeId velocity = call(Kernel::Multiply, {call(axis, {perAngle}), ref(s.armRate)});
    sum = call(Kernel::Add, {sum, call(Kernel::Multiply, {call(axis, {byCenter}), velocity})});
  }
  return sum;
}

// Eqs (3) and (6). Between fixed centres eq. (3) reduces to stretch =
// u_arrive - u_leave; where an end moves with an arm, the geometry and its
// derivatives are evaluated (geometry.hpp).
void SpanEquations::spanKinematics(std::size_t k) {
  const ir::Span& s = m_.spans[k];
  SpanSlots& sp = spans_[k];
  const ir::Pulley& from = pulley(s.from);
  const ir::Pulley& to = pulley(s.to);
  const std::string id = spanId(s);
  const std::string what = s.name + ": stretch (eq. 3), its rate and the tension (eq. 6)";
  if (!sp.moves) {
    sp.stretch = b_.kinematic("stretch_" + id,
                              call(Kernel::Subtract, {ref(slots(to).u), ref(slots(from).u)}), "m",
                              what, s.location);
    sp.stretchRate =
        b_.kinematic("stretchRate_" + id,
                     call(Kernel::Subtract, {ref(slots(to).du), ref(slots(from).du)}), "m/s");
  } else {
    sp.partials = b_.kinematic(
        "partials_" + id,
        call(Kernel::SpanStretchPartials,
             {center(from), center(to), ref(slots(from).signedRadius), ref(slots(to).signedRadius),
              ref(sp.reference), ref(slots(from).u), ref(slots(to).u)}),
        "", what + "; an end moves with an arm", s.location);
    sp.stretch =
        b_.kinematic("stretch_" + id, call(Kernel::PartialsStretch, {ref(sp.partials)}), "m");
    NodeId rate =
        call(Kernel::Add,
             {call(Kernel::Multiply,
                   {call(Kernel::PartialsByLeaving, {ref(sp.partials)}), ref(slots(from).du)}),
              call(Kernel::Multiply,
                   {call(Kernel::PartialsByArriving, {ref(sp.partials)}), ref(slots(to).du)})});
    rate = plusCenterVelocity(rate, sp.partials, from, true);
    rate = plusCenterVelocity(rate, sp.partials, to, false);
    sp.stretchRate = b_.kinematic("stretchRate_" + id, rate, "m/s");
  }
  sp.tension = b_.kinematic(
      "tension_" + id,
      call(Kernel::SpanTension, {ref(sp.parameters), ref(sp.stretch), ref(sp.stretchRate)}), "N");
}

void SpanEquations::guards() {
  // Eq. (6): each span goes slack when its tension falls through zero and
  // becomes taut again when it rises through zero.
  for (std::size_t k = 0; k < m_.spans.size(); ++k) {
    const ir::Span& s = m_.spans[k];
    const SpanSlots& sp = spans_[k];
    Guard& g =
        guard("kGuard_" + spanId(s), call(Kernel::SpanGuard, {ref(sp.mode), ref(sp.tension)}),
              call(Kernel::SpanGuardName, {b_.text(s.name), ref(sp.mode)}), s.location);
    b_.set(g.onSwitch, sp.mode, call(Kernel::OtherSpanMode, {ref(sp.mode)}));
  }
}

void SpanEquations::reset(Block& r) {
  for (const SpanSlots& sp : spans_)
    b_.set(r, sp.mode, call(Kernel::SpanModeOf, {ref(sp.tension)}));
}

void SpanEquations::outputs() {
  for (std::size_t k = 0; k < m_.spans.size(); ++k)
    output(m_.spans[k].name + ".force", "N", 1.0, rt::Statistic::MinMeanMax, force(k),
           "the span " + m_.spans[k].name + " is slack throughout the recording");
}

void SpanEquations::energy(Block& e, SlotId sum) {
  for (const SpanSlots& sp : spans_)
    b_.accumulate(e, sum, call(Kernel::SpanStrainEnergy, {ref(sp.parameters), ref(sp.stretch)}));
  // The arms' share of the centrifugal tension (tensioner_equations.cpp): its
  // potential, zero where no centre moves (the stretches' sum is then 0).
  if (m_.tensioners.empty()) return;
  for (const SpanSlots& sp : spans_)
    b_.accumulate(e, sum, call(Kernel::CentrifugalEnergy, {ref(c_.centrifugal), ref(sp.stretch)}));
}

void SpanEquations::dissipation(Block& d, SlotId sum) {
  for (const SpanSlots& sp : spans_)
    b_.accumulate(d, sum,
                  call(Kernel::SpanDissipation,
                       {ref(sp.parameters), ref(sp.mode), ref(sp.stretch), ref(sp.stretchRate)}));
}

}  // namespace beltc::eq
