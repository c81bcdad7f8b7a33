// A test rig's record in the model IR (compiler/ir.hpp). Its checks: rig.cpp.
#pragma once

#include <string>
#include <vector>

#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

// The tensioner test rig (paper §4, Fig. 6): the tensioner on its own, its
// pulley moved sinusoidally along an axis, the force over the displacement
// recorded -- one loop per amplitude and frequency.
struct Rig {
  std::string name;
  Location location;
  int tensioner = -1;
  double direction = 0;  // rad: the axis, the sense in which the tensioner presses its pulley
  bool directionGiven = false;
  std::vector<double> amplitudes;   // m, peak displacement of the pulley centre
  std::vector<double> frequencies;  // Hz
  double settlePeriods = 2, recordPeriods = 1;
  int samplesPerPeriod = 200;
  double relativeTolerance = 1e-8, absoluteTolerance = 1e-6;
};

}  // namespace beltc::ir
