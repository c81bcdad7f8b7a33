// The plain values the model IR's records are made of (compiler/ir.hpp):
// points, tables, numbers over engine speed, durations. SI units.
#pragma once

#include <vector>

namespace beltc::ir {

struct Vec2 {
  double x = 0, y = 0;
};

// A table of (key, value) pairs, keys strictly increasing, SI units.
struct Table {
  std::vector<double> keys;
  std::vector<double> values;
};

// A number that is either constant or a table over engine speed.
struct SpeedDependent {
  bool isTable = false;
  double constant = 0;
  Table table;  // keys: crank speed in rad/s
};

// A duration in engine cycles or in seconds.
struct Duration {
  double value = 0;
  bool inCycles = true;
};

}  // namespace beltc::ir
