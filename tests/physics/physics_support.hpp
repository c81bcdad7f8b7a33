// What the physics tests share: compiling a drive text (a failure is a test
// failure with the diagnostics), finding an output column, and integrating
// the energy balance E(0) - E(t) = integral of the dissipated power, and
// the Jacobian by central differences.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/hybrid.hpp"
#include "beltc/runtime/integrators/dormand_prince.hpp"
#include "compiler/frontend.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::testing {

inline std::optional<ir::Model> compileOrFail(const std::string& text) {
  SourceManager sources;
  Diagnostics diagnostics(sources);
  auto model = compileDriveText("test.belt", text, sources, diagnostics);
  if (!model) {
    std::ostringstream out;
    diagnostics.print(out);
    ADD_FAILURE() << out.str();
  }
  return model;
}

// The model itself (empty if the text does not compile, which fails the test).
inline ir::Model compiledModel(const std::string& text) {
  return compileOrFail(text).value_or(ir::Model{});
}

inline std::size_t column(const interp::InterpretedModel& m, const std::string& name) {
  const auto& columns = m.outputColumns();
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// A model that keeps each mode switch: the time, the guards' names before
// the switch and the state.
class SwitchLog : public interp::InterpretedModel {
 public:
  using InterpretedModel::InterpretedModel;
  struct Switch {
    double t;
    std::vector<std::string> names;
    State y;
  };
  void switchModes(const std::vector<int>& fired, double t, State& y) {
    Switch s{t, {}, y};
    for (const int g : fired) s.names.push_back(guardName(g));
    switches.push_back(std::move(s));
    InterpretedModel::switchModes(fired, t, y);
  }
  std::vector<Switch> switches;
};

// The operating point run by each of the three integrators (a failed run
// fails the test).
inline std::vector<rt::OperatingPointResult> withEachIntegrator(interp::InterpretedModel& model,
                                                                rt::AnalysisSpec spec) {
  std::vector<rt::OperatingPointResult> results;
  for (const rt::IntegratorKind kind :
       {rt::IntegratorKind::DormandPrince, rt::IntegratorKind::BulirschStoer,
        rt::IntegratorKind::Cvode}) {
    spec.integrator = kind;
    results.push_back(rt::runOperatingPoint(model, spec, spec.speeds[0], nullptr));
    EXPECT_TRUE(results.back().ok) << results.back().message;
  }
  return results;
}

struct EnergyBalance {
  rt::SimulationResult result;
  double initial = 0;     // E(0), J
  double dissipated = 0;  // the integral of the dissipated power, J
  double worst = 0;       // largest |E(0) - E(t) - dissipated| / E(0)
};

// Integrates the model from y for 50 ms at rtol 1e-11 and checks the balance
// on 0.25 us samples; the dissipated power is integrated by the trapezoidal
// rule, whose relative error on oscillations up to omega ~ 7000 rad/s is about
// (omega dt)^2 / 12 = 3e-7.
template <class Model = interp::InterpretedModel>
EnergyBalance integrateEnergyBalance(Model& model, const interp::InterpretedModel::State& y) {
  EnergyBalance b;
  b.initial = model.energy(0, y);
  double lastPower = 0, lastTime = 0;
  bool first = true;
  rt::DormandPrince54<Model> integrator(model, rt::Tolerances{1e-11, 1e-14});
  model.resetModes(0, y);
  b.result = rt::simulate(
      integrator, model, 0.0, y, 0.05, rt::OutputGrid{0, 2.5e-7, 200001},
      [&](double t, const interp::InterpretedModel::State& state) {
        const double power = model.dissipatedPower(t, state);
        if (!first) b.dissipated += 0.5 * (power + lastPower) * (t - lastTime);
        first = false;
        lastPower = power;
        lastTime = t;
        b.worst = std::max(b.worst,
                           std::abs(b.initial - model.energy(t, state) - b.dissipated) / b.initial);
      });
  return b;
}

// The exact Jacobian's reference (jacobian_tests.cpp, slip_tests.cpp).
// Central differences, Richardson-extrapolated from steps h and h/2,
// h_k = 1e-5 max(1, |y_k|): truncation O(h^4), rounding about
// eps |f| / h = 2e-11 |f| (plain central differences at 1e-6 are off by
// 5e-7 of a row on the clutches, whose c psi^1.5 near psi = 0 has large
// third derivatives). An entry agrees within 1e-7 of the largest entry of
// its row (the row's scale: the same equation's other partials); the worst
// over all drives is 2.7e-9 of it (a clutch's), the rest below 1e-9.
inline Eigen::MatrixXd centralDifferences(interp::InterpretedModel& model, double t,
                                          const interp::InterpretedModel::State& y) {
  const int n = model.stateSize();
  Eigen::MatrixXd j(n, n);
  interp::InterpretedModel::State plus(n), minus(n), shifted = y;
  const auto difference = [&](int k, double h) {
    shifted[k] = y[k] + h;
    model.rhs(t, shifted, plus);
    shifted[k] = y[k] - h;
    model.rhs(t, shifted, minus);
    shifted[k] = y[k];
    return Eigen::VectorXd((plus - minus) / (2 * h));
  };
  for (int k = 0; k < n; ++k) {
    const double h = 1e-5 * std::max(1.0, std::abs(y[k]));
    j.col(k) = (4 * difference(k, h / 2) - difference(k, h)) / 3;
  }
  return j;
}

inline void expectAgree(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& numeric,
                        const std::string& what) {
  ASSERT_EQ(exact.rows(), numeric.rows());
  for (Eigen::Index i = 0; i < exact.rows(); ++i) {
    const double scale = std::max(exact.row(i).cwiseAbs().maxCoeff(), 1e-300);
    for (Eigen::Index k = 0; k < exact.cols(); ++k)
      EXPECT_NEAR(exact(i, k), numeric(i, k), 1e-7 * scale)
          << what << ": d(dy/dt)[" << i << "]/dy[" << k << "]";
  }
}

}  // namespace beltc::testing
