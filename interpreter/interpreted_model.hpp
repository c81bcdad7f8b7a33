// The interpreter's drive model: the same element kernels as the generated
// code, wired at run time from the IR, with dynamic sizes. It does not
// specialise: every right-hand side recomputes each span's geometry from the
// current pulley centres with its exact partial derivatives (eqs 1-3), and
// takes the stretch rate and the belt's
// torques by virtual work (Q_q = -sum F d(stretch)/dq) from them. That is the
// general formulation a model with moving centres needs; the code generator
// folds it for the drive at hand. The interpreter serves `beltc sim` and is
// the oracle of the differential tests.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "beltc/runtime/excitation.hpp"
#include "beltc/runtime/geometry.hpp"
#include "beltc/runtime/loads.hpp"
#include "beltc/runtime/model.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/ir.hpp"

namespace beltc::interp {

class InterpretedModel {
 public:
  using State = Eigen::VectorXd;

  explicit InterpretedModel(const ir::Model& model);
  // A copy is wired anew from the IR: the load tables and the excitation
  // point into the model's own data. (rt::runAnalyses copies the model for
  // each worker thread.)
  InterpretedModel(const InterpretedModel& other) : InterpretedModel(other.ir_) {}
  InterpretedModel& operator=(const InterpretedModel&) = delete;

  std::string_view name() const { return name_; }
  int stateSize() const { return 2 * coordinates_ + internalStates_; }
  int coordinateCount() const { return coordinates_; }
  double cycleAngle() const { return cycleAngle_; }

  void setOperatingPoint(double crankSpeed);
  void setStaticMode(bool on) { static_ = on; }
  void rhs(double t, const State& y, State& dy) const;

  int guardCount() const { return guardCount_; }
  void guards(double t, const State& y, double* g) const;
  std::string guardName(int k) const;
  void switchModes(const std::vector<int>& fired, double t, State& y);
  void resetModes(double t, const State& y);
  std::string haltReason() const { return halt_; }

  const std::vector<rt::OutputColumn>& outputColumns() const { return columns_; }
  std::string coordinateName(int i) const { return coordinateNames_[static_cast<std::size_t>(i)]; }
  void outputs(double t, const State& y, double* values) const;
  double energy(double t, const State& y) const;
  double dissipatedPower(double t, const State& y) const;
  std::string infeasibility(double t, const State& y) const;

 private:
  struct Pulley {
    std::string name;
    rt::Point center;  // fixed centres; an arm's pulley is placed by its arm
    double radius;
    double signedRadius;  // rotation sense * radius (geometry.hpp)
    bool prescribed;
    int coordinate;  // -1 for the crank
    int tensioner;   // -1: fixed centre
    double inertia;
    std::vector<double> loadKeys, loadValues;
    rt::LoadTorque load;
    int arriving = -1, leaving = -1;  // span indices
    double nominalSpeed = 0;          // rad/s at the operating point
  };
  struct Span {
    std::string name;
    int from, to;
    rt::SpanParameters parameters;
    rt::SpanReference reference;
    bool moves;  // an end on an arm
  };
  struct Tensioner : rt::TensionerParameters {
    int coordinate, internalState, pulley;
    int firstGuard;  // friction (2) or valve (1), stops (2), contacts, clearances
    std::vector<int> contacts;  // pulleys its pulley can touch
    std::vector<ir::Tensioner::Clearance> clearances;  // spans and pulleys it can bring together
    int guardCount() const {
      return rt::armGuardCount(hydraulic, hasStops, static_cast<int>(contacts.size()),
                               static_cast<int>(clearances.size()));
    }
    rt::ArmGuard guard(int local) const {
      return rt::armGuard(hydraulic, hasStops, static_cast<int>(contacts.size()), local);
    }
    rt::ArmMode arm = rt::ArmMode::Stuck;
    rt::StopMode stop = rt::StopMode::Free;
    rt::ValveMode valve = rt::ValveMode::Open;
  };
  struct Evaluation {
    rt::CrankMotion crank;
    std::vector<double> u, du;                          // per pulley
    std::vector<rt::Point> center, centerVelocity;      // per pulley
    std::vector<double> tension, stretch, stretchRate;  // per span
    std::vector<rt::Point> unit;                        // per span
    std::vector<rt::SpanStretchPartials> partials;      // per span
    std::vector<rt::ArmState> arms;                     // per tensioner
  };

  rt::CrankMotion crankMotion(double t) const;
  void evaluate(double t, const State& y, Evaluation& e) const;
  void evaluateArm(const Tensioner& t, const State& y, Evaluation& e, rt::ArmState& a) const;
  double force(const Evaluation& e, int span) const;
  rt::Point unit(const Evaluation& e, std::size_t span) const;

  ir::Model ir_;  // first: the members below point into it
  std::string name_;
  int coordinates_ = 0;
  int internalStates_ = 0;
  int guardCount_ = 0;
  double cycleAngle_ = 0;
  int crank_ = -1;
  double massPerLength_ = 0;
  std::vector<Pulley> pulleys_;
  std::vector<Span> spans_;
  std::vector<Tensioner> tensioners_;
  std::vector<rt::SpanMode> modes_;
  std::string halt_;  // set by a contact or clearance guard: the run ends there
  // Excitation.
  const ir::Excitation* excitation_ = nullptr;
  std::vector<rt::HarmonicCoefficients> harmonics_;
  rt::PeriodicSpline series_;
  // Operating point.
  double crankSpeed_ = 0;
  double beltSpeed_ = 0;
  bool static_ = false;
  std::vector<rt::OutputColumn> columns_;
  std::vector<std::string> coordinateNames_;
  mutable Evaluation scratch_;
};

static_assert(rt::DriveModel<InterpretedModel>);

}  // namespace beltc::interp
