// The equations of a drive (equations.hpp): the driver, which builds the
// model functions' blocks in order and calls the elements' parts
// (compiler/elements/*_equations.cpp: pulleys, spans, excitation,
// tensioners) each in its place; its own are the belt's (mass per length,
// belt speed, the centrifugal part of the hub loads), the crank angle and
// the source table.
#include "beltc/runtime/format.hpp"
#include "compiler/drive_parts.hpp"
#include "compiler/elements/equations.hpp"

namespace beltc::eq {

std::string spanId(const ir::Span& s) {
  const std::size_t arrow = s.name.find("->");
  return s.name.substr(0, arrow) + "__" + s.name.substr(arrow + 2);
}

std::size_t DrivePart::spanIndexOf(const ir::Pulley& p, bool arriving) const {
  const int i = static_cast<int>(index(p));
  for (std::size_t k = 0; k < m_.spans.size(); ++k)
    if ((arriving ? m_.spans[k].to : m_.spans[k].from) == i) return k;
  return 0;
}

NodeId DrivePart::force(std::size_t span) {
  return call(Kernel::SpanForce, {ref(spans_[span].mode), ref(spans_[span].tension)});
}

NodeId DrivePart::center(const ir::Pulley& p) {
  if (p.tensioner < 0) return ref(slots(p).center);
  return call(Kernel::PositionCenter, {ref(slots(p).armPosition)});
}

void DrivePart::loadConstants(const std::string& name, const ir::LoadTorque& l, BodySlots& s) {
  if (l.kind == ir::LoadTorque::Kind::Power) {
    s.power = b_.constant("kLoadPower_" + name, l.constant, "W", "the power its load takes");
    return;
  }
  if (l.kind == ir::LoadTorque::Kind::OverEngineSpeed ||
      l.kind == ir::LoadTorque::Kind::PowerOverEngineSpeed) {
    const bool power = l.kind == ir::LoadTorque::Kind::PowerOverEngineSpeed;
    s.overEngineSpeed = {
        b_.constant("kLoadKeys_" + name, realList(l.table.keys), "rad/s", "over engine speed"),
        b_.constant("kLoadValues_" + name, realList(l.table.values), power ? "W" : "N*m",
                    power ? "the power its load takes" : "its load torque")};
    return;
  }
  const bool table = l.kind == ir::LoadTorque::Kind::OverTime ||
                     l.kind == ir::LoadTorque::Kind::OverAngle ||
                     l.kind == ir::LoadTorque::Kind::OverSpeed;
  const int kind = static_cast<int>(l.kind);  // ir and rt list the kinds alike
  NodeId keys, values;
  if (table) {
    keys = ref(b_.constant("kLoadKeys_" + name, realList(l.table.keys),
                           l.kind == ir::LoadTorque::Kind::OverTime    ? "s"
                           : l.kind == ir::LoadTorque::Kind::OverAngle ? "rad"
                                                                       : "rad/s"));
    values = ref(b_.constant("kLoadValues_" + name, realList(l.table.values), "N*m"));
  } else {
    keys = b_.list(Type::RealList, {});
    values = b_.list(Type::RealList, {});
  }
  s.load = b_.constant("kLoad_" + name,
                       call(Kernel::MakeLoadTorque, {b_.number(kind, Type::LoadKind),
                                                     num(table ? 0.0 : l.constant), keys, values}),
                       "N*m", "its load torque");
}

void DrivePart::loadAtOperatingPoint(Block& op, const std::string& name, const ir::LoadTorque& l,
                                     BodySlots& s) {
  if (s.power >= 0) {
    s.pointTorque = b_.slot("loadTorque_" + name, Type::Real, Storage::Parameter, "N*m",
                            "the load of " + name + ": its power over its nominal speed");
    b_.set(op, s.pointTorque, call(Kernel::Divide, {ref(s.power), ref(s.nominalSpeed)}));
  } else if (s.overEngineSpeed.first >= 0) {
    const bool power = l.kind == ir::LoadTorque::Kind::PowerOverEngineSpeed;
    const NodeId atSpeed =
        call(Kernel::InterpolateClamped,
             {ref(s.overEngineSpeed.first), ref(s.overEngineSpeed.second), ref(p_.crankSpeed)});
    s.pointTorque = b_.slot("loadTorque_" + name, Type::Real, Storage::Parameter, "N*m",
                            "the load of " + name + " at the engine speed" +
                                (power ? ": its power there over its nominal speed" : ""));
    b_.set(op, s.pointTorque,
           power ? call(Kernel::Divide, {atSpeed, ref(s.nominalSpeed)}) : atSpeed);
  }
}

NodeId DrivePart::loadNow(const ir::LoadTorque& l, const BodySlots& s) {
  if (s.pointTorque >= 0) return ref(s.pointTorque);
  if (l.kind == ir::LoadTorque::Kind::OverSpeed)
    return call(Kernel::LoadAtSpeed,
                {ref(s.load), call(Kernel::Add, {ref(s.nominalSpeed), ref(s.rate)})});
  return b_.select(
      isStatic(), call(Kernel::LoadMean, {ref(s.load)}),
      call(Kernel::LoadAt,
           {ref(s.load), ref(p_.time),
            call(Kernel::Add,
                 {call(Kernel::Multiply, {ref(s.nominalSpeed), ref(p_.time)}), ref(s.angle)})}));
}

NodeId DrivePart::beltTorque(const ir::Pulley& p) {
  return call(Kernel::BeltTorque, {ref(slots(p).radius), force(spanIndexOf(p, false)), num(-1.0),
                                   force(spanIndexOf(p, true)), num(1.0)});
}

NodeId DrivePart::withCouplings(NodeId q, const BodySlots& s, int except) {
  for (const CouplingTorque& c : s.couplings)
    if (c.coupling != except)
      q = call(c.against ? Kernel::Subtract : Kernel::Add, {q, ref(c.torque)});
  return q;
}

NodeId DrivePart::kinetic(SlotId inertia, NodeId rate) {
  return call(
      Kernel::Multiply,
      {call(Kernel::Multiply, {call(Kernel::Multiply, {num(0.5), ref(inertia)}), rate}), rate});
}

NodeId DrivePart::located(const Location& element, NodeId message) {
  return call(Kernel::Located,
              {ref(p_.sources), integer(sourceIndex(c_.elements, element)), message});
}

void DrivePart::coordinateSource(int coordinate, const Location& location) {
  p_.coordinateSources.resize(static_cast<std::size_t>(m_.coordinateCount), -1);
  p_.coordinateSources[static_cast<std::size_t>(coordinate)] = sourceIndex(c_.elements, location);
}

Guard& DrivePart::guard(std::string name, NodeId value, NodeId label, Location source) {
  Guard g;
  g.name = std::move(name);
  g.value = value;
  g.label = label;
  g.source = source;
  p_.guards.push_back(std::move(g));
  p_.guardSources.push_back(sourceIndex(c_.elements, source));
  return p_.guards.back();
}

void DrivePart::output(std::string name, std::string unit, double scale, rt::Statistic statistic,
                       NodeId value, std::string whenZero, std::string whenBelowOne,
                       std::string whenNotZero) {
  b_.output(p_.outputs,
            {std::move(name), std::move(unit), scale, statistic, std::move(whenZero),
             std::move(whenBelowOne), std::move(whenNotZero)},
            value);
}

// The unit vector of a span's belt travel: the current one where an end
// moves, else the nominal one.
std::pair<NodeId, NodeId> DrivePart::spanDirection(std::size_t span) {
  const SpanSlots& sp = spans_[span];
  if (!sp.moves) return {ref(sp.directionX), ref(sp.directionY)};
  return {call(Kernel::PointX, {call(Kernel::PartialsUnit, {ref(sp.partials)})}),
          call(Kernel::PointY, {call(Kernel::PartialsUnit, {ref(sp.partials)})})};
}

NodeId DrivePart::realList(const std::vector<double>& values) {
  std::vector<NodeId> items;
  for (const double v : values) items.push_back(num(v));
  return b_.list(Type::RealList, std::move(items));
}

namespace {

class DriveEquations : public DrivePart {
 public:
  DriveEquations(DriveContext& c, PulleyEquations& pulleys, SpanEquations& spans,
                 SlipEquations& slip, ExcitationEquations& excitation, TensionerEquations& arms,
                 RotorEquations& rotors)
      : DrivePart(c),
        pulleyPart_(pulleys),
        spanPart_(spans),
        slipPart_(slip),
        excitationPart_(excitation),
        tensionerPart_(arms),
        rotorPart_(rotors) {}

