// A span's record in the model IR (compiler/ir.hpp), laid out by lowering
// from the route. Its equations: span_equations.cpp.
#pragma once

#include <string>
#include <vector>

#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

// A free span of the belt, from the pulley the belt leaves to the pulley it
// arrives at (physics.md §2). Nominal geometry in the reference layout.
struct Span {
  std::string name;              // "Crank->Alt"
  int from = -1, to = -1;        // pulley indices
  Vec2 leavePoint, arrivePoint;  // tangent points, m
  double length = 0;             // l_0, m
  double direction = 0;          // angle of the span's direction of travel, rad (eq. 1)
  Vec2 unit;                     // its unit vector, as the run-time geometry computes it
  Location location;             // the route entry of `from`
};

}  // namespace beltc::ir
