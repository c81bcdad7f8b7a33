// `beltc ir FILE`: the IR as readable text (SI units throughout).
#include <sstream>

#include "beltc/runtime/format.hpp"
#include "compiler/ir.hpp"

namespace beltc::ir {
namespace {

using rt::integratorName;
using rt::roundTrip;

std::string point(const Vec2& v) {
  return "(" + roundTrip(v.x) + ", " + roundTrip(v.y) + ") m";
}

std::string table(const Table& t, const char* keyUnit, const char* valueUnit) {
  std::string s = "table {";
  for (std::size_t i = 0; i < t.keys.size(); ++i)
    s += (i ? ", " : " ") + roundTrip(t.keys[i]) + " " + keyUnit + ": " + roundTrip(t.values[i]) +
         " " + valueUnit;
  return s + " }";
}

std::string speedDependent(const SpeedDependent& v, const char* unit) {
  return v.isTable ? table(v.table, "rad/s", unit) : roundTrip(v.constant) + " " + unit;
}

std::string duration(const Duration& d) {
  return roundTrip(d.value) + (d.inCycles ? " cycles" : " s");
}

// A load torque as the IR holds it.
std::string load(const LoadTorque& l) {
  std::ostringstream out;
  switch (l.kind) {
    case LoadTorque::Kind::None:
      out << "none";
      break;
    case LoadTorque::Kind::Constant:
      out << roundTrip(l.constant) << " N*m";
      break;
    case LoadTorque::Kind::OverTime:
      out << "over time " << table(l.table, "s", "N*m");
      break;
    case LoadTorque::Kind::OverAngle:
      out << "over angle " << table(l.table, "rad", "N*m");
      break;
    case LoadTorque::Kind::OverSpeed:
      out << "over speed " << table(l.table, "rad/s", "N*m");
      break;
    case LoadTorque::Kind::Power:
      out << roundTrip(l.constant) << " W (over the nominal speed)";
      break;
    case LoadTorque::Kind::OverEngineSpeed:
      out << "over engine speed " << table(l.table, "rad/s", "N*m");
      break;
    case LoadTorque::Kind::PowerOverEngineSpeed:
      out << "power over engine speed " << table(l.table, "rad/s", "W")
          << " (over the nominal speed)";
      break;
  }
  return out.str();
}

// A prescribed body's excitation.
std::string drivenBy(const Model& m, int excitation) {
  return "driven by " + (excitation >= 0 ? m.excitations[static_cast<std::size_t>(excitation)].name
                                         : std::string("uniform rotation"));
}

}  // namespace

std::string print(const Model& m, bool positions) {
  const auto line = [&](const Location& l) {
    return positions ? " (line " + std::to_string(l.line) + ")" : std::string();
  };
  std::ostringstream out;
  out << "model " << m.name << "\n";
  if (positions) out << "  source " << m.sourceFile << " (hash " << m.sourceHash << ")\n";
  if (m.rigOnly) out << "  test rigs only: no belt, pulleys or route\n";
  if (!m.rigOnly) {
    out << "  belt " << m.belt.name << ": EA " << roundTrip(m.belt.stiffness) << " N, DA "
        << roundTrip(m.belt.damping) << " N*s, mass " << roundTrip(m.belt.massPerLength)
        << " kg/m, tension " << roundTrip(m.belt.tension) << " N";
    if (m.belt.freeLength > 0)
      out << " (from its unstretched length " << roundTrip(m.belt.freeLength) << " m)";
    out << ", length " << roundTrip(m.belt.length) << " m";
    if (m.belt.pitchOffset) out << ", pitch offset " << roundTrip(*m.belt.pitchOffset) << " m";
    if (m.belt.friction > 0) out << ", friction " << roundTrip(m.belt.friction);
    if (m.belt.backFriction > 0) out << ", back friction " << roundTrip(m.belt.backFriction);
    out << "\n";
    out << "  loop " << (m.loopSense > 0 ? "counter-clockwise" : "clockwise") << ", engine cycle "
        << roundTrip(m.cycleAngle) << " rad of crank rotation\n";
  }
  for (const Pulley& p : m.pulleys) {
    out << "  pulley " << p.name << line(p.location) << ": center " << point(p.center)
        << ", radius " << roundTrip(p.radius) << " m"
        << (p.effectiveRadius > 0 ? " (effective " + roundTrip(p.effectiveRadius) + " m)" : "")
        << ", " << (p.side == Side::Inner ? "inner" : "back") << ", turns "
        << (p.rotationSense > 0 ? "counter-clockwise" : "clockwise") << ", wrap "
        << roundTrip(p.wrapAngle) << " rad";
    if (!p.lockedArm.empty()) out << ", held by the locked arm of " << p.lockedArm;
    if (p.prescribed) {
      out << ", " << drivenBy(m, p.excitation);
    } else {
      out << ", inertia " << roundTrip(p.inertia) << " kg*m^2, load " << load(p.load);
      out << ", coordinate " << p.coordinate;
    }
    if (p.slipState >= 0)
      out << ", slips by the capstan law" << (p.slip == SlipModel::Creep ? " and creeps" : "")
          << " at mu " << roundTrip(p.slipFriction) << ", state " << p.slipState;
    out << "\n";
  }
  for (const Tensioner& t : m.tensioners) {
    const bool hydraulic = t.hydraulic();
    out << "  tensioner " << t.name << line(t.location) << ": "
        << (hydraulic ? "hydraulic" : "mechanical") << ", pivot " << point(t.pivot) << ", arm "
        << roundTrip(t.armLength) << " m at " << roundTrip(t.nominalAngle) << " rad, inertia "
        << roundTrip(t.armInertia) << " kg*m^2 + pulley " << roundTrip(t.pulleyMass) << " kg";
    if (t.pulley >= 0) out << ", carries " << m.pulleys[static_cast<std::size_t>(t.pulley)].name;
    out << ", into the belt " << (t.intoBelt > 0 ? "counter-clockwise" : "clockwise");
    if (t.coordinate >= 0) out << ", coordinate " << t.coordinate;
    if (t.freeArm) out << ", free arm at " << roundTrip(*t.freeArm) << " rad";
    if (const HydraulicStrut* s = t.strut())
      out << ", strut from " << roundTrip(s->attachment) << " m along the arm to "
          << point(s->anchor) << " (" << roundTrip(s->length) << " m), preload "
          << roundTrip(s->preload) << " N, rate " << roundTrip(s->rate) << " N/m, c "
          << roundTrip(s->oilStiffness) << " N/m, d " << roundTrip(s->oilDamping) << " N*s/m";
    if (const TorsionSpring* s = t.spring())
      out << ", spring " << roundTrip(s->torque) << " N*m at the nominal angle"
          << (s->torqueAtFreeArm ? " (" + roundTrip(*s->torqueAtFreeArm) + " N*m at the free arm)"
                                 : std::string())
          << ", rate " << roundTrip(s->rate) << " N*m/rad, friction "
          << roundTrip(s->frictionLoading) << " N*m loading / " << roundTrip(s->frictionUnloading)
          << " N*m unloading";
    if (hydraulic && t.internalState >= 0) out << ", state " << t.internalState;
    if (!t.contacts.empty()) {
      out << ", can touch";
      for (const int i : t.contacts) out << " " << m.pulleys[static_cast<std::size_t>(i)].name;
    }
    if (!t.clearances.empty()) {
      out << ", can bring together";
      for (std::size_t k = 0; k < t.clearances.size(); ++k)
        out << (k == 0 ? " " : ", ") << m.spans[static_cast<std::size_t>(t.clearances[k].span)].name
            << " and " << m.pulleys[static_cast<std::size_t>(t.clearances[k].pulley)].name
            << (t.clearances[k].otherTensioner < 0
                    ? std::string()
                    : " (with " +
                          m.tensioners[static_cast<std::size_t>(t.clearances[k].otherTensioner)]
                              .name +
                          ")");
    }
    if (t.stops)
      out << ", stops " << roundTrip(t.stops->min) << " .. " << roundTrip(t.stops->max) << " rad ("
          << roundTrip(t.stops->stiffness) << " N*m/rad, " << roundTrip(t.stops->damping)
          << " N*m*s/rad)";
    out << "\n";
  }
  for (const Rotor& r : m.rotors) {
    out << "  rotor " << r.name << line(r.location) << ": ";
    if (r.prescribed)
      out << drivenBy(m, r.excitation);
    else
      out << "inertia " << roundTrip(r.inertia) << " kg*m^2, load " << load(r.load);
    out << ", turns with "
        << (r.pulley >= 0 ? m.pulleys[static_cast<std::size_t>(r.pulley)].name : "?");
    if (!r.prescribed) out << ", coordinate " << r.coordinate;
    out << "\n";
  }
  for (const Coupling& c : m.couplings) {
    out << "  " << c.keyword() << " " << c.name << line(c.location) << ": " << nameOf(m, c.driving)
        << " drives " << nameOf(m, c.driven);
    if (c.kind == Coupling::Kind::Spring)
      out << ", preload " << roundTrip(c.preload) << " N*m, rate " << roundTrip(c.rate)
          << " N*m/rad, damping " << roundTrip(c.damping) << " N*m*s/rad, friction "
          << roundTrip(c.friction) << " N*m\n";
    else
      out << ", engaged c " << roundTrip(c.stiffness) << " N*m/rad^e, e " << roundTrip(c.exponent)
          << ", drag " << roundTrip(c.dragViscous) << " N*m*s/rad + " << roundTrip(c.dragCoulomb)
          << " N*m free-wheeling\n";
  }
  for (const Rig& r : m.rigs) {
    out << "  rig " << r.name << line(r.location) << ": tensioner "
        << m.tensioners[static_cast<std::size_t>(r.tensioner)].name << ", axis "
        << roundTrip(r.direction) << " rad, amplitudes";
    for (const double a : r.amplitudes) out << " " << roundTrip(a);
    out << " m, frequencies";
    for (const double f : r.frequencies) out << " " << roundTrip(f);
    out << " Hz, settle " << roundTrip(r.settlePeriods) << " and record "
        << roundTrip(r.recordPeriods) << " periods, " << r.samplesPerPeriod
        << " samples per period, rtol " << roundTrip(r.relativeTolerance) << ", atol "
        << roundTrip(r.absoluteTolerance) << "\n";
  }
  if (m.rigOnly) return out.str();
  out << "  route";
  for (const int i : m.route) out << " " << m.pulleys[static_cast<std::size_t>(i)].name;
  out << "\n";
  for (const Span& s : m.spans) {
    out << "  span " << s.name << ": from " << point(s.leavePoint) << " to " << point(s.arrivePoint)
        << ", length " << roundTrip(s.length) << " m, direction " << roundTrip(s.direction)
        << " rad\n";
  }
  for (const Excitation& e : m.excitations) {
    out << "  excitation " << e.name << " (" << e.strokes << "-stroke)";
    if (e.kind == Excitation::Kind::Orders) {
      out << ": orders\n";
      for (const Harmonic& h : e.harmonics)
        out << "    order " << roundTrip(h.order) << ": amplitude "
            << speedDependent(h.amplitude, "rad") << ", phase " << speedDependent(h.phase, "rad")
            << "\n";
    } else {
      const TimeSeries& s = e.series;
      out << ": time series " << s.file << " (hash " << s.fileHash << "), " << s.crankAngle.size()
          << " samples over " << (s.abscissa == TimeSeries::Abscissa::Time ? "time" : "crank angle")
          << ", " << (s.ordinate == TimeSeries::Ordinate::Angle ? "angle" : "speed");
      if (s.abscissa == TimeSeries::Abscissa::Time)
        out << ", measured at " << roundTrip(s.measuredSpeed) << " rad/s";
      out << "\n";
    }
  }
  for (const Analysis& a : m.analyses) {
    out << "  analysis " << a.name << ": speeds";
    for (const double w : a.speeds) out << " " << roundTrip(w);
    out << " rad/s, settle " << duration(a.settle) << ", record " << duration(a.record)
        << ", output every " << roundTrip(a.outputInterval) << " s, "
        << integratorName(a.integrator) << ", rtol " << roundTrip(a.relativeTolerance) << ", atol "
        << roundTrip(a.absoluteTolerance);
    // In the identity too: a run resumes only results of the same mode.
    if (a.uniformCrank) out << ", excitation none";
    out << "\n";
  }
  out << "  state (" << m.stateLayout.size() << ")\n";
  for (const StateEntry& s : m.stateLayout)
    out << "    [" << s.index << "] " << s.element << " " << s.coordinate << " [" << s.unit
        << "]\n";
  out << "  events: one slack/taut switch per span (" << m.spans.size() << ")";
  for (const Tensioner& t : m.tensioners)
    out << "; " << t.name << ": " << (t.hydraulic() ? "check valve" : "stick-slip")
        << (t.stops ? ", end stops" : "")
        << (t.contacts.empty() && t.clearances.empty() ? "" : ", contacts that end the run");
  out << "\n";
  return out.str();
}

}  // namespace beltc::ir
