// The couplings between two bodies (physics.md §5): a rotational
// spring-damper with an optional Coulomb friction (`coupling`: a decoupler's
// spring, a damper's rubber, a friction damper) and a one-way clutch
// (`clutch`: an overrunning alternator pulley). Each joins a
// driving and a driven body, pulleys or rotors; a decoupler is a clutch and a
// coupling in series, with the hub between them a rotor.
#include <cmath>

#include "compiler/elements/element.hpp"

namespace beltc::elements::coupling {

namespace {

std::vector<PropertySchema> bodies(const char* driving, const char* driven) {
  return {
      {.key = "from",
       .shape = ValueShape::Name,
       .example = "from = Alternator",
       .meaning = driving},
      {.key = "to",
       .shape = ValueShape::Name,
       .example = "to = AlternatorRotor",
       .meaning = driven},
  };
}

ElementSchema withBodies(std::string title, const char* driving, const char* driven,
                         std::vector<PropertySchema> own) {
  ElementSchema s{std::move(title), bodies(driving, driven)};
  for (PropertySchema& p : own) s.properties.push_back(std::move(p));
  return s;
}

// The two bodies, resolved once every declaration is read: distinct, not two
// pulleys of the belt, and (a clutch) a driven body that is free.
void readBodies(const ast::Declaration& d, PropertyReader& r, CheckContext& c, std::size_t index,
                bool clutch) {
  const auto driving = r.name("from");
  const auto driven = r.name("to");
  if (!driving) r.missing("from");
  if (!driven) r.missing("to");
  if (!driving || !driven) return;
  const auto body = [](int kind, int i) {
    return ir::Body{kind == 0 ? ir::Body::Kind::Pulley : ir::Body::Kind::Rotor, i};
  };
  c.referToOneOf({"pulley", "rotor"}, *driving, [&c, index, body](int kind, int i) {
    c.model.couplings[index].driving = body(kind, i);
  });
  c.referToOneOf(
      {"pulley", "rotor"}, *driven,
      [&c, index, body, clutch, name = d.name, location = driven->location,
       drivingName = driving->name](int kind, int i) {
        ir::Coupling& k = c.model.couplings[index];
        const ir::Body b = body(kind, i);
        const char* what = k.keyword();
        if (b == k.driving) {
          c.diagnostics.report(Code::CouplesOneBody, location,
                               std::string(what) + " `" + name + "` joins `" + drivingName +
                                   "` to itself; `from` and `to` are two bodies");
          return;
        }
        if (b.kind == ir::Body::Kind::Pulley && k.driving.kind == ir::Body::Kind::Pulley &&
            k.driving.index >= 0) {
          c.diagnostics.report(
              Code::CouplesTwoPulleys, location,
              std::string(what) + " `" + name + "` joins two pulleys of the belt, `" + drivingName +
                  "` and `" + c.model.pulleys[static_cast<std::size_t>(i)].name +
                  "`, which the belt turns already; a coupling joins a pulley to a rotor or two "
                  "rotors");
          return;
        }
        // A coupling's friction, stuck, holds its driven body to the driving
        // one: the crank (or its hub) cannot be that body (give it as `from`).
        if ((clutch || k.friction > 0) && ir::prescribed(c.model, b)) {
          c.diagnostics.report(
              Code::DrivenBodyPrescribed, location,
              std::string(what) + " `" + name + "` drives `" + ir::nameOf(c.model, b) +
                  "`, whose rotation is prescribed; " +
                  (clutch ? "a clutch's driven body turns freely (it can overrun)"
                          : "a coupling with friction holds its driven body to its driving one "
                            "(give the prescribed body as `from`)"));
          return;
        }
        k.driven = b;
      });
}

}  // namespace

const ElementSchema& springSchema() {
  static const ElementSchema s = withBodies(
      "coupling", "the body that drives it (a pulley or a rotor)",
      "the body it drives; its torque M = M0 + k Δθ + d Δω acts on the driven body (Δ: driving "
      "less driven) and against the driving one",
      {
          {.key = "rate",
           .unit = "N*m/rad",
           .sign = Bound::Sign::Positive,
           .least = 1e-6,
           .most = 1e9,
           .range = "a rotational spring rate",
           .example = "rate = 150 N*m/rad",
           .meaning = "torsional rate k"},
          {.key = "damping",
           .unit = "N*m*s/rad",
           .sign = Bound::Sign::NonNegative,
           .most = 1e6,
           .range = "a rotational damping",
           .fallback = "`0`",
           .meaning = "viscous damping d in the relative speed",
           .noun = "rotational damping"},
          {.key = "preload",
           .unit = "N*m",
           .least = -1e4,
           .most = 1e4,
           .range = "a preload torque",
           .fallback = "`0`",
           .meaning = "torque M0 at the assembled position (zero relative rotation)"},
          {.key = "friction",
           .unit = "N*m",
           .sign = Bound::Sign::NonNegative,
           .most = 1e4,
           .range = "a friction torque",
           .fallback = "`0`",
           .meaning = "Coulomb friction M_f beside the spring, with stick-slip: stuck, it "
                      "passes what keeps the bodies together up to M_f; sliding, M_f against "
                      "the sliding"},
      });
  return s;
}

const ElementSchema& clutchSchema() {
  static const ElementSchema s = withBodies(
      "clutch", "the body that drives it (the belt pulley of an overrunning alternator pulley)",
      "the body it drives while engaged and lets overrun otherwise (the alternator's rotor); not "
      "prescribed",
      {
          {.key = "stiffness",
           .sign = Bound::Sign::Positive,
           .example = "stiffness = 2000 N*m/rad^1.5",
           .meaning = "c of the engaged torque M = c ψ^e, ψ the wind-up",
           .noun = "a torque per rad^e, in `N*m/rad^e`"},
          {.key = "exponent",
           .sign = Bound::Sign::Positive,
           .least = 1,
           .most = 4,
           .range = "an exponent of the engaged stiffness",
           .example = "exponent = 1.5",
           .meaning = "e of M = c ψ^e, a multiple of 1/6 (that the unit of `stiffness` can be "
                      "written)"},
          {.key = "drag",
           .unit = "N*m*s/rad",
           .sign = Bound::Sign::NonNegative,
           .most = 1e3,
           .range = "a viscous drag",
           .fallback = "`0`",
           .meaning = "viscous drag in the relative speed; acts always",
           .noun = "rotational damping"},
          {.key = "drag_torque",
           .unit = "N*m",
           .sign = Bound::Sign::NonNegative,
           .most = 1e3,
           .range = "a drag torque",
           .fallback = "`0`",
           .meaning = "Coulomb drag while free-wheeling, against the overrun; it holds the races "
                      "together while it suffices"},
      });
  return s;
}

void checkSpring(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, springSchema());
  const std::size_t index = c.model.couplings.size();
  ir::Coupling k;
  k.name = d.name;
  k.location = d.nameLocation;
  k.kind = ir::Coupling::Kind::Spring;
  readBodies(d, r, c, index, false);
  k.rate = r.required("rate").value_or(1);
  k.damping = r.quantity("damping").value_or(0);
  k.preload = r.quantity("preload").value_or(0);
  k.friction = r.quantity("friction").value_or(0);
  c.noBlocks(d);
  r.finish();
  c.model.couplings.push_back(std::move(k));
}

