// Reading the properties of one declaration (or block) against what the
// checker expects: each reader call names a key, the dimension it needs and
// its admissible range, and reports what is wrong at the right place.
// finish() reports every key the declaration does not know, with a suggestion.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"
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
  const char* unit = "";     // the range as messages say it: SI value * scale in `unit`
  double scale = 1;
  const char* meaning = "";  // "a pulley's inertia"

  static const Bound Any, Positive, NonNegative;
  // This bound, limited to [least, most] (SI).
  Bound within(double least_, double most_, const char* unit_, double scale_,
               const char* meaning_) const {
    return {sign, least_, most_, unit_, scale_, meaning_};
  }
};
inline const Bound Bound::Any{};
inline const Bound Bound::Positive{Bound::Sign::Positive};
inline const Bound Bound::NonNegative{Bound::Sign::NonNegative};

// "`80 mm`" — a quantity as the user wrote it.
std::string writtenAs(const ast::Quantity& q);

// Converts a quantity to SI after checking its unit against `expected`.
// `fallbackUnit` (written after a vector or list) applies when the quantity
// has no unit of its own. `what` names the parameter in messages.
std::optional<double> toSI(const ast::Quantity& q, const Dimension& expected, std::string_view what,
                           Diagnostics& diagnostics, const ast::Unit* fallbackUnit = nullptr);

// Checks a bound on an SI value; reports at the quantity.
bool checkBound(double value, const Bound& bound, const ast::Quantity& q, std::string_view what,
                Diagnostics& diagnostics);

// Which quantity a table is over: `table(speed)`, `table(time)`, `table(angle)`.
enum class TableOver { Speed, Time, Angle };

class PropertyReader {
 public:
  // `keys` are all the keys this kind of declaration knows; finish() reports
  // every other key.
  PropertyReader(std::string owner, std::vector<const ast::Property*> properties,
                 Location ownerLocation, Diagnostics& diagnostics, std::vector<std::string> keys);

  // The property `key`, or null; marks the key as known. A key written twice
  // is reported once, at the second occurrence.
  const ast::Property* find(std::string_view key);
  bool has(std::string_view key) { return find(key) != nullptr; }
  // Reports that a required key is missing, at the owner's closing brace.
  void missing(std::string_view key, std::string_view hint);

  std::optional<double> quantity(std::string_view key, const Dimension& d,
                                 const Bound& bound = Bound::Any);
  std::optional<double> requiredQuantity(std::string_view key, const Dimension& d, const Bound& bound,
                                         std::string_view example);
  // A quantity in any of the given dimensions; `index` tells which one matched.
  std::optional<double> quantityOneOf(std::string_view key, const std::vector<Dimension>& dims,
                                      const Bound& bound, int& index);
  std::optional<ir::Vec2> vector(std::string_view key, const Dimension& d);
  // A name (an identifier value); reports other kinds of value.
  std::optional<ast::NameRef> name(std::string_view key);
  // One of the keywords; returns its index.
  std::optional<int> keyword(std::string_view key, const std::vector<std::string>& keywords);
  std::optional<std::string> string(std::string_view key);
  // A table over one of `allowed`; keys converted to SI and checked for order.
  std::optional<ir::Table> table(const ast::Property& p, const std::vector<TableOver>& allowed,
                                 const Dimension& valueDimension, const Bound& valueBound,
                                 TableOver& over);

  // Reports every property whose key is not one of the known keys.
  void finish();

  Diagnostics& diagnostics() { return diagnostics_; }
  const std::string& owner() const { return owner_; }
  Location ownerLocation() const { return ownerLocation_; }

  // The kind of value written, for "expects a table, found a name" messages.
  static std::string valueKind(const ast::Value& v);
  void wrongKind(const ast::Property& p, std::string_view expected);

 private:
  std::string owner_;
  std::vector<const ast::Property*> properties_;
  Location ownerLocation_;
  Diagnostics& diagnostics_;
  std::vector<std::string> known_;
  std::vector<std::string> reportedTwice_;
};

}  // namespace beltc
