// The interpreter's drive model: the equation IR of the drive
// (compiler/equations.hpp) evaluated at run time (evaluator.hpp), with the
// same kernels, in the same order, as the generated code. It serves
// `beltc sim` and is the oracle of the differential tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "beltc/runtime/model.hpp"
#include "compiler/ir.hpp"
#include "interpreter/evaluator.hpp"

namespace beltc::interp {

class InterpretedModel {
 public:
  using State = Eigen::VectorXd;

  explicit InterpretedModel(const ir::Model& model);
  // A copy is compiled anew from the IR: the evaluator's values point into
  // its own arenas. (rt::runAnalyses copies the model for each worker thread.)
  InterpretedModel(const InterpretedModel& other) : InterpretedModel(other.ir_) {}
  InterpretedModel& operator=(const InterpretedModel&) = delete;

  std::string_view name() const { return ir_.name; }
  int stateSize() const { return stateSize_; }
  int coordinateCount() const { return coordinates_; }
  double cycleAngle() const { return ir_.cycleAngle; }

  void setOperatingPoint(double crankSpeed) {
    crankSpeed_ = crankSpeed;
    evaluator_->setOperatingPoint(crankSpeed);
  }
  void setStaticMode(bool on) {
    static_ = on;
    evaluator_->setStaticMode(on);
  }
  void setUniformCrank(bool on) {
    uniform_ = on;
    evaluator_->setUniformCrank(on);
  }
  void rhs(double t, const State& y, State& dy) const { evaluator_->rhs(t, y.data(), dy.data()); }

  // The Jacobian d(dy/dt)/dy of the right-hand side at (t, y), exact: the
  // same tapes evaluated on rt::Dual, one seed per state entry
  // (evaluator.hpp), at the operating point, static flag and uniform crank
  // set last, in the modes the model has now (resetModes or the last
  // switch; for a run, a pulley's slip is one the state does not tell). Throws
  // std::logic_error should a derivative reach a kernel written for double
  // only (every kernel the right-hand side reaches, static or dynamic, is
  // written for T: jacobian_tests.cpp checks both on every drive).
  Eigen::MatrixXd jacobian(double t, const State& y);

  int guardCount() const { return guardCount_; }
  void guards(double t, const State& y, double* g) const { evaluator_->guards(t, y.data(), g); }
  std::string guardName(int k) const { return evaluator_->guardName(k); }
  std::string guardPlace(int k) const {
    return rt::where(sources(), guardSources_[static_cast<std::size_t>(k)]);
  }
  void switchModes(const std::vector<int>& fired, double t, State& y) {
    evaluator_->switchModes(fired, t, y.data());
  }
  void resetModes(double t, const State& y) { evaluator_->resetModes(t, y.data()); }
  std::string haltReason() const { return evaluator_->haltReason(); }

  const std::vector<rt::OutputColumn>& outputColumns() const { return columns_; }
  rt::SourceTable sources() const { return evaluator_->sources(); }
  std::string coordinateName(int i) const {
    const std::size_t k = static_cast<std::size_t>(i);
    return coordinateNames_[k] + " (" + rt::where(sources(), coordinateSources_[k]) + ")";
  }
  void outputs(double t, const State& y, double* values) const {
    evaluator_->outputs(t, y.data(), values);
  }
  double energy(double t, const State& y) const { return evaluator_->energy(t, y.data()); }
  double dissipatedPower(double t, const State& y) const {
    return evaluator_->dissipatedPower(t, y.data());
  }
  std::string infeasibility(double t, const State& y) const {
    return evaluator_->infeasibility(t, y.data());
  }

 private:
  ir::Model ir_;
  int stateSize_ = 0, coordinates_ = 0, guardCount_ = 0;
  std::vector<rt::OutputColumn> columns_;
  std::vector<std::string> coordinateNames_;
  std::vector<int> coordinateSources_;
  std::vector<int> guardSources_;
  // Its frame changes in const functions (the values of an evaluation).
  std::unique_ptr<Evaluator> evaluator_;
  // The same program on rt::Dual, compiled at the first Jacobian.
  std::unique_ptr<TangentEvaluator> tangent_;
  double crankSpeed_ = 0;
  bool static_ = false, uniform_ = false;
};

static_assert(rt::DriveModel<InterpretedModel>);

}  // namespace beltc::interp
