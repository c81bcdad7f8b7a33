// What a simulation reports, derived from the IR once for both the code
// generator and the interpreter: the analyses and rigs in the runtime's
// terms. (The output columns are the equation IR's: drive_equations.cpp.)
#pragma once

#include <vector>

#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/model.hpp"
#include "beltc/runtime/rig.hpp"
#include "compiler/ir.hpp"

namespace beltc {

// What each coordinate's equation balances, by coordinate: "pulley `Alt`",
// "the arm of tensioner `T`" (for messages of the static equilibrium).
std::vector<std::string> coordinateNames(const ir::Model& model);

// The drive's elements as the run-time messages name them ("tensioner T"),
// in the order of their declarations in the drive file: the entries of the
// model's sources() (runtime/sources.hpp).
struct SourceElement {
  std::string label;
  Location location;
};
std::vector<SourceElement> sourceElements(const ir::Model& model);
// The entry of the element declared at `location`, or -1.
int sourceIndex(const std::vector<SourceElement>& elements, const Location& location);

std::vector<rt::AnalysisSpec> runtimeAnalyses(const ir::Model& model);

// A settling or recording length in seconds, for an engine cycle of
// `cycleTime` seconds (as runOperatingPoint converts it).
inline double seconds(const ir::Duration& d, double cycleTime) {
  return d.inCycles ? d.value * cycleTime : d.value;
}

// An excitation's orders at a crank speed (rad/s), their amplitudes and
// phases interpolated in their tables (none for a time series).
std::vector<rt::HarmonicCoefficients> runtimeHarmonics(const ir::Excitation& e, double crankSpeed);

// A span's nominal geometry in the runtime's terms.
rt::SpanReference runtimeSpanReference(const ir::Span& s);

// A tensioner's parameters, and the rigs, in the runtime's terms.
rt::TensionerParameters runtimeTensioner(const ir::Tensioner& t);
std::vector<rt::RigSpec> runtimeRigs(const ir::Model& model);

// A runtime structure as a generated program initialises it, field by field
// (designated initialisers): what the code generator prints of a rig without
// knowing what a rig is.
struct Field {
  // Name: an enumerator or other expression, written as its text is.
  enum class Kind { Real, Integer, Flag, Text, Name, Reals, Point, Structure } kind = Kind::Real;
  std::string name;
  double number = 0;
  double y = 0;  // a Point's second coordinate
  std::string text;
  std::vector<double> numbers;
  std::vector<Field> fields;  // a Structure's
  std::string unit;           // a comment for the reader
};
std::vector<Field> rigFields(const rt::RigSpec& rig);
// Each rig's runtime data as fields, under its label ("rig Mapping").
std::vector<std::pair<std::string, std::vector<Field>>> labelledRigFields(const ir::Model& model);

// What a generated program says of its model in its header, in paragraphs:
// the drive's pulleys, spans, belt and loop sense (or a file's rigs), the
// sign convention and the state's layout (`stateLayout`, the program's words).
std::vector<std::string> programDescription(const ir::Model& model, const std::string& stateLayout);

}  // namespace beltc
