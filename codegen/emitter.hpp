// The code generator's internals: one Emitter per drive writes the C++ text:
// the header, the program's data (analyses, rigs, output columns) and main;
// the model itself is the equation IR's, printed by ProgramPrinter
// (print_cpp.hpp).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "beltc/runtime/model.hpp"
#include "compiler/equations.hpp"
#include "compiler/ir.hpp"

namespace beltc::codegen {

// A double as a C++ literal that reads back exactly.
std::string literal(double value);
// A C++ string literal.
std::string quoted(const std::string& s);
// Text for a `//` comment: control characters (a newline in a file name would
// end the comment) as \xNN.
std::string commentText(const std::string& s);

class Emitter {
 public:
  explicit Emitter(const ir::Model& model)
      : m_(model), sourceFile_(commentText(model.sourceFile)) {}
  std::string run();

 private:
  void header(const eq::Program& program);
  void programInfo();
  std::string interface() const;
  void analysesFunction();
  void rigsFunction(const std::string& scope);
  std::string runRigsOnly();
  void columnsFunction(const std::vector<rt::OutputColumn>& columns);

  const ir::Model& m_;
  const std::string sourceFile_;  // the drive file's name, for comments
  std::ostringstream out_;
};

}  // namespace beltc::codegen