  Program build() {
    p_.name = m_.name;
    p_.coordinateCount = m_.coordinateCount;
    p_.stateSize = static_cast<int>(m_.stateLayout.size());
    p_.coordinateNames = coordinateNames(m_);
    specialSlots();
    sourceTable();
    constants();
    states();
    modes();
    operatingPoint();
    kinematics();
    rhs();
    guards();
    tensionerPart_.afterSwitch();
    reset();
    outputs();
    energy();
    dissipation();
    tensionerPart_.infeasibility();
    return std::move(p_);
  }

 private:
  // ----------------------------------------------------------- slots

  void specialSlots() {
    p_.time = b_.slot("t", Type::Real, Storage::Time, "s", "time");
    p_.crankSpeed = b_.slot("crankSpeed_", Type::Real, Storage::Parameter, "rad/s",
                            "the analysis' engine speed");
    // What the static equilibrium leaves out, said for the elements this drive has.
    std::string what = "static equilibrium: crank frozen at its t = 0 position";
    if (pulleyPart_.loadsAtMean() || rotorPart_.loadsAtMean()) what += ", loads at their mean";
    for (const std::string& omitted : tensionerPart_.staticOmissions()) what += ", " + omitted;
    p_.staticMode = b_.slot("static_", Type::Flag, Storage::Parameter, "", what);
    if (m_.excitation >= 0 && std::any_of(m_.analyses.begin(), m_.analyses.end(),
                                          [](const ir::Analysis& a) { return a.uniformCrank; }))
      p_.uniformCrank = b_.slot("uniform_", Type::Flag, Storage::Parameter, "",
                                "an analysis without excitation: the crank turns uniformly");
    if (tensionerPart_.halts() || slipPart_.any())
      p_.halt = b_.slot("halt_", Type::Text, Storage::Mode, "",
                        !slipPart_.any() ? "set by a contact or clearance guard: the run ends there"
                        : !tensionerPart_.halts()
                            ? "set where the belt lifts off a slipping pulley: the run ends there"
                            : "set by a contact, clearance or lift-off guard: the run ends there");
  }

