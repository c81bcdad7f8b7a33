// The belt's record in the model IR (compiler/ir.hpp). Its checks: belt.cpp.
#pragma once

#include <string>

#include "compiler/source.hpp"

namespace beltc::ir {

struct Belt {
  std::string name;
  Location location;
  double stiffness = 0;      // EA, N (per unit strain)
  double damping = 0;        // DA, N*s (per unit strain rate)
  double massPerLength = 0;  // kg/m
  double tension = 0;        // F_0, N
  // The belt's sense of travel as given (`direction`): +1 counter-clockwise,
  // -1 clockwise, 0 not given (the lowering takes the sense the route
  // closes in, clockwise where both do).
  int direction = 0;
  Location directionLocation;
  double length = 0;  // pitch length of the nominal layout, m (lowering)
};

}  // namespace beltc::ir
