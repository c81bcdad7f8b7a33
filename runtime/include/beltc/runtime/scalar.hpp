// The scalar types the run-time kernels are written for (geometry.hpp): the
// state's, double for the generated code and the interpreter, rt::Dual
// (dual.hpp) for the exact Jacobian.
#pragma once

#include <type_traits>

namespace beltc::rt {

// Not an integer: a call with a literal 0 must not deduce int (and truncate
// its other operands); it fails to compile instead.
template <class T>
concept StateScalar = !std::is_integral_v<T>;

}  // namespace beltc::rt
