// The kinds of declaration the language knows, each in a module of its own
// (compiler/elements/KIND.cpp): its properties' schema, its checks, the IR
// record it fills. The checker (compiler/check.cpp) reads the names, hands
// each declaration to its kind and resolves the references between them;
// what is particular to a kind lives with it.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/check.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"
#include "compiler/property_reader.hpp"
#include "compiler/schema.hpp"
#include "compiler/source.hpp"

namespace beltc::elements {

// What a kind's check works with: the diagnostics, the model being built, and
// the references to other declarations it leaves to be resolved.
class CheckContext {
 public:
  CheckContext(Diagnostics& diagnostics, SourceManager& sources, const CheckOptions& options,
               ir::Model& model)
      : diagnostics(diagnostics), sources(sources), options(options), model(model) {}

  Diagnostics& diagnostics;
  SourceManager& sources;
  const CheckOptions& options;
  ir::Model& model;

  // Whether `d` is the first declaration of its name (only that one is
  // checked further; the checker reported the others).
  std::function<bool(const ast::Declaration&)> firstDefinition;

  // A reader of the declaration's properties against `schema`.
  PropertyReader read(const ast::Declaration& d, const ElementSchema& schema) const;
  // Reports every block of a declaration that has none.
  void noBlocks(const ast::Declaration& d);

  // A reference to a declaration of kind `kind` by name: once every
  // declaration is read, `bind` gets the index of the referenced element in
  // its list of the model (if the name names one of that kind; if not, the
  // checker says so at the reference).
  struct Reference {
    std::vector<std::string> kinds;  // the kinds it may name
    ast::NameRef name;
    std::function<void(int kind, int index)> bind;  // kind: its position in `kinds`
  };
  void refer(std::string kind, ast::NameRef name, std::function<void(int)> bind) {
    references.push_back(
        {{std::move(kind)}, std::move(name), [bind = std::move(bind)](int, int i) { bind(i); }});
  }
  // A reference to a declaration of one of `kinds` (a coupling's body: a
  // pulley or a rotor).
  void referToOneOf(std::vector<std::string> kinds, ast::NameRef name,
                    std::function<void(int kind, int index)> bind) {
    references.push_back({std::move(kinds), std::move(name), std::move(bind)});
  }
  std::vector<Reference> references;

  // Shared readings: the integrator's tolerances (analyses and rigs), and
  // whether `v` names the same result file as one of `earlier` (`label`
  // gives the name's text, to 0.001 of `unit`; if so, says so at `item`).
  void readTolerances(PropertyReader& r, double& relative, double& absolute);
  bool listedTwice(const std::vector<double>& earlier, std::set<std::string>& labels, double v,
                   std::string (*label)(double), const ast::Quantity& item, std::string_view what,
                   std::string_view unit);
};

// `rtol` and `atol` of an integrator, with their defaults and what they are of.
std::vector<PropertySchema> toleranceProperties(const char* relative, const char* absolute,
                                                const char* what);

// A moment of inertia (a pulley's, an arm's): `p` with the unit, sign and
// range they share.
PropertySchema inertiaProperty(PropertySchema p);
// A friction coefficient between belt and pulley (the belt's, its back's,
// a pulley's own): `p` with the sign and range they share.
PropertySchema frictionCoefficientProperty(PropertySchema p);

// The blocks and properties of a declaration.
std::vector<const ast::Property*> propertiesOf(const ast::Declaration& d);
std::vector<const ast::Property*> propertiesOf(const ast::Block& b);
std::vector<const ast::Block*> blocksOf(const ast::Declaration& d);
// "pulley `Crank`"
std::string describeDeclaration(const ast::Declaration& d);
// "a pulley", "an excitation"
std::string withArticle(const std::string& kind);

// A schema as the documentation shows it: `id` names its table in
// docs/language.md ("tensioner.mechanical"), `variant` which of its
// variants the table lists ("" the properties all have).
struct DocumentedSchema {
  std::string id;
  const ElementSchema* schema;
  std::string variant;
};

struct DeclarationKind {
  std::string keyword;  // "pulley"
  // Checks one declaration and adds its element to the model.
  void (*check)(const ast::Declaration&, CheckContext&);
  // After the references are resolved (every tensioner carries a pulley, every
  // excitation drives one); may be null.
  void (*resolved)(CheckContext&);
  std::vector<DocumentedSchema> schemas;
};

// In the order the language documentation and the messages list them.
const std::vector<DeclarationKind>& declarationKinds();

// `document` (docs/language.md) with each table between `<!-- properties: ID
// -->` and `<!-- end -->` printed anew from the schemas (documentation.cpp);
// an unknown ID or an unclosed mark is std::runtime_error.
std::string withPropertyTables(std::string_view document);

// The schemas and checks of each kind (compiler/elements/KIND.cpp). Schemas
// are functions: one kind's is built from others' (the tensioner's from its
// variants'), and statics of several files have no order.
namespace belt {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
}  // namespace belt
namespace pulley {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
// The pitch radius of a pulley given by its effective diameter, with the
// belt's pitch offset.
void resolved(CheckContext& c);
// A body's load (a pulley's, a rotor's): its schema entry and its reading.
PropertySchema loadProperty(const std::string& body);
ir::LoadTorque loadTorque(PropertyReader& r, const ast::Property& p);
// A body the excitation may drive (a pulley: the crank; a rotor: the
// crank's hub): its `driven by` entry, and its reading, which binds the
// excitation and refuses an inertia and a load on a driven body (nothing
// would act on them) or asks for an inertia on a free one (`inertia` its
// example value). True: driven.
PropertySchema drivenProperty(const std::string& body);
bool drivenBy(PropertyReader& r, CheckContext& c, const ast::Declaration& d,
              const std::string& body, const std::string& inertia,
              std::function<void(int)> setExcitation);
}  // namespace pulley
namespace slip {
// Which pulleys slip (their `slip`, or the belt's) and at which friction
// coefficient (the pulley's `friction`, or the belt's for its side), and
// what slip needs: a coefficient, and the belt's damping (slip.cpp).
void resolved(CheckContext& c);
}  // namespace slip
namespace rotor {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
// Every rotor reached from the belt by exactly one chain of couplings.
void resolved(CheckContext& c);
}  // namespace rotor
namespace coupling {
const ElementSchema& springSchema();
const ElementSchema& clutchSchema();
void checkSpring(const ast::Declaration& d, CheckContext& c);
void checkClutch(const ast::Declaration& d, CheckContext& c);
}  // namespace coupling
namespace tensioner {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
void resolved(CheckContext& c);
// The variants' own properties and checks (mechanical_tensioner.cpp,
// hydraulic_tensioner.cpp).
const std::vector<PropertySchema>& mechanicalProperties();
void checkMechanical(PropertyReader& r, ir::Tensioner& t);
const std::vector<PropertySchema>& hydraulicProperties();
void checkHydraulic(PropertyReader& r, ir::Tensioner& t);
}  // namespace tensioner
namespace excitation {
const ElementSchema& schema();
const ElementSchema& orderSchema();
void check(const ast::Declaration& d, CheckContext& c);
void resolved(CheckContext& c);
}  // namespace excitation
namespace analysis {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
}  // namespace analysis
namespace rig {
const ElementSchema& schema();
void check(const ast::Declaration& d, CheckContext& c);
}  // namespace rig

}  // namespace beltc::elements
