// The registry of declaration kinds and what their checks share.
#include <algorithm>

#include "compiler/elements/element.hpp"
#include "compiler/timeseries.hpp"

namespace beltc::elements {

const std::vector<DeclarationKind>& declarationKinds() {
  static const std::vector<DeclarationKind> kinds = {
      {"belt", belt::check, slip::resolved, {{"belt", &belt::schema(), ""}}},
      {"pulley", pulley::check, pulley::resolved, {{"pulley", &pulley::schema(), ""}}},
      {"rotor", rotor::check, rotor::resolved, {{"rotor", &rotor::schema(), ""}}},
      {"coupling", coupling::checkSpring, nullptr, {{"coupling", &coupling::springSchema(), ""}}},
      {"clutch", coupling::checkClutch, nullptr, {{"clutch", &coupling::clutchSchema(), ""}}},
      {"tensioner",
       tensioner::check,
       tensioner::resolved,
       {{"tensioner", &tensioner::schema(), ""},
        {"tensioner.mechanical", &tensioner::schema(), "mechanical"},
        {"tensioner.hydraulic", &tensioner::schema(), "hydraulic"}}},
      {"excitation",
       excitation::check,
       excitation::resolved,
       {{"excitation", &excitation::schema(), ""},
        {"excitation.order", &excitation::orderSchema(), ""},
        {"excitation.timeseries", &seriesSchema(), ""}}},
      {"analysis", analysis::check, nullptr, {{"analysis", &analysis::schema(), ""}}},
      {"rig", rig::check, nullptr, {{"rig", &rig::schema(), ""}}},
  };
  return kinds;
}

PropertyReader CheckContext::read(const ast::Declaration& d, const ElementSchema& schema) const {
  return PropertyReader(describeDeclaration(d), propertiesOf(d), d.closeLocation, diagnostics,
                        schema);
}

void CheckContext::noBlocks(const ast::Declaration& d) {
  for (const ast::Block* b : blocksOf(d))
    diagnostics.report(Code::UnknownProperty, b->kindLocation,
                       describeDeclaration(d) + " has no block `" + b->kind + "`");
}

std::vector<PropertySchema> toleranceProperties(const char* relative, const char* absolute,
                                                const char* what) {
  return {
      {.key = "rtol",
       .sign = Bound::Sign::Positive,
       .fallback = relative,
       .meaning = std::string("relative tolerance ") + what + ", from 1e-14 to 0.1"},
      {.key = "atol",
       .sign = Bound::Sign::Positive,
       .least = 1e-15,
       .most = 1,
       .range = "an absolute tolerance",
       .fallback = absolute,
       .meaning = std::string("absolute tolerance ") + what},
  };
}

PropertySchema inertiaProperty(PropertySchema p) {
  p.unit = "kg*m^2";
  p.sign = Bound::Sign::Positive;
  p.least = 1e-7;
  p.most = 1e3;
  p.range = "the inertia of a pulley, a rotor or an arm";
  return p;
}

PropertySchema frictionCoefficientProperty(PropertySchema p) {
  p.sign = Bound::Sign::Positive;
  p.least = 0.05;
  p.most = 5;
  p.range = "a belt's friction coefficient";
  return p;
}

void CheckContext::readTolerances(PropertyReader& r, double& relative, double& absolute) {
  if (const auto rtol = r.quantity("rtol")) {
    if (*rtol >= 0.1 || *rtol < 1e-14)
      diagnostics.report(Code::OutOfRange, r.find("rtol")->value->location,
                         "`rtol` must lie between 1e-14 and 0.1");
    else
      relative = *rtol;
  }
  if (const auto atol = r.quantity("atol")) absolute = *atol;
}

bool CheckContext::listedTwice(const std::vector<double>& earlier, std::set<std::string>& labels,
                               double v, std::string (*label)(double), const ast::Quantity& item,
                               std::string_view what, std::string_view unit) {
  if (labels.insert(label(v)).second) return false;
  const bool exactly = std::find(earlier.begin(), earlier.end(), v) != earlier.end();
  diagnostics.report(
      Code::DuplicateProperty, item.location,
      std::string(what) + " " + writtenAs(item) + " is listed twice" +
          (exactly ? "" : " (to the 0.001 " + std::string(unit) + " of the result files' names)"));
  return true;
}

std::vector<const ast::Property*> propertiesOf(const ast::Declaration& d) {
  std::vector<const ast::Property*> properties;
  for (const ast::Member& m : d.members)
    if (const auto* p = std::get_if<ast::Property>(&m.kind)) properties.push_back(p);
  return properties;
}

std::vector<const ast::Property*> propertiesOf(const ast::Block& b) {
  std::vector<const ast::Property*> properties;
  for (const ast::Property& p : b.properties) properties.push_back(&p);
  return properties;
}

std::vector<const ast::Block*> blocksOf(const ast::Declaration& d) {
  std::vector<const ast::Block*> blocks;
  for (const ast::Member& m : d.members)
    if (const auto* b = std::get_if<ast::Block>(&m.kind)) blocks.push_back(b);
  return blocks;
}

std::string describeDeclaration(const ast::Declaration& d) {
  return d.kind + " `" + d.name + "`";
}

std::string withArticle(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string("aeiou").find(kind[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + kind;
}

}  // namespace beltc::elements
