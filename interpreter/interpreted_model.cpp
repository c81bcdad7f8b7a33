#include "interpreter/interpreted_model.hpp"

#include "compiler/equation_builder.hpp"

namespace beltc::interp {

InterpretedModel::InterpretedModel(const ir::Model& model) : ir_(model) {
  eq::Program program = eq::buildEquations(ir_);
  stateSize_ = program.stateSize;
  coordinates_ = program.coordinateCount;
  guardCount_ = static_cast<int>(program.guards.size());
  columns_ = program.columns;
  coordinateNames_ = program.coordinateNames;
  coordinateSources_ = program.coordinateSources;
  guardSources_ = program.guardSources;
  evaluator_ = std::make_unique<Evaluator>(program);
}

Eigen::MatrixXd InterpretedModel::jacobian(double t, const State& y) {
  if (!tangent_) tangent_ = std::make_unique<TangentEvaluator>(evaluator_->program());
  TangentEvaluator& tangent = *tangent_;
  tangent.setStaticMode(static_);
  tangent.setUniformCrank(uniform_);
  tangent.setOperatingPoint(crankSpeed_);
  const std::size_t n = static_cast<std::size_t>(stateSize_);
  std::vector<rt::Dual> state(n), rate(n);
  for (std::size_t i = 0; i < n; ++i) state[i] = y[static_cast<Eigen::Index>(i)];
  tangent.takeModesOf(*evaluator_);
  Eigen::MatrixXd j(stateSize_, stateSize_);
  for (std::size_t k = 0; k < n; ++k) {
    state[k].tangent = 1;
    tangent.rhs(t, state.data(), rate.data());
    state[k].tangent = 0;
    for (std::size_t i = 0; i < n; ++i)
      j(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rate[i].tangent;
  }
  return j;
}

}  // namespace beltc::interp
