// A tensioner: an arm turning about a fixed pivot and carrying a pulley
// (physics.md §3), with optional end stops; its variants, `type =
// mechanical` and `type = hydraulic`, add their own properties
// (mechanical_tensioner.cpp, hydraulic_tensioner.cpp).
#include <cmath>

#include "compiler/elements/element.hpp"

namespace beltc::elements::tensioner {

namespace {

std::vector<PropertySchema> armProperties() {
  return {
      {.key = "type",
       .shape = ValueShape::Keyword,
       .fallback = "`mechanical`",
       .meaning = "`mechanical`: torsion spring and dry friction; `hydraulic`: a strut with "
                  "an oil damper",
       .keywords = {"mechanical", "hydraulic"}},
      {.key = "pivot",
       .shape = ValueShape::Point,
       .unit = "mm",
       .example = "pivot = (-50, 200) mm",
       .meaning = "the fixed pivot"},
      {.key = "arm",
       .unit = "mm",
       .sign = Bound::Sign::Positive,
       .least = 1e-3,
       .most = 1,
       .range = "a tensioner arm's length",
       .example = "arm = 80 mm",
       .meaning = "pivot to pulley centre"},
      {.key = "angle",
       .unit = "deg",
       .example = "angle = -90 deg",
       .meaning = "nominal arm angle, pivot to pulley, counter-clockwise from the x axis"},
      inertiaProperty({.key = "inertia",
                       .example = "inertia = 1.5e-4 kg*m^2",
                       .meaning = "the arm's moment of inertia about the pivot"}),
      {.key = "pulley_mass",
       .unit = "kg",
       .sign = Bound::Sign::NonNegative,
       .least = 0,
       .most = 100,
       .range = "a pulley's mass",
       .fallback = "`0`",
       .meaning = "mass of the pulley on the arm (adds m L² to the inertia; the pulley's own "
                  "rotation has its `inertia`)"},
      {.key = "locked",
       .shape = ValueShape::Keyword,
       .fallback = "`false`",
       .meaning = "`true`: the arm is held at its nominal angle, its pulley turning on a fixed "
                  "centre there (the drive with a fixed idler instead, without rewriting it)",
       .keywords = {"false", "true"}},
      {.key = "stops",
       .shape = ValueShape::Limits,
       .unit = "deg",
       .fallback = "none",
       .meaning = "lower and upper arm angle; the nominal angle lies between"},
      {.key = "free_arm",
       .unit = "deg",
       .fallback = "—",
       .meaning = "the arm's angle without a belt, where its spring turns it to (a stop), with "
                  "`load_stop` instead of `stops` (a catalogue's form); it lies into the belt "
                  "from the nominal angle"},
      {.key = "load_stop",
       .unit = "deg",
       .fallback = "—",
       .meaning = "the stop out of the belt, with `free_arm`"},
      {.key = "stop_stiffness",
       .unit = "N*m/rad",
       .sign = Bound::Sign::Positive,
       .least = 1,
       .most = 1e9,
       .range = "an end stop's stiffness",
       .fallback = "`1e4 N*m/rad`",
       .meaning = "contact stiffness of the stops"},
      {.key = "stop_damping",
       .unit = "N*m*s/rad^2",
       .sign = Bound::Sign::NonNegative,
       .least = 0,
       .most = 1e9,
       .range = "an end stop's damping",
       .fallback = "`300 N*m*s/rad^2`",
       .meaning = "Hunt–Crossley contact damping: torque per rad of penetration per rad/s",
       .noun = "contact damping"},
  };
}

// The stops in catalogue form: the free arm and the load stop, both or
// neither, and not beside `stops`.
bool catalogueStops(PropertyReader& r, ir::Tensioner& t, Diagnostics& diagnostics, double& low,
                    double& high, Location& location) {
  const ast::Property* freeArm = r.find("free_arm");
  const ast::Property* loadStop = r.find("load_stop");
  if (const ast::Property* stops = r.find("stops")) {
    const ast::Property* other = freeArm ? freeArm : loadStop;
    diagnostics.report(Code::ConflictingProperties, other->keyLocation,
                       "`" + other->key +
                           "` and `stops` both give the arm's stops; give "
                           "`stops` or `free_arm` and `load_stop`");
    diagnostics.note(stops->keyLocation, "given here");
    return false;
  }
  if (!freeArm || !loadStop) {
    r.missing(freeArm ? "load_stop" : "free_arm");
    return false;
  }
  const auto free = r.quantity("free_arm");
  const auto load = r.quantity("load_stop");
  if (!free || !load) return false;
  if (*free == *load) {
    diagnostics.report(Code::OutOfRange, loadStop->value->location,
                       "the load stop is where the free arm is: the arm could not turn");
    return false;
  }
  t.freeArm = *free;
  low = std::min(*free, *load);
  high = std::max(*free, *load);
  location = freeArm->value->location;
  return true;
}

// The stops as `stops = [min, max] deg`.
bool listedStops(PropertyReader& r, const ast::Property& stops, Diagnostics& diagnostics,
                 double& low, double& high, Location& location) {
  const auto* list = stops.value ? std::get_if<ast::ListValue>(&stops.value->kind) : nullptr;
  if (!list || list->items.size() != 2) {
    r.wrongKind(stops, "the two limits of the arm angle, e.g. `[-120, -60] deg`");
    return false;
  }
  const Dimension angle = r.schema("stops").dimension();
  const auto first = toSI(list->items[0], angle, "`stops`", diagnostics, &list->unit);
  const auto second = toSI(list->items[1], angle, "`stops`", diagnostics, &list->unit);
  if (!first || !second) return false;
  if (!(*first < *second)) {
    diagnostics.report(Code::OutOfRange, stops.value->location,
                       "the first stop is the lower arm angle: it must be below the second");
    return false;
  }
  low = *first;
  high = *second;
  location = stops.value->location;
  return true;
}

void checkStops(PropertyReader& r, ir::Tensioner& t, Diagnostics& diagnostics) {
  double low = 0, high = 0;
  Location location;
  bool given = false;
  if (r.has("free_arm") || r.has("load_stop")) {
    given = catalogueStops(r, t, diagnostics, low, high, location);
  } else if (const ast::Property* stops = r.find("stops")) {
    given = listedStops(r, *stops, diagnostics, low, high, location);
  } else {
    for (const char* key : {"stop_stiffness", "stop_damping"})
      if (const ast::Property* p = r.find(key))
        diagnostics.report(Code::ConflictingProperties, p->keyLocation,
                           "`" + std::string(key) +
                               "` without `stops = [min, max] deg` (or `free_arm` and "
                               "`load_stop`)");
  }
  if (!given) return;
  ir::EndStops& s = t.stops.emplace();
  s.location = location;
  s.min = low;
  s.max = high;
  s.stiffness = r.quantity("stop_stiffness").value_or(1e4);
  // Hunt-Crossley damping: torque per rad of penetration per rad/s. The
  // default damps an impact at 1 deg penetration like 5 N*m*s/rad would.
  s.damping = r.quantity("stop_damping").value_or(300);
  if (t.nominalAngle < s.min || t.nominalAngle > s.max) {
    diagnostics.report(Code::OutOfRange, location,
                       t.freeArm ? "the nominal arm angle lies outside the free arm and the load "
                                   "stop"
                                 : "the nominal arm angle lies outside the stops");
    if (const ast::Property* a = r.find("angle"))
      diagnostics.note(a->keyLocation, "the nominal angle");
  }
}

}  // namespace

const ElementSchema& schema() {
  static const ElementSchema s = [] {
    ElementSchema schema{"tensioner", armProperties(), "type"};
    for (const auto* variant : {&mechanicalProperties(), &hydraulicProperties()})
      schema.properties.insert(schema.properties.end(), variant->begin(), variant->end());
    return schema;
  }();
  return s;
}

void check(const ast::Declaration& d, CheckContext& c) {
  if (!c.firstDefinition(d)) return;
  PropertyReader r = c.read(d, schema());
  ir::Tensioner t;
  t.name = d.name;
  t.location = d.nameLocation;
  // The variant, in the order of the schema's `type` keywords.
  const auto kind = static_cast<std::size_t>(r.keyword("type").value_or(0));
  if (!r.has("pivot")) r.missing("pivot");
  if (const auto pivot = r.vector("pivot")) t.pivot = *pivot;
  t.armLength = r.required("arm").value_or(1);
  t.nominalAngle = r.required("angle").value_or(0);
  t.armInertia = r.required("inertia").value_or(1);
  t.pulleyMass = r.quantity("pulley_mass").value_or(0);
  t.locked = r.keyword("locked").value_or(0) == 1;
  checkStops(r, t, c.diagnostics);
  // A key of another variant: said with the variant it belongs to.
  const std::vector<std::string> variants = schema().variants();
  const std::string& variant = variants[kind];
  for (const PropertySchema& p : schema().properties) {
    if (*p.variant == '\0' || p.variant == variant) continue;
    if (const ast::Property* given = r.find(p.key))
      c.diagnostics.report(
          Code::ConflictingProperties, given->keyLocation,
          "`" + std::string(p.key) + "` belongs to a " + p.variant + " tensioner; `" + d.name +
              "` is " + variant +
              (variant == variants.front()
                   ? " (`type = " + std::string(p.variant) + "` makes it " + p.variant + ")"
                   : std::string()));
  }
  if (kind == 0)
    checkMechanical(r, t);
  else
    checkHydraulic(r, t);
  c.noBlocks(d);
  r.finish();
  c.model.tensioners.push_back(std::move(t));
}

// Every tensioner of a drive carries a pulley. A locked arm holds its
// pulley at the nominal position (where its `on` placed it): the pulley
// turns on a fixed centre there and the tensioner leaves the model, whose
// indices of the others move up (a rig cannot test a locked arm: rig.cpp).
void resolved(CheckContext& c) {
  ir::Model& m = c.model;
  for (const ir::Tensioner& t : m.tensioners) {
    if (t.pulley >= 0) continue;
    c.diagnostics.report(
        Code::MissingProperty, t.location,
        "tensioner `" + t.name + "` carries no pulley; give one pulley `on = " + t.name + "`");
  }
  std::vector<int> index(m.tensioners.size(), -1);
  std::vector<ir::Tensioner> moving;
  for (std::size_t i = 0; i < m.tensioners.size(); ++i) {
    ir::Tensioner& t = m.tensioners[i];
    if (!t.locked) {
      index[i] = static_cast<int>(moving.size());
      moving.push_back(std::move(t));
      continue;
    }
    if (t.pulley >= 0) {
      ir::Pulley& p = m.pulleys[static_cast<std::size_t>(t.pulley)];
      p.tensioner = -1;
      p.lockedArm = t.name;
    }
  }
  m.tensioners = std::move(moving);
  for (ir::Pulley& p : m.pulleys)
    if (p.tensioner >= 0) p.tensioner = index[static_cast<std::size_t>(p.tensioner)];
  for (ir::Rig& rig : m.rigs)
    if (rig.tensioner >= 0) rig.tensioner = index[static_cast<std::size_t>(rig.tensioner)];
}

}  // namespace beltc::elements::tensioner
