// The hydraulic tensioner's own part: a strut from a point on the arm to a
// fixed anchor, a preloaded spring and an oil damper behind a check valve
// (physics.md §4, eqs. 11-12).
#include "compiler/elements/element.hpp"

namespace beltc::elements::tensioner {

const std::vector<PropertySchema>& hydraulicProperties() {
  static const std::vector<PropertySchema> properties = {
      {.key = "strut_attachment",
       .unit = "mm",
       .sign = Bound::Sign::Positive,
       .least = 1e-3,
       .most = 1,
       .range = "a strut attachment's lever",
       .example = "strut_attachment = 60 mm",
       .meaning = "distance along the arm, from the pivot, of the strut's joint",
       .variant = "hydraulic"},
      {.key = "strut_anchor",
       .shape = ValueShape::Point,
       .unit = "mm",
       .example = "strut_anchor = (50, 160) mm",
       .meaning = "the strut's fixed end",
       .variant = "hydraulic"},
      {.key = "strut_preload",
       .unit = "N",
       .least = -1e6,
       .most = 1e6,
       .range = "a strut's preload",
       .example = "strut_preload = 400 N",
       .meaning = "the strut spring's force at the nominal length, pushing apart",
       .variant = "hydraulic"},
      {.key = "strut_rate",
       .unit = "N/mm",
       .sign = Bound::Sign::NonNegative,
       .least = 0,
       .most = 1e10,
       .range = "a strut spring's rate",
       .example = "strut_rate = 15 N/mm",
       .meaning = "the strut spring's rate",
       .variant = "hydraulic"},
      {.key = "oil_stiffness",
       .unit = "N/mm",
       .sign = Bound::Sign::Positive,
       .least = 1,
       .most = 1e10,
       .range = "an oil stiffness",
       .example = "oil_stiffness = 2000 N/mm",
       .meaning = "c: the oil's and the housing's stiffness, in series with the damper",
       .variant = "hydraulic"},
      {.key = "oil_damping",
       .unit = "N*s/mm",
       .sign = Bound::Sign::Positive,
       .least = 1e-3,
       .most = 1e9,
       .range = "an oil damping",
       .example = "oil_damping = 8 N*s/mm",
       .meaning = "d: the damper, acting in contraction only (check valve)",
       .variant = "hydraulic",
       .noun = "damping, force per speed"},
  };
  return properties;
}

void checkHydraulic(PropertyReader& r, ir::Tensioner& t) {
  ir::HydraulicStrut& strut = t.type.emplace<ir::HydraulicStrut>();
  strut.attachment = r.required("strut_attachment").value_or(1);
  if (!r.has("strut_anchor")) r.missing("strut_anchor");
  if (const auto anchor = r.vector("strut_anchor")) strut.anchor = *anchor;
  strut.preload = r.required("strut_preload").value_or(0);
  if (const ast::Property* p = r.find("strut_preload")) t.springLocation = p->keyLocation;
  strut.rate = r.required("strut_rate").value_or(0);
  strut.oilStiffness = r.required("oil_stiffness").value_or(1);
  strut.oilDamping = r.required("oil_damping").value_or(1);
}

}  // namespace beltc::elements::tensioner
