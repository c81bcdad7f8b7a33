// The code generator: IR -> one C++ translation unit per drive. The output is
// deterministic (same input, same bytes), follows the order of the drive file,
// keeps the drive's names, folds the constants, and points each block back to
// its source line. It is compiled against the runtime (runtime/include).
#pragma once

#include <string>

#include "compiler/ir.hpp"
#include "compiler/version.hpp"

namespace beltc {

std::string emitCpp(const ir::Model& model);

}  // namespace beltc
