// Belt slip by the capstan law (physics.md §6): which pulleys slip and at
// which friction coefficient, and what slip needs. Its equations:
// slip_equations.cpp; its kernels: runtime/slip.hpp.
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "compiler/elements/element.hpp"

namespace beltc::elements::slip {

void resolved(CheckContext& c) {
  ir::Model& m = c.model;
  const ir::Belt& belt = m.belt;
  // The belt's `slip` without what it needs: each lack said once.
  bool beltWithoutFriction = false, beltWithoutDamping = false;
  for (ir::Pulley& p : m.pulleys) {
    // Above 2 a coefficient is no belt's (as for the belt's own, belt.cpp).
    if (p.friction > 2)
      c.diagnostics.report(Code::ImplausibleFriction, p.frictionLocation,
                           "a friction coefficient of " + rt::formatShort(p.friction, 3) +
                               " is beyond any belt's (a ribbed belt's effective μ, wedge "
                               "included, is about 0.5 to 1)");
    const bool own = p.slip != ir::SlipModel::Unset;
    if (!own) {
      p.slip = belt.slip;
      p.slipLocation = belt.slipLocation;
    }
    const double beltFriction = p.side == ir::Side::Back ? belt.backFriction : belt.friction;
    p.slipFriction = p.friction > 0 ? p.friction : beltFriction;
    if (p.slip != ir::SlipModel::Capstan && p.slip != ir::SlipModel::Creep) continue;
    const std::string model = p.slip == ir::SlipModel::Creep ? "creep" : "capstan";
    const std::string where = own ? "its own `slip`" : "the belt's `slip = " + model + "`";
    if (!(p.slipFriction > 0)) {
      if (!own && beltWithoutFriction) continue;
      // (Creep too: gross slip takes over at the capstan limit.)
      c.diagnostics.report(Code::SlipWithoutFriction, p.slipLocation,
                           "pulley `" + p.name + "` slips by the capstan law (" + where +
                               ") but has no friction coefficient: give the belt's `friction` "
                               "(e.g. `friction = 0.8`) or the pulley's own");
      beltWithoutFriction = beltWithoutFriction || !own;
      continue;
    }
    // Eq. (6): with DA = 0 no span force depends on the slip rate, so eq.
    // (13) at equality cannot give it (docs/model.md, "Belt slip").
    if (!(belt.damping > 0) && belt.location.valid() && !(beltWithoutDamping && !own)) {
      c.diagnostics.report(Code::SlipWithoutDamping, p.slipLocation,
                           "pulley `" + p.name + "` slips by the capstan law (" + where +
                               "), which needs the belt's damping `DA` > 0: the slip rate is "
                               "what keeps the tension ratio at the limit through the spans' "
                               "damping, and with DA = 0 no span force depends on it");
      beltWithoutDamping = beltWithoutDamping || !own;
    }
  }
  // Creep is measured against belt at the installation strain: a pulley
  // that does not creep behaves as if its belt were at it, so creep on some
  // pulleys only gives speeds that are no drive's (docs/model.md, "Creep").
  std::string without;
  int others = 0;
  const ir::Pulley* creeping = nullptr;
  for (const ir::Pulley& p : m.pulleys) {
    if (p.slip == ir::SlipModel::Creep) {
      creeping = creeping ? creeping : &p;
    } else {
      without += (without.empty() ? "`" : ", `") + p.name + "`";
      ++others;
    }
  }
  if (creeping && !without.empty())
    c.diagnostics.report(
        Code::PartialCreep,
        creeping->slipLocation.valid() ? creeping->slipLocation : creeping->location,
        "pulley `" + creeping->name + "` creeps but " + without +
            (others == 1 ? " does not" : " do not") +
            ": creep is counted from the installation strain, and a "
            "pulley without it runs as if its belt were there, so the speeds "
            "between them are not the belt's creep; give the belt `slip = "
            "creep` instead");
}

}  // namespace beltc::elements::slip