  // Where the drive file declares each element, for run-time messages: each
  // line counted from the previous entry's (sources.hpp).
  void sourceTable() {
    c_.elements = sourceElements(m_);
    std::vector<NodeId> entries;
    int line = 0;
    for (const SourceElement& e : c_.elements) {
      entries.push_back(
          call(Kernel::MakeSourcePosition,
               {b_.text(e.label), integer(e.location.line - line), integer(e.location.column)}));
      line = e.location.line;
    }
    const SlotId positions =
        b_.constant("kSourcePositions", b_.list(Type::SourcePositionList, std::move(entries)), "",
                    "where the drive file declares each element: its line counted from the "
                    "previous entry's, its column (run-time messages name them)");
    p_.sources = b_.constant(
        "kSources", call(Kernel::MakeSourceTable, {b_.text(m_.sourceFile), ref(positions)}));
    pulleyPart_.coordinateSources();
    tensionerPart_.coordinateSources();
    rotorPart_.coordinateSources();
  }

  void constants() {
    const ir::Belt& belt = m_.belt;
    massPerLength_ = b_.constant("kMassPerLength", belt.massPerLength, "kg/m", "belt " + belt.name);
    cycleAngle_ =
        b_.constant("kCycleAngle", m_.cycleAngle, "rad", "crank rotation per engine cycle");
    spanPart_.constants();
    std::vector<bool> clearanceFrom;
    for (std::size_t i = 0; i < m_.pulleys.size(); ++i)
      clearanceFrom.push_back(tensionerPart_.guardsSpanLeaving(static_cast<int>(i)));
    pulleyPart_.constants(std::move(clearanceFrom));
    slipPart_.constants();
    tensionerPart_.constants();
    rotorPart_.constants();
    excitationPart_.constants(cycleAngle_);
  }

  void states() {
    pulleyPart_.states();
    tensionerPart_.states();
    rotorPart_.states();
    slipPart_.states();
  }

  void modes() {
    spanPart_.modes();
    tensionerPart_.modes();
    rotorPart_.modes();
    slipPart_.modes();
  }

  // ------------------------------------------------------ operating point