void checkClutch(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, clutchSchema());
  const std::size_t index = c.model.couplings.size();
  ir::Coupling k;
  k.name = d.name;
  k.location = d.nameLocation;
  k.kind = ir::Coupling::Kind::OneWayClutch;
  readBodies(d, r, c, index, true);
  k.exponent = r.required("exponent").value_or(1.5);
  const double sixths = k.exponent * Dimension::kDenominator;
  if (std::abs(sixths - std::round(sixths)) > 1e-9) {
    c.diagnostics.report(Code::OutOfRange, r.find("exponent")->value->location,
                         "the exponent of clutch `" + d.name +
                             "` must be a multiple of 1/6, that the unit of its stiffness, "
                             "N*m/rad^e, can be written (1.5, 1.6667, 2)");
  } else if (r.has("stiffness")) {
    const Dimension perRad =
        dim::torque() / dim::angle().power(static_cast<int>(std::round(sixths)));
    k.stiffness = r.quantityOf("stiffness", perRad).value_or(1);
  }
  if (!r.has("stiffness")) r.missing("stiffness");
  k.dragViscous = r.quantity("drag").value_or(0);
  k.dragCoulomb = r.quantity("drag_torque").value_or(0);
  c.noBlocks(d);
  r.finish();
  c.model.couplings.push_back(std::move(k));
}

}  // namespace beltc::elements::coupling
