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

}  // namespace beltc::interp