  void operatingPoint() {
    Block& op = p_.operatingPoint;
    const ir::Pulley& crank = pulley(m_.crank);
    c_.beltSpeed = b_.slot("beltSpeed_", Type::Real, Storage::Parameter, "m/s", "belt speed");
    b_.set(op, c_.beltSpeed,
           call(Kernel::Multiply, {ref(slots(crank).radius), ref(p_.crankSpeed)}));
    c_.centrifugal = b_.slot("centrifugal_", Type::Real, Storage::Parameter, "N",
                             "m' v^2, the centrifugal tension the belt carries itself");
    b_.set(op, c_.centrifugal,
           call(Kernel::Multiply, {call(Kernel::Multiply, {ref(massPerLength_), ref(c_.beltSpeed)}),
                                   ref(c_.beltSpeed)}));
    pulleyPart_.operatingPoint(op);
    rotorPart_.operatingPoint(op);
    excitationPart_.operatingPoint(op);
  }

  // ---------------------------------------------------------- kinematics

  void kinematics() {
    c_.crank = b_.kinematic("crank", excitationPart_.crankMotion(), "rad, rad/s",
                            "the crank's deviation from uniform rotation");
    c_.crankAcceleration = excitationPart_.crankAcceleration();
    pulleyPart_.kinematics();
    tensionerPart_.kinematics();
    spanPart_.kinematics();
    slipPart_.kinematics();
    tensionerPart_.torques();
    rotorPart_.kinematics();
  }

  // ---------------------------------------------------------------- rhs

  void rhs() {
    Block& r = p_.rhs;
    b_.compute(r);
    pulleyPart_.rhs(r);
    tensionerPart_.rhs(r);
    rotorPart_.rhs(r);
    slipPart_.rhs(r);
  }

  // -------------------------------------------------------------- guards

  void guards() {
    spanPart_.guards();
    tensionerPart_.guards();
    rotorPart_.guards();
    slipPart_.guards();
  }

  // The modes from the state: stops from the angles, then the spans from
  // their tensions, then the arms with the span modes just set.
  void reset() {
    Block& r = p_.reset;
    if (p_.halt >= 0) b_.set(r, p_.halt, b_.text(""));
    tensionerPart_.resetStops(r);
    slipPart_.reset(r);
    b_.compute(r);
    spanPart_.reset(r);
    tensionerPart_.resetModes(r);
    rotorPart_.reset(r);
  }

  // ------------------------------------------------------------- outputs

  void outputs() {
    b_.compute(p_.outputs);
    output(ir::nameOf(m_, m_.driven) + ".angle", "deg", kDegrees, rt::Statistic::None,
           call(Kernel::Add, {call(Kernel::Multiply, {ref(p_.crankSpeed), ref(p_.time)}),
                              call(Kernel::CrankAngle, {ref(c_.crank)})}));
    pulleyPart_.outputSpeeds();
    rotorPart_.outputSpeeds();
    spanPart_.outputs();
    pulleyPart_.outputHubLoads(c_.centrifugal);
    tensionerPart_.outputs();
    rotorPart_.outputs();
    slipPart_.outputs();
  }

  // --------------------------------------------------- energy and power

  // Energy of the deviation motion: kinetic energy plus the energy stored in
  // spans, springs, stops and struts (physics.md §9).
  void energy() {
    Block& e = p_.energy;
    const SlotId sum = b_.sum(e, "e", "J");
    pulleyPart_.energy(e, sum);
    spanPart_.energy(e, sum);
    tensionerPart_.energy(e, sum);
    rotorPart_.energy(e, sum);
  }

  // Power taken and not stored: span damping, stops, friction and dampers.
  void dissipation() {
    Block& d = p_.dissipation;
    const SlotId sum = b_.sum(d, "p", "W");
    spanPart_.dissipation(d, sum);
    tensionerPart_.dissipation(d, sum);
    rotorPart_.dissipation(d, sum);
    slipPart_.dissipation(d, sum);
  }

  PulleyEquations& pulleyPart_;
  SpanEquations& spanPart_;
  SlipEquations& slipPart_;
  ExcitationEquations& excitationPart_;
  TensionerEquations& tensionerPart_;
  RotorEquations& rotorPart_;
  SlotId massPerLength_ = -1, cycleAngle_ = -1;
};

}  // namespace

Program buildEquations(const ir::Model& model) {
  DriveContext context(model);
  PulleyEquations pulleys(context);
  SpanEquations spans(context);
  SlipEquations slip(context);
  ExcitationEquations excitation(context);
  TensionerEquations arms(context);
  RotorEquations rotors(context);
  return DriveEquations(context, pulleys, spans, slip, excitation, arms, rotors).build();
}

}  // namespace beltc::eq
