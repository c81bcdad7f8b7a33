// Reading the properties of one declaration (or block) against what the
// checker expects: each reader call names a key, the dimension it needs and
// its admissible range, and reports what is wrong at the right place.
// finish() reports every key the declaration does not know, with a suggestion.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"
#include "compiler/schema.hpp"
#include "compiler/units.hpp"

namespace beltc {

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

// Which quantity a table is over: `table(speed)`, `table(time)`,
// `table(angle)`, `table(engine)` (the operating point's engine speed).
enum class TableOver { Speed, Time, Angle, Engine };

class PropertyReader {
 public:
  // Reads `properties` against `schema`; finish() reports every key the
  // schema does not know.
  PropertyReader(std::string owner, std::vector<const ast::Property*> properties,
                 Location ownerLocation, Diagnostics& diagnostics, const ElementSchema& schema);

  // The property `key`, or null. A key written twice is reported once, at the
  // second occurrence.
  const ast::Property* find(std::string_view key);
  bool has(std::string_view key) { return find(key) != nullptr; }
  // Reports that a required key is missing, at the owner's closing brace,
  // with the schema's example.
  void missing(std::string_view key);
  // Of alternative keys (a belt's `tension`, `length` or `effective_length`),
  // the one given first in the file, or null; each later one is an error
  // (E208) "`later` and `first` both <what>; give one" with a note at the
  // first.
  const ast::Property* firstOf(std::initializer_list<const char*> keys, std::string_view what);

  // The value of `key` as its schema says (dimension, bounds, choices), or
  // nothing when it is not given or wrong (reported).
  std::optional<double> quantity(std::string_view key);
  // The same in dimension `d` (a unit that depends on another property: a
  // clutch's stiffness in N*m/rad^e).
  std::optional<double> quantityOf(std::string_view key, const Dimension& d);
  // The same, reporting a missing key.
  std::optional<double> required(std::string_view key);
  // A quantity of the key's dimension, or of `alternative`'s with that
  // schema's bounds (`load = 3 N*m` or `load = 1.3 kW`): `isAlternative`
  // says which.
  std::optional<double> eitherOf(std::string_view key, const PropertySchema& alternative,
                                 bool& isAlternative);
  // A duration: engine cycles (`inCycles`) or a time.
  std::optional<double> duration(std::string_view key, bool& inCycles);
  std::optional<ir::Vec2> vector(std::string_view key);
  // A name (an identifier value); reports other kinds of value.
  std::optional<ast::NameRef> name(std::string_view key);
  // One of the schema's keywords; returns its index.
  std::optional<int> keyword(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  // A table over one of the schema's `keywords` (speed, time, angle); keys
  // converted to SI and checked for order.
  std::optional<ir::Table> table(const ast::Property& p, TableOver& over);
  // The same whose values may instead be of `alternative`'s dimension, all
  // alike (a load's table of powers over engine speed): `isAlternative`
  // says which.
  std::optional<ir::Table> table(const ast::Property& p, TableOver& over,
                                 const PropertySchema& alternative, bool& isAlternative);

  const PropertySchema& schema(std::string_view key) const { return schema_[key]; }
  const ElementSchema& schema() const { return schema_; }

  // Reports every property whose key is not one of the known keys.
  void finish();

  Diagnostics& diagnostics() { return diagnostics_; }
  const std::string& owner() const { return owner_; }
  Location ownerLocation() const { return ownerLocation_; }

  // The kind of value written, for "expects a table, found a name" messages.
  static std::string valueKind(const ast::Value& v);
  void wrongKind(const ast::Property& p, std::string_view expected);

 private:
  std::optional<double> oneOf(std::string_view key, const std::vector<Dimension>& dims,
                              const Bound& bound, int& index);

  std::string owner_;
  std::vector<const ast::Property*> properties_;
  Location ownerLocation_;
  Diagnostics& diagnostics_;
  const ElementSchema& schema_;
  std::vector<std::string> reportedTwice_;
};

}  // namespace beltc
