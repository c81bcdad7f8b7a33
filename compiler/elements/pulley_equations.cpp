// The pulleys' part of a drive's equations (physics.md §1-2): each pulley's
// radius, centre, inertia and load torque, its rotation as state (a free
// pulley) or from the crank (the driven one), its nominal speed, the belt
// displacement at it, its equation of motion under the spans' forces and
// its load, its speed and hub load as outputs, and its kinetic energy.
#include <algorithm>
#include <cmath>

#include "compiler/elements/equations.hpp"

namespace beltc::eq {

bool PulleyEquations::loadsAtMean() const {
  return std::any_of(m_.pulleys.begin(), m_.pulleys.end(),
                     [](const ir::Pulley& p) { return atMean(p.load); });
}

void PulleyEquations::coordinateSources() {
  for (const ir::Pulley& p : m_.pulleys)
    if (p.coordinate >= 0) coordinateSource(p.coordinate, p.location);
}

void PulleyEquations::constants(std::vector<bool> clearanceFrom) {
  clearanceFrom_ = std::move(clearanceFrom);
  pulleys_.resize(m_.pulleys.size());
  for (const ir::Pulley& p : m_.pulleys) pulleyConstants(p);
}

bool PulleyEquations::nextToAMovingSpan(const ir::Pulley& p) const {
  const int i = static_cast<int>(index(p));
  for (const ir::Span& s : m_.spans)
    if ((s.from == i || s.to == i) && spanMoves(s)) return true;
  return clearanceFrom_[index(p)];
}

void PulleyEquations::pulleyConstants(const ir::Pulley& p) {
  PulleySlots& s = slots(p);
  std::string what = "pulley " + p.name + ": " + (p.side == ir::Side::Inner ? "inner" : "back") +
                     " side, turns " + (p.rotationSense > 0 ? "counter-clockwise" : "clockwise");
  if (p.prescribed) what += ", driven";
  if (p.tensioner >= 0)
    what += ", on the arm of " + m_.tensioners[static_cast<std::size_t>(p.tensioner)].name;
  if (!p.lockedArm.empty()) what += ", held by the locked arm of " + p.lockedArm;
  s.radius = b_.constant("kRadius_" + p.name, p.radius, "m", what, p.location);
  // Where a span moves, eqs (1)-(3) need the signed radius and the fixed
  // centre; so do the clearance guards, at the pulley a guarded span leaves.
  if (nextToAMovingSpan(p))
    s.signedRadius = b_.constant("kSignedRadius_" + p.name, p.rotationSense * p.radius, "m",
                                 "sense of rotation times radius");
  // Fixed centres enter where arms move: the moving spans and the check for
  // pulleys an arm would run into.
  if (p.tensioner < 0 && !m_.tensioners.empty())
    s.center = b_.constant("kCenter_" + p.name,
                           call(Kernel::MakePoint, {num(p.center.x), num(p.center.y)}), "m");
  if (p.prescribed) return;
  s.inertia = b_.constant("kInertia_" + p.name, p.inertia, "kg*m^2");
  loadConstants(p.name, p.load, s);
}

void PulleyEquations::states() {
  const int q = m_.coordinateCount;
  for (const ir::Pulley& p : m_.pulleys) {
    if (p.coordinate < 0) continue;
    slots(p).angle = b_.state("kAngle_" + p.name, p.coordinate, "rad",
                              p.name + " rotation deviation", p.location);
    slots(p).rate = b_.state("kRate_" + p.name, q + p.coordinate, "rad/s",
                             p.name + " rotation rate", p.location);
  }
}

void PulleyEquations::operatingPoint(Block& op) {
  for (const ir::Pulley& p : m_.pulleys) {
    PulleySlots& s = slots(p);
    s.nominalSpeed = b_.slot("nominalSpeed_" + p.name, Type::Real, Storage::Parameter, "rad/s",
                             "nominal speed of " + p.name);
    b_.set(op, s.nominalSpeed, call(Kernel::Divide, {ref(c_.beltSpeed), ref(s.radius)}));
    loadAtOperatingPoint(op, p.name, p.load, s);
  }
}

void PulleyEquations::kinematics() {
  for (const ir::Pulley& p : m_.pulleys) {
    PulleySlots& s = slots(p);
    const NodeId angle = p.prescribed ? call(Kernel::CrankAngle, {ref(c_.crank)}) : ref(s.angle);
    const NodeId rate = p.prescribed ? call(Kernel::CrankRate, {ref(c_.crank)}) : ref(s.rate);
    if (s.slip < 0)
      s.u = b_.kinematic("u_" + p.name, call(Kernel::Multiply, {ref(s.radius), angle}), "m",
                         "belt displacement at " + p.name + ": u = r * rotation deviation");
    else
      s.u = b_.kinematic(
          "u_" + p.name,
          call(Kernel::Add, {call(Kernel::Multiply, {ref(s.radius), angle}), ref(s.slip)}), "m",
          "belt displacement at " + p.name + ": u = r * rotation deviation + the belt's slip");
    s.du = b_.kinematic("du_" + p.name, call(Kernel::Multiply, {ref(s.radius), rate}), "m/s");
  }
}

void PulleyEquations::rhs(Block& r) {
  for (const ir::Pulley& p : m_.pulleys) {
    if (p.prescribed) continue;
    const PulleySlots& s = slots(p);
    b_.derivative(r, s.angle, ref(s.rate),
                  p.name + ": J dw/dt = Q - M_load, Q = r (F_leave - F_arrive)" +
                      (s.couplings.empty() ? "" : " + the couplings' torques"),
                  p.location);
    const NodeId load = loadNow(p.load, s);
    b_.derivative(r, s.rate,
                  call(Kernel::CoordinateAcceleration,
                       {ref(s.inertia), withCouplings(beltTorque(p), s), load}));
  }
}

void PulleyEquations::outputSpeeds() {
  for (const ir::Pulley& p : m_.pulleys) {
    const NodeId rate =
        p.prescribed ? call(Kernel::CrankRate, {ref(c_.crank)}) : ref(slots(p).rate);
    output(p.name + ".speed", "rpm", kRpm, rt::Statistic::Irregularity,
           call(Kernel::Add, {ref(slots(p).nominalSpeed), rate}));
  }
}

void PulleyEquations::outputHubLoads(SlotId centrifugal) {
  for (const ir::Pulley& p : m_.pulleys) {
    const std::size_t in = spanIndexOf(p, true), out = spanIndexOf(p, false);
    const auto [inX, inY] = spanDirection(in);
    const auto [outX, outY] = spanDirection(out);
    output(p.name + ".hub_load", "N", 1.0, rt::Statistic::MinMax,
           call(Kernel::HubLoad, {force(in), inX, inY, force(out), outX, outY, ref(centrifugal)}),
           "the hub of " + p.name + " is unloaded throughout the recording");
    // Counter-clockwise from +x, near its nominal direction: that of equal
    // span forces, e_leave - e_arrive.
    const double arriving = m_.spans[in].direction, leaving = m_.spans[out].direction;
    const SlotId nominal =
        b_.constant("kHubDirection_" + p.name,
                    rt::hubLoadDirection(1, std::cos(arriving), std::sin(arriving), 1,
                                         std::cos(leaving), std::sin(leaving), 0, 0),
                    "rad", "the direction of " + p.name + "'s hub load in the nominal layout");
    output(p.name + ".hub_load_direction", "deg", kDegrees, rt::Statistic::MinMeanMax,
           call(Kernel::HubLoadDirection,
                {force(in), inX, inY, force(out), outX, outY, ref(centrifugal), ref(nominal)}));
    // Eq. (13): the capstan limit e^(mu beta) over the tension ratio the
    // pulley needs, at its current wrap; with the belt's friction
    // coefficient (on a back-side pulley, its back's).
    // (Its own coefficient, or the belt's for its side: slip::resolved.) A
    // pulley that can slip says so when it does (slip_equations.cpp); one
    // that cannot would slip where its margin falls below 1.
    if (p.slipFriction > 0)
      output(p.name + ".slip_margin", "1", 1.0, rt::Statistic::MinMax,
             call(Kernel::SlipMargin,
                  {force(in), force(out), ref(centrifugal), num(p.slipFriction),
                   call(Kernel::CurrentWrap, {inX, inY, outX, outY,
                                              b_.number(p.rotationSense, Type::Integer),
                                              num(p.wrapAngle)})}),
             {},
             p.slipState >= 0
                 ? std::string()
                 : "pulley " + p.name +
                       " would slip: its slip margin falls below 1 (to {least}; the run takes the "
                       "belt as holding: the pulley has no `slip = capstan`)");
  }
}

void PulleyEquations::energy(Block& e, SlotId sum) {
  for (const ir::Pulley& p : m_.pulleys)
    if (!p.prescribed) b_.accumulate(e, sum, kinetic(slots(p).inertia, ref(slots(p).rate)));
}

}  // namespace beltc::eq
