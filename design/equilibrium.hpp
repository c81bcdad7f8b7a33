// What the design and the modes share: the static equilibrium of one
// operating point of an analysis (rt::staticEquilibrium on the
// interpreter's model), and evaluating at it in the static model.
#pragma once

#include <Eigen/Core>
#include <string>

#include "beltc/runtime/analysis.hpp"
#include "compiler/ir.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::design {

struct Equilibrium {
  Eigen::VectorXd y;
  bool solved = false;    // Newton's method converged
  bool feasible = false;  // and the drive can take it (no arm beyond its stop, ...)
  std::string message;    // why not
};

inline Equilibrium equilibriumAt(interp::InterpretedModel& model, const ir::Analysis& analysis,
                                 double crankSpeed) {
  Equilibrium e;
  model.setOperatingPoint(crankSpeed);
  model.setUniformCrank(analysis.uniformCrank);
  e.y.resize(model.stateSize());
  e.feasible = rt::staticEquilibrium(model, e.y, e.message, &e.solved);
  return e;
}

// f() with the static flag on and the modes reset at y (the crank held, the
// rates zero, arms without friction or stops, valves open, clutches
// engaged), the dynamic model restored after.
template <class F>
auto inStaticModel(interp::InterpretedModel& model, const Eigen::VectorXd& y, F f) {
  model.setStaticMode(true);
  model.resetModes(0.0, y);
  auto result = f();
  model.setStaticMode(false);
  model.resetModes(0.0, y);
  return result;
}

}  // namespace beltc::design
