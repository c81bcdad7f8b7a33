// beltc's version (the project version in CMakeLists.txt).
#pragma once

namespace beltc {
inline constexpr const char* kBeltcVersion = BELTC_VERSION;
}  // namespace beltc
