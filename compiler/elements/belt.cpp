// The belt: its stiffness, damping and mass per length, and the
// installation tension (physics.md §2). Its spans come from the route.
#include <cmath>
#include <numbers>

#include "beltc/runtime/format.hpp"
#include "compiler/elements/element.hpp"

namespace beltc::elements::belt {

namespace {
PropertySchema length(const char* key, const char* meaning) {
  return {.key = key,
          .unit = "mm",
          .sign = Bound::Sign::Positive,
          .least = 0.05,
          .most = 20,
          .range = "a belt's length",
          .fallback = "—",
          .meaning = meaning};
}
}  // namespace

const ElementSchema& schema() {
  static const ElementSchema s{
      "belt",
      {
          {.key = "EA",
           .unit = "kN",
           .sign = Bound::Sign::Positive,
           .least = 100,
           .most = 1e8,
           .range = "a belt's longitudinal stiffness EA",
           .example = "EA = 120 kN",
           .meaning = "longitudinal stiffness, force per unit strain"},
          {.key = "DA",
           .unit = "N*s",
           .sign = Bound::Sign::NonNegative,
           .least = 0,
           .most = 1e6,
           .range = "a belt's damping per unit strain rate DA",
           .example = "DA = 15 N*s",
           .meaning = "damping, force per unit strain rate"},
          {.key = "mass",
           .unit = "kg/m",
           .sign = Bound::Sign::NonNegative,
           .least = 0,
           .most = 10,
           .range = "a belt's mass per length",
           .example = "mass = 0.1 kg/m",
           .meaning = "mass per length (the centrifugal part of the hub loads)"},
          {.key = "tension",
           .unit = "N",
           .sign = Bound::Sign::Positive,
           .least = 1,
           .most = 1e5,
           .range = "an installation tension",
           .fallback = "required, unless `length` or `effective_length`",
           .example = "tension = 300 N",
           .meaning = "installation tension in the nominal layout"},
          length("length",
                 "the belt's pitch length unstretched, instead of `tension`: the installation "
                 "tension follows from the layout, and the arms' equilibrium from their springs"),
          length("effective_length",
                 "the belt's effective length unstretched (as catalogues give it), instead of "
                 "`length`: the pitch length is L_e + 2π `pitch_offset`"),
          {.key = "pitch_offset",
           .unit = "mm",
           .sign = Bound::Sign::NonNegative,
           .least = 0,
           .most = 0.01,
           .range = "a belt's pitch offset",
           .fallback = "required with `effective_length`; else none",
           .meaning = "how far the pitch line (the cord) lies outside the effective line on an "
                      "inner pulley (about 0.8 to 1 mm for PK belts)"},
          frictionCoefficientProperty(
              {.key = "friction",
               .fallback = "none (no slip margins)",
               .example = "friction = 0.8",
               .meaning = "effective friction coefficient μ between belt and pulley, the wedge of "
                          "a ribbed belt included: the capstan limit e^{μβ} of the slip margins "
                          "(`beltc design`) and of belt slip (`slip`)"}),
          frictionCoefficientProperty(
              {.key = "back_friction",
               .fallback = "`friction` × sin 20° (no wedge)",
               .example = "back_friction = 0.3",
               .meaning = "friction coefficient of the belt's flat back, on back-side pulleys"}),
          {.key = "slip",
           .shape = ValueShape::Keyword,
           .fallback = "`none`",
           .meaning = "whether the pulleys slip on the belt: `capstan`, gross slip where the "
                      "tension ratio reaches the capstan limit (physics.md §6; needs `friction` "
                      "and `DA` > 0); `creep`, that and the creep of the extensible belt below "
                      "it (docs/model.md); `none`, the belt holds; a pulley's own `slip` "
                      "overrides it",
           .keywords = {"none", "capstan", "creep"}},
          {.key = "direction",
           .shape = ValueShape::Keyword,
           .fallback = "the sense the route closes in; clockwise where it closes both ways "
                       "(W612)",
           .meaning = "the belt's sense of travel along the route, seen from the side the "
                      "coordinates are drawn on (x right, y up)",
           .keywords = {"clockwise", "counterclockwise"}},
      }};
  return s;
}

namespace {

// The installation: the tension in the nominal layout, or the belt's length
// (pitch, or effective with the pitch offset), one of them; a second is an
// error at the second, with a note at the first.
void readInstallation(const ast::Declaration& d, PropertyReader& r, Diagnostics& diagnostics,
                      ir::Belt& belt) {
  const ast::Property* given =
      r.firstOf({"tension", "length", "effective_length"}, "set how the belt is installed");
  const ast::Property* offset = r.find("pitch_offset");
  if (offset) {
    belt.pitchOffset = r.quantity("pitch_offset");
    belt.pitchOffsetLocation = offset->keyLocation;
  }
  if (!given) {
    diagnostics.report(Code::MissingProperty, d.closeLocation,
                       "belt `" + d.name +
                           "` needs `tension` (the installation tension, e.g. `tension = 300 N`) "
                           "or its `length` (e.g. `length = 1889 mm`)");
    return;
  }
  const std::string& key = given->key;
  if (key == "tension") {
    belt.tension = r.quantity("tension").value_or(0);
    return;
  }
  belt.lengthLocation = given->keyLocation;
  if (key == "length") {
    belt.freeLength = r.quantity("length").value_or(0);
    return;
  }
  if (!offset) {
    diagnostics.report(Code::MissingProperty, given->keyLocation,
                       "an `effective_length` needs the belt's `pitch_offset` (e.g. "
                       "`pitch_offset = 0.9 mm`) to give the pitch length");
    return;
  }
  belt.freeLength = r.quantity("effective_length").value_or(0) +
                    2 * std::numbers::pi * belt.pitchOffset.value_or(0);
}

}  // namespace

void check(const ast::Declaration& d, CheckContext& c) {
  ir::Belt& belt = c.model.belt;
  if (belt.location.valid()) {
    c.diagnostics.report(Code::SecondDeclaration, d.nameLocation,
                         "a drive has one belt; `" + d.name + "` is a second one");
    c.diagnostics.note(belt.location, "the first belt is declared here");
    return;
  }
  PropertyReader r = c.read(d, schema());
  belt.name = d.name;
  belt.location = d.nameLocation;
  belt.stiffness = r.required("EA").value_or(0);
  belt.damping = r.required("DA").value_or(0);
  belt.massPerLength = r.required("mass").value_or(0);
  readInstallation(d, r, c.diagnostics, belt);
  // The back has no wedge: a ribbed belt's effective coefficient is mu /
  // sin(alpha / 2) of its 40 deg groove.
  constexpr double kHalfGroove = 20 * std::numbers::pi / 180;
  if (r.has("back_friction")) belt.backFriction = r.quantity("back_friction").value_or(0);
  if (r.has("friction")) {
    belt.friction = r.quantity("friction").value_or(0);
    if (!r.has("back_friction")) belt.backFriction = belt.friction * std::sin(kHalfGroove);
    // Above 2 a coefficient is no belt's (ribbed belts reach about 1 with
    // the wedge); a slip margin from it would flatter the drive.
    if (belt.friction > 2)
      c.diagnostics.report(Code::ImplausibleFriction, r.find("friction")->value->location,
                           "a friction coefficient of " + rt::formatShort(belt.friction, 3) +
                               " is beyond any belt's (a ribbed belt's effective μ, wedge "
                               "included, is about 0.5 to 1)");
  }
  if (const auto slip = r.keyword("slip")) {
    belt.slip = *slip == 0 ? ir::SlipModel::None
                : *slip == 1 ? ir::SlipModel::Capstan
                             : ir::SlipModel::Creep;
    belt.slipLocation = r.find("slip")->keyLocation;
  }
  if (const auto direction = r.keyword("direction")) {
    belt.direction = *direction == 0 ? -1 : +1;
    belt.directionLocation = r.find("direction")->keyLocation;
  }
  c.noBlocks(d);
  r.finish();
}

}  // namespace beltc::elements::belt
