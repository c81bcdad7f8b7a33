// An analysis' record in the model IR (compiler/ir.hpp). Its checks:
// analysis.cpp.
#pragma once

#include <string>
#include <vector>

#include "beltc/runtime/model.hpp"
#include "compiler/ir_values.hpp"
#include "compiler/source.hpp"

namespace beltc::ir {

// The runtime's: the analysis passes it on as it is.
using IntegratorKind = rt::IntegratorKind;

struct Analysis {
  std::string name;
  Location location;
  std::vector<double> speeds;  // crank speeds, rad/s
  Location speedLocation;      // where they are given (the closing brace when not)
  Duration settle, record;
  double outputInterval = 1e-4;  // s
  IntegratorKind integrator = IntegratorKind::DormandPrince;
  double relativeTolerance = 1e-6;
  double absoluteTolerance = 1e-8;
  bool uniformCrank = false;  // `excitation = none`: the crank turns uniformly
  bool modes = false;         // `modes = true`: run and sim also write its linear modes
};

}  // namespace beltc::ir
