// The code generator's internals: one Emitter per drive writes the C++ text:
// the header, the program's data (analyses, rigs, output columns) and main;
// the model itself is the equation IR's, printed by ProgramPrinter
// (print_cpp.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "beltc/runtime/model.hpp"
#include "codegen/cpp_writer.hpp"
#include "compiler/equations.hpp"
#include "compiler/ir.hpp"
#include "compiler/results.hpp"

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
  void generatedBy();
  void header(const eq::Program& program);
  void openNamespace();
  void programInfo();
  void interface(CppWriter& w) const;
  // `function`, returning the list of `type` it holds: each spec's fields
  // under its comment.
  void specList(const std::string& type, const std::string& function,
                const std::vector<std::pair<std::string, std::vector<Field>>>& specs);
  void analysesFunction();
  void rigsFunction(const std::string& scope);
  std::string runRigsOnly();
  void columnsFunction(const std::vector<rt::OutputColumn>& columns);

  const ir::Model& m_;
  const std::string sourceFile_;  // the drive file's name, for comments
  CppWriter w_;
};

}  // namespace beltc::codegen
