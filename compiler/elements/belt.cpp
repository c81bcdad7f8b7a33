// The belt: its stiffness, damping and mass per length, and the
// installation tension (physics.md §2). Its spans come from the route.
#include "compiler/elements/element.hpp"

namespace beltc::elements::belt {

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
           .example = "tension = 300 N",
           .meaning = "installation tension in the nominal layout"},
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
  belt.tension = r.required("tension").value_or(0);
  if (const auto direction = r.keyword("direction")) {
    belt.direction = *direction == 0 ? -1 : +1;
    belt.directionLocation = r.find("direction")->keyLocation;
  }
  c.noBlocks(d);
  r.finish();
}

}  // namespace beltc::elements::belt
