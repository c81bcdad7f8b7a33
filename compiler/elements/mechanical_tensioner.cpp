// The mechanical tensioner's own part: a torsion spring and dry (Coulomb)
// friction on the arm, possibly different loading and unloading (physics.md §3).
#include "compiler/elements/element.hpp"

namespace beltc::elements::tensioner {

const std::vector<PropertySchema>& mechanicalProperties() {
  static const std::vector<PropertySchema> properties = {
      {.key = "spring_rate",
       .unit = "N*m/rad",
       .sign = Bound::Sign::NonNegative,
       .least = 0,
       .most = 1e6,
       .range = "a tensioner spring's rate",
       .example = "spring_rate = 25 N*m/rad",
       .meaning = "torsion spring rate",
       .variant = "mechanical"},
      {.key = "spring_torque",
       .unit = "N*m",
       .least = -1e4,
       .most = 1e4,
       .range = "a tensioner spring's torque",
       .fallback = "required, or `preload_angle` or `free_arm_torque`",
       .example = "spring_torque = 36 N*m",
       .meaning = "spring torque at the nominal angle, into the belt",
       .variant = "mechanical"},
      {.key = "preload_angle",
       .unit = "deg",
       .fallback = "—",
       .meaning = "the spring's wind-up at the nominal angle, instead of `spring_torque` "
                  "(torque = rate × angle)",
       .variant = "mechanical"},
      {.key = "free_arm_torque",
       .unit = "N*m",
       .least = -1e4,
       .most = 1e4,
       .range = "a tensioner spring's torque",
       .fallback = "—",
       .example = "free_arm_torque = 20 N*m",
       .meaning = "spring torque at the free arm (its preload, into the belt), instead of "
                  "`spring_torque`: at the nominal angle it is this plus the rate times the "
                  "turn from the free arm",
       .variant = "mechanical"},
      {.key = "friction",
       .unit = "N*m",
       .sign = Bound::Sign::NonNegative,
       .fallback = "`0`",
       .meaning = "Coulomb friction torque, the same both ways; 0: the arm slides freely (no "
                  "stick-slip)",
       .variant = "mechanical"},
      {.key = "friction_loading",
       .unit = "N*m",
       .sign = Bound::Sign::NonNegative,
       .fallback = "—",
       .example = "friction_loading = 4 N*m",
       .meaning = "friction while the arm moves out of the belt (winding the spring up), "
                  "with `friction_unloading` instead of `friction`: asymmetric damping",
       .variant = "mechanical"},
      {.key = "friction_unloading",
       .unit = "N*m",
       .sign = Bound::Sign::NonNegative,
       .fallback = "—",
       .example = "friction_unloading = 2 N*m",
       .meaning = "friction while the arm moves into the belt",
       .variant = "mechanical"},
  };
  return properties;
}

void checkMechanical(PropertyReader& r, ir::Tensioner& t) {
  Diagnostics& diagnostics = r.diagnostics();
  ir::TorsionSpring& spring = t.type.emplace<ir::TorsionSpring>();
  spring.rate = r.required("spring_rate").value_or(0);
  const ast::Property* torque = r.find("spring_torque");
  const ast::Property* preload = r.find("preload_angle");
  const ast::Property* atFreeArm = r.find("free_arm_torque");
  if ((torque != nullptr) + (preload != nullptr) + (atFreeArm != nullptr) > 1) {
    diagnostics.report(Code::ConflictingProperties, (atFreeArm ? atFreeArm : preload)->keyLocation,
                       "give the spring's `spring_torque` at the nominal angle, its "
                       "`preload_angle` or its `free_arm_torque`, one of them");
  } else if (atFreeArm) {
    spring.torqueAtFreeArm = r.quantity("free_arm_torque");
    t.springLocation = atFreeArm->keyLocation;
    if (!r.has("free_arm"))
      diagnostics.report(Code::MissingProperty, atFreeArm->keyLocation,
                         "a `free_arm_torque` needs the arm's `free_arm` angle (and its "
                         "`load_stop`), where the spring has it");
  } else if (torque) {
    spring.torque = r.quantity("spring_torque").value_or(0);
    t.springLocation = torque->keyLocation;
  } else if (preload) {
    spring.torque = spring.rate * r.quantity("preload_angle").value_or(0);
    t.springLocation = preload->keyLocation;
  } else {
    r.missing("spring_torque");
  }
  const ast::Property* both = r.find("friction");
  const ast::Property* loading = r.find("friction_loading");
  const ast::Property* unloading = r.find("friction_unloading");
  if (both && (loading || unloading)) {
    diagnostics.report(Code::ConflictingProperties, (loading ? loading : unloading)->keyLocation,
                       "give `friction` (the same both ways) or `friction_loading` and "
                       "`friction_unloading`, not both");
  } else if (both) {
    spring.frictionLoading = spring.frictionUnloading = r.quantity("friction").value_or(0);
  } else if (loading || unloading) {
    if (!loading) r.missing("friction_loading");
    if (!unloading) r.missing("friction_unloading");
    spring.frictionLoading = r.quantity("friction_loading").value_or(0);
    spring.frictionUnloading = r.quantity("friction_unloading").value_or(0);
  }
}

}  // namespace beltc::elements::tensioner
