// A rotor: a body the belt does not touch (an alternator's armature, a
// compressor's shaft, a decoupler's hub, a damper's ring), with an inertia
// and a load as a pulley has them, turning with the pulley its chain of
// couplings starts at (physics.md §1, §5).
#include "compiler/elements/element.hpp"

namespace beltc::elements::rotor {

const ElementSchema& schema() {
  static const ElementSchema s{
      "rotor",
      {
          inertiaProperty({.key = "inertia",
                           .fallback = "required unless driven",
                           .example = "inertia = 2.7e-3 kg*m^2",
                           .meaning = "moment of inertia (with everything rigidly coupled to it)"}),
          pulley::loadProperty("rotor"),
          pulley::drivenProperty("the crank's hub (a crank damper's, whose belt pulley turns on "
                                 "a coupling)"),
      }};
  return s;
}

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  ir::Rotor rotor;
  rotor.name = d.name;
  rotor.location = d.nameLocation;
  const std::size_t index = c.model.rotors.size();
  rotor.prescribed = pulley::drivenBy(r, c, d, "the crank's hub", "2.7e-3 kg*m^2",
                                      [&c, index](int e) { c.model.rotors[index].excitation = e; });
  if (!rotor.prescribed) {
    rotor.inertia = r.quantity("inertia").value_or(1);
    if (const ast::Property* load = r.find("load")) rotor.load = pulley::loadTorque(r, *load);
  }
  c.noBlocks(d);
  r.finish();
  c.model.rotors.push_back(std::move(rotor));
}

// The couplings join the bodies into trees, each hanging from one pulley of
// the belt: every rotor is reached from the belt by exactly one chain of
// couplings (a rotor no coupling reaches would turn on its own; one reached
// twice, through a loop of couplings or from two pulleys, would have two
// nominal speeds). A rotor turns nominally at its pulley's speed.
void resolved(CheckContext& c) {
  ir::Model& m = c.model;
  const std::size_t n = m.rotors.size();
  // Depth first from each pulley, over the couplings in declaration order.
  std::vector<int> reachedBy(n, -1);  // the coupling that first reached the rotor
  std::vector<bool> seen(m.couplings.size(), false);
  for (std::size_t p = 0; p < m.pulleys.size(); ++p) {
    std::vector<ir::Body> frontier = {{ir::Body::Kind::Pulley, static_cast<int>(p)}};
    while (!frontier.empty()) {
      const ir::Body body = frontier.back();
      frontier.pop_back();
      for (std::size_t k = 0; k < m.couplings.size(); ++k) {
        const ir::Coupling& coupling = m.couplings[k];
        // A coupling whose bodies did not resolve was reported.
        if (seen[k] || coupling.driving.index < 0 || coupling.driven.index < 0 ||
            (coupling.driving != body && coupling.driven != body))
          continue;
        seen[k] = true;
        const ir::Body other = coupling.driving == body ? coupling.driven : coupling.driving;
        if (other.kind == ir::Body::Kind::Pulley && body.kind == ir::Body::Kind::Pulley)
          continue;  // two pulleys: coupling.cpp said so
        // The rotor reached a second time: `other`, or (the chain ends at
        // another pulley) the rotor it came from.
        const ir::Body twice = other.kind == ir::Body::Kind::Rotor &&
                                       reachedBy[static_cast<std::size_t>(other.index)] >= 0
                                   ? other
                               : other.kind == ir::Body::Kind::Pulley ? body
                                                                      : ir::Body{};
        if (twice.index >= 0) {
          const int first = reachedBy[static_cast<std::size_t>(twice.index)];
          c.diagnostics.report(
              Code::RotorReachedTwice, coupling.location,
              "rotor `" + m.rotors[static_cast<std::size_t>(twice.index)].name +
                  "` is reached from the belt a second time, by `" + coupling.name + "` (from `" +
                  ir::nameOf(m, coupling.driving) + "` to `" + ir::nameOf(m, coupling.driven) +
                  "`); a rotor hangs from the belt by one chain of couplings (a loop of "
                  "couplings, or chains from two pulleys, would give it two speeds)");
          c.diagnostics.note(m.couplings[static_cast<std::size_t>(first)].location,
                             "first reached by this one");
          continue;
        }
        ir::Rotor& rotor = m.rotors[static_cast<std::size_t>(other.index)];
        reachedBy[static_cast<std::size_t>(other.index)] = static_cast<int>(k);
        rotor.pulley = static_cast<int>(p);
        frontier.push_back(other);
      }
    }
  }
  // A clutch held by its drag, or a coupling stuck by its friction, passes
  // the torque that keeps its bodies together, given the other torques on
  // them: two such on one free body would each need the other's.
  const auto named = [](const ir::Coupling& k) {
    return std::string(k.keyword()) + " `" + k.name + "`";
  };
  std::vector<std::pair<ir::Body, int>> held;  // a body and the holding coupling on it
  for (std::size_t k = 0; k < m.couplings.size(); ++k) {
    const ir::Coupling& coupling = m.couplings[k];
    if (!coupling.holds() || coupling.driving.index < 0 || coupling.driven.index < 0) continue;
    for (const ir::Body& b : {coupling.driving, coupling.driven}) {
      // A prescribed body (the crank, its hub) moves as it must whatever
      // acts on it.
      if (ir::prescribed(m, b)) continue;
      for (const auto& [other, first] : held) {
        if (other != b) continue;
        const ir::Coupling& before = m.couplings[static_cast<std::size_t>(first)];
        c.diagnostics.report(
            Code::TwoDraggingClutches, coupling.location,
            named(coupling) + " and " + named(before) + " both act on `" + ir::nameOf(m, b) +
                "` with a Coulomb term (a clutch's `drag_torque`, a coupling's `friction`); the "
                "torque that holds a coupling's bodies together is found from the other "
                "torques on them, so only one such coupling may act on a body");
        c.diagnostics.note(before.location, "the other one");
      }
      held.push_back({b, static_cast<int>(k)});
    }
  }
  for (const ir::Rotor& rotor : m.rotors)
    if (rotor.pulley < 0)
      c.diagnostics.report(
          Code::RotorNotReached, rotor.location,
          "rotor `" + rotor.name + "` is not coupled to the belt: " +
              (rotor.prescribed
                   ? "the crank's hub turns the belt's crank pulley through a `coupling` (a "
                     "damper's rubber) or a `clutch` from it"
                   : "join it by a `coupling` or a `clutch` to a pulley, or to a rotor that is"));
}

}  // namespace beltc::elements::rotor
