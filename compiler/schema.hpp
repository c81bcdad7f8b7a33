// The properties of a kind of declaration, declared once: the key, the shape
// and unit of its value, the values that can be meant, its default, the
// example a message for a missing key gives and its meaning in one line. The
// property reader reads by it (dimension, bounds, unknown keys, the variant a
// key belongs to) and docs/language.md's property tables are printed from it
// (scripts/update-golden; a test checks them).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/units.hpp"

namespace beltc {

// What a value may be: its sign and, for a physical quantity, the range of
// values that can be meant (outside it a unit is wrong or a digit is
// missing: a pulley of 4.9e-324 kg*m^2 passed the checker and failed as "the
// Jacobian is singular").
struct Bound {
  enum class Sign { Any, Positive, NonNegative };
  Sign sign = Sign::Any;
  double least = -std::numeric_limits<double>::infinity();  // SI, inclusive
  double most = std::numeric_limits<double>::infinity();
  std::string unit;  // the range as messages say it: SI value * scale in `unit`
  double scale = 1;
  std::string meaning;  // "a pulley's inertia"

  static const Bound Any, Positive, NonNegative;
  // Whether a range beyond the sign is given.
  bool limited() const;
  // "0.1 and 1e5 kN" with `joint` " and "; numbers as one writes them (1e-7, not 1e-07).
  std::string rangeText(std::string_view joint) const;
};
inline const Bound Bound::Any{};
inline const Bound Bound::Positive = [] {
  Bound b;
  b.sign = Bound::Sign::Positive;
  return b;
}();
inline const Bound Bound::NonNegative = [] {
  Bound b;
  b.sign = Bound::Sign::NonNegative;
  return b;
}();

// How a property's value is written.
enum class ValueShape {
  Quantity,         // `80 mm`
  Point,            // `(x, y) mm`
  Name,             // the name of another declaration
  Keyword,          // one of the property's keywords
  QuantityOrTable,  // a quantity or a table over what the property's `tables` says
  QuantityOrList,   // one quantity or a list of them
  Limits,           // `[min, max] deg`
  Speeds,           // one speed, a list or a range
  Duration,         // engine cycles or a time
  Reference,        // `driven by E` (a key that names a declaration without `=`)
  Column,           // a CSV column's header, in double quotes
};

struct PropertySchema {
  const char* key = "";
  ValueShape shape = ValueShape::Quantity;
  // The unit the property's values are shown in, here, in the documentation
  // and in range messages; its dimension is the property's ("" is a plain
  // number).
  const char* unit = "";
  Bound::Sign sign = Bound::Sign::Any;
  // The values that can be meant (SI), and what a message calls the quantity.
  double least = -std::numeric_limits<double>::infinity();
  double most = std::numeric_limits<double>::infinity();
  const char* range = "";
  // The documentation's default column ("required", "`0`", "none").
  const char* fallback = "required";
  // What a message for a missing key suggests: "radius = 40 mm".
  const char* example = "";
  // The documentation's meaning column, one line.
  std::string meaning{};
  // Keyword: the choices, the default first. QuantityOrTable: the keys a
  // table may be over ("time", "angle", "speed").
  std::vector<std::string> keywords{};
  // The variant (of the declaration's `variantKey`) the key belongs to; "" for all.
  const char* variant = "";
  // What the documentation calls the value where its dimension has no name
  // ("contact damping" for N*m*s/rad^2); "" names the dimension.
  const char* noun = "";
  // Another quantity the value may be, as the documentation says it
  // ("a power (`kW`)": PropertyReader::eitherOf reads it).
  const char* orAlso = "";

  Dimension dimension() const;
  Bound bound() const;
};

struct ElementSchema {
  // "pulley", "`order N` block of an excitation": what the documentation calls it.
  std::string title;
  std::vector<PropertySchema> properties;
  // The key whose keywords name the declaration's variants ("type"), or "".
  std::string variantKey{};

  // The property `key`; an unknown key is the checker's bug (std::logic_error).
  const PropertySchema& operator[](std::string_view key) const;
  bool knows(std::string_view key) const;
  std::vector<std::string> keys() const;
  // The variants, the default first; empty without a variant key.
  std::vector<std::string> variants() const;
};

// The documentation's property table of one variant (or of the properties
// every variant has, for ""): | property | meaning | value | default |.
std::string propertyTable(const ElementSchema& schema, std::string_view variant);

// "a length (`mm`), > 0": the documentation's value column.
std::string valueText(const PropertySchema& p);

}  // namespace beltc
