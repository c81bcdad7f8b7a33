#include "compiler/schema.hpp"

#include <cmath>
#include <stdexcept>

#include "beltc/runtime/format.hpp"

namespace beltc {

bool Bound::limited() const {
  return std::isfinite(least) || std::isfinite(most);
}

std::string Bound::rangeText(std::string_view joint) const {
  // 1e-7 and 1000, as one would write them (not 1e-07 and 1e+03).
  const auto told = [&](double v) {
    std::string text = rt::roundTrip(v * scale);
    const std::size_t e = text.find('e');
    if (e != std::string::npos) {
      std::string exponent = text.substr(e + 1);
      const bool negative = exponent[0] == '-';
      exponent.erase(0, exponent.find_first_not_of("+-0"));
      text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
    }
    return text;
  };
  return told(least) + std::string(joint) + told(most) + (unit.empty() ? "" : " " + unit);
}

namespace {

// The unit's scale and dimension; a schema's unit that is not one is the
// schema's bug.
UnitScale unitOf(const char* unit) {
  if (*unit == '\0') return UnitScale{1.0, Dimension{}};
  const auto factors = splitUnitText(unit);
  const UnitResult result = factors ? evaluateUnit(*factors) : UnitResult{};
  if (!result.scale)
    throw std::logic_error(std::string("schema unit `") + unit + "` is not a unit");
  return *result.scale;
}

// "length", "moment of inertia": the dimension's name without its article.
std::string noun(const Dimension& d) {
  std::string text = describeFound(d);
  for (const char* article : {"a ", "an "})
    if (text.rfind(article, 0) == 0) return text.substr(std::string(article).size());
  return text;
}

std::string signText(Bound::Sign sign) {
  return sign == Bound::Sign::Positive ? ", > 0" : sign == Bound::Sign::NonNegative ? ", ≥ 0" : "";
}

std::string choices(const std::vector<std::string>& words, const char* prefix, const char* suffix) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i)
    text += std::string(i == 0                  ? ""
                        : i + 1 == words.size() ? " or "
                                                : ", ") +
            "`" + prefix + words[i] + suffix + "`";
  return text;
}

}  // namespace

Dimension PropertySchema::dimension() const {
  return unitOf(unit).dimension;
}

Bound PropertySchema::bound() const {
  return Bound{sign, least, most, unit, 1.0 / unitOf(unit).factor, range};
}

const PropertySchema& ElementSchema::operator[](std::string_view key) const {
  for (const PropertySchema& p : properties)
    if (key == p.key) return p;
  throw std::logic_error("the schema of " + title + " has no key `" + std::string(key) + "`");
}

bool ElementSchema::knows(std::string_view key) const {
  for (const PropertySchema& p : properties)
    if (key == p.key) return true;
  return false;
}

std::vector<std::string> ElementSchema::keys() const {
  std::vector<std::string> keys;
  for (const PropertySchema& p : properties) keys.emplace_back(p.key);
  return keys;
}

std::vector<std::string> ElementSchema::variants() const {
  if (variantKey.empty()) return {};
  return (*this)[variantKey].keywords;
}

std::string valueText(const PropertySchema& p) {
  const std::string quantity = (*p.noun ? std::string(p.noun) : noun(p.dimension())) +
                               (*p.unit ? std::string(" (`") + p.unit + "`)" : "");
  switch (p.shape) {
    case ValueShape::Quantity:
      return quantity + signText(p.sign);
    case ValueShape::Point:
      return "point, " + quantity;
    case ValueShape::Name:
      return "name";
    case ValueShape::Keyword:
      return choices(p.keywords, "", "");
    case ValueShape::QuantityOrTable:
      return quantity + signText(p.sign) + (*p.orAlso ? std::string(", ") + p.orAlso : "") +
             ", or " + choices(p.keywords, "table(", ")");
    case ValueShape::QuantityOrList:
      return quantity + signText(p.sign) + ", or a list";
    case ValueShape::Limits:
      return "`[min, max]`, " + quantity;
    case ValueShape::Speeds:
      return quantity + signText(p.sign) + ": one, a list or a range";
    case ValueShape::Duration:
      return "engine cycles or a time" + signText(p.sign);
    case ValueShape::Reference:
      return "name, or nothing";
    case ValueShape::Column:
      return "column header, in double quotes";
  }
  return "";
}

std::string propertyTable(const ElementSchema& schema, std::string_view variant) {
  std::string text = "| property | meaning | value | default |\n|---|---|---|---|\n";
  for (const PropertySchema& p : schema.properties) {
    if (variant != p.variant) continue;
    text += std::string("| `") + p.key + "` | " + p.meaning + " | " + valueText(p) + " | " +
            p.fallback + " |\n";
  }
  return text;
}

}  // namespace beltc
