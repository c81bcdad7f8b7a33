#include "compiler/results.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "beltc/runtime/tables.hpp"

namespace beltc {

std::vector<std::string> coordinateNames(const ir::Model& model) {
  std::vector<std::string> names(static_cast<std::size_t>(model.coordinateCount));
  for (const ir::Pulley& p : model.pulleys)
    if (p.coordinate >= 0)
      names[static_cast<std::size_t>(p.coordinate)] = "pulley `" + p.name + "`";
  for (const ir::Tensioner& t : model.tensioners)
    if (t.coordinate >= 0)
      names[static_cast<std::size_t>(t.coordinate)] = "the arm of tensioner `" + t.name + "`";
  for (const ir::Rotor& r : model.rotors)
    if (r.coordinate >= 0) names[static_cast<std::size_t>(r.coordinate)] = "rotor `" + r.name + "`";
  return names;
}

std::vector<SourceElement> sourceElements(const ir::Model& model) {
  std::vector<SourceElement> elements;
  if (!model.rigOnly) elements.push_back({"belt " + model.belt.name, model.belt.location});
  for (const ir::Pulley& p : model.pulleys) elements.push_back({"pulley " + p.name, p.location});
  for (const ir::Tensioner& t : model.tensioners)
    elements.push_back({"tensioner " + t.name, t.location});
  for (const ir::Rotor& r : model.rotors) elements.push_back({"rotor " + r.name, r.location});
  for (const ir::Coupling& c : model.couplings)
    elements.push_back({std::string(c.keyword()) + " " + c.name, c.location});
  for (const ir::Excitation& e : model.excitations)
    elements.push_back({"excitation " + e.name, e.location});
  for (const ir::Analysis& a : model.analyses)
    elements.push_back({"analysis " + a.name, a.location});
  for (const ir::Rig& r : model.rigs) elements.push_back({"rig " + r.name, r.location});
  std::stable_sort(
      elements.begin(), elements.end(), [](const SourceElement& a, const SourceElement& b) {
        return a.location.line != b.location.line ? a.location.line < b.location.line
                                                  : a.location.column < b.location.column;
      });
  return elements;
}

int sourceIndex(const std::vector<SourceElement>& elements, const Location& location) {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].location.line == location.line &&
        elements[i].location.column == location.column)
      return static_cast<int>(i);
  return -1;
}

std::vector<rt::AnalysisSpec> runtimeAnalyses(const ir::Model& model) {
  std::vector<rt::AnalysisSpec> specs;
  const std::vector<SourceElement> elements = sourceElements(model);
  for (const ir::Analysis& a : model.analyses) {
    rt::AnalysisSpec s;
    s.name = a.name;
    s.source = sourceIndex(elements, a.location);
    s.speeds = a.speeds;
    s.settle = a.settle.value;
    s.settleInCycles = a.settle.inCycles;
    s.record = a.record.value;
    s.recordInCycles = a.record.inCycles;
    s.outputInterval = a.outputInterval;
    s.integrator = a.integrator;
    s.relativeTolerance = a.relativeTolerance;
    s.absoluteTolerance = a.absoluteTolerance;
    s.uniformCrank = a.uniformCrank;
    s.modes = a.modes;
    specs.push_back(std::move(s));
  }
  return specs;
}

rt::SpanReference runtimeSpanReference(const ir::Span& s) {
  return {s.length, s.direction, {s.unit.x, s.unit.y}};
}

std::vector<rt::HarmonicCoefficients> runtimeHarmonics(const ir::Excitation& e, double crankSpeed) {
  const auto at = [&](const ir::SpeedDependent& v) {
    return v.isTable ? rt::interpolateClamped(v.table.keys, v.table.values, crankSpeed)
                     : v.constant;
  };
  std::vector<rt::HarmonicCoefficients> harmonics;
  if (e.kind == ir::Excitation::Kind::Orders)
    for (const ir::Harmonic& h : e.harmonics)
      harmonics.push_back(rt::harmonic(h.order, at(h.amplitude), at(h.phase)));
  return harmonics;
}

rt::TensionerParameters runtimeTensioner(const ir::Tensioner& t) {
  rt::TensionerParameters a;
  a.name = t.name;
  a.hydraulic = t.hydraulic();
  a.pivot = {t.pivot.x, t.pivot.y};
  a.armLength = t.armLength;
  a.nominalAngle = t.nominalAngle;
  a.nominalDirection = rt::direction(t.nominalAngle);
  a.inertia = t.armInertia + t.pulleyMass * t.armLength * t.armLength;
  a.intoBelt = t.intoBelt;
  // The parameters of the variant the tensioner is not, and of stops it has
  // not, are zero.
  const ir::TorsionSpring spring = t.spring() ? *t.spring() : ir::TorsionSpring{};
  const ir::HydraulicStrut strut = t.strut() ? *t.strut() : ir::HydraulicStrut{};
  const ir::EndStops stops = t.stops.value_or(ir::EndStops{});
  a.springTorque = spring.torque;
  a.springRate = spring.rate;
  a.friction = {spring.frictionLoading, spring.frictionUnloading};
  a.hasStops = t.stops.has_value();
  a.stops = {stops.min, stops.max, stops.stiffness, stops.damping};
  a.strutAttachment = strut.attachment;
  a.strutAnchor = {strut.anchor.x, strut.anchor.y};
  a.strut = {strut.preload, strut.rate, strut.length, strut.oilStiffness, strut.oilDamping};
  return a;
}

