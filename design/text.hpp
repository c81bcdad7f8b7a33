// How the design's and the modes' tables write a number.
#pragma once

#include <string>

namespace beltc::design {

// A number with `decimals` decimals ("-0.00" written "0.00"); "inf" where
// it is infinite.
std::string fixed(double value, int decimals);

}  // namespace beltc::design