namespace {
Field real(std::string name, double v, std::string unit = {}) {
  return {Field::Kind::Real, std::move(name), v, 0, {}, {}, {}, std::move(unit)};
}
Field integer(std::string name, int v) {
  return {Field::Kind::Integer, std::move(name), static_cast<double>(v), 0, {}, {}, {}, {}};
}
Field flag(std::string name, bool v) {
  return {Field::Kind::Flag, std::move(name), v ? 1.0 : 0.0, 0, {}, {}, {}, {}};
}
Field text(std::string name, std::string v) {
  return {Field::Kind::Text, std::move(name), 0, 0, std::move(v), {}, {}, {}};
}
Field point(std::string name, double x, double y) {
  return {Field::Kind::Point, std::move(name), x, y, {}, {}, {}, {}};
}
Field reals(std::string name, std::vector<double> v, std::string unit) {
  return {Field::Kind::Reals, std::move(name), 0, 0, {}, std::move(v), {}, std::move(unit)};
}
Field structure(std::string name, std::vector<Field> fields) {
  return {Field::Kind::Structure, std::move(name), 0, 0, {}, {}, std::move(fields), {}};
}
}  // namespace

std::vector<Field> rigFields(const rt::RigSpec& r) {
  const rt::TensionerParameters& t = r.tensioner;
  return {
      text("name", r.name),
      structure("tensioner",
                {text("name", t.name), flag("hydraulic", t.hydraulic),
                 point("pivot", t.pivot.x, t.pivot.y), real("armLength", t.armLength),
                 real("nominalAngle", t.nominalAngle),
                 point("nominalDirection", t.nominalDirection.cos, t.nominalDirection.sin),
                 real("inertia", t.inertia), integer("intoBelt", t.intoBelt),
                 real("springTorque", t.springTorque), real("springRate", t.springRate),
                 structure("friction", {real("loading", t.friction.loading),
                                        real("unloading", t.friction.unloading)}),
                 flag("hasStops", t.hasStops),
                 structure("stops", {real("min", t.stops.min), real("max", t.stops.max),
                                     real("stiffness", t.stops.stiffness),
                                     real("damping", t.stops.damping)}),
                 real("strutAttachment", t.strutAttachment),
                 point("strutAnchor", t.strutAnchor.x, t.strutAnchor.y),
                 structure("strut", {real("preload", t.strut.preload), real("rate", t.strut.rate),
                                     real("nominalLength", t.strut.nominalLength),
                                     real("oilStiffness", t.strut.oilStiffness),
                                     real("oilDamping", t.strut.oilDamping)})}),
      real("direction", r.direction, "rad"),
      reals("amplitudes", r.amplitudes, "m"),
      reals("frequencies", r.frequencies, "Hz"),
      real("settlePeriods", r.settlePeriods),
      real("recordPeriods", r.recordPeriods),
      integer("samplesPerPeriod", r.samplesPerPeriod),
      real("relativeTolerance", r.relativeTolerance),
      real("absoluteTolerance", r.absoluteTolerance)};
}

std::vector<rt::RigSpec> runtimeRigs(const ir::Model& model) {
  std::vector<rt::RigSpec> specs;
  for (const ir::Rig& r : model.rigs) {
    rt::RigSpec s;
    s.name = r.name;
    s.tensioner = runtimeTensioner(model.tensioners[static_cast<std::size_t>(r.tensioner)]);
    s.direction = r.direction;
    s.amplitudes = r.amplitudes;
    s.frequencies = r.frequencies;
    s.settlePeriods = r.settlePeriods;
    s.recordPeriods = r.recordPeriods;
    s.samplesPerPeriod = r.samplesPerPeriod;
    s.relativeTolerance = r.relativeTolerance;
    s.absoluteTolerance = r.absoluteTolerance;
    specs.push_back(std::move(s));
  }
  return specs;
}

std::vector<std::pair<std::string, std::vector<Field>>> labelledRigFields(const ir::Model& model) {
  std::vector<std::pair<std::string, std::vector<Field>>> specs;
  for (const rt::RigSpec& r : runtimeRigs(model)) specs.emplace_back("rig " + r.name, rigFields(r));
  return specs;
}

std::vector<std::string> programDescription(const ir::Model& model,
                                            const std::string& stateLayout) {
  if (model.rigOnly)
    return {model.name + ": " + std::to_string(model.rigs.size()) + " tensioner test rig" +
            (model.rigs.size() == 1 ? "" : "s") + " (paper §4, Fig. 6); all numbers are SI."};
  // "1 rotor, 2 clutches, "
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return n == 0 ? std::string() : std::to_string(n) + " " + (n == 1 ? one : many) + ", ";
  };
  std::size_t clutches = 0;
  for (const ir::Coupling& c : model.couplings)
    clutches += c.kind == ir::Coupling::Kind::OneWayClutch ? 1 : 0;
  return {"Drive " + model.name + ": " + std::to_string(model.pulleys.size()) + " pulleys, " +
              count(model.rotors.size(), "rotor", "rotors") +
              count(model.couplings.size() - clutches, "coupling", "couplings") +
              count(clutches, "one-way clutch", "one-way clutches") +
              std::to_string(model.spans.size()) + " spans, belt " + model.belt.name + " (" +
              rt::roundTrip(std::round(model.belt.length * 1e4) / 10) +
              " mm); the belt circulates " +
              (model.loopSense > 0 ? "counter-clockwise" : "clockwise") + ".",
          "Angles are deviations from the nominal rotation, positive in each pulley's sense of "
          "rotation; all numbers are SI. The state's layout is Drive::StateSlot: " +
              stateLayout + "."};
}

}  // namespace beltc
