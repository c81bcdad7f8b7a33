// What the physics tests share: compiling a drive text (a failure is a test
// failure with the diagnostics), finding an output column, and integrating
// the energy balance E(0) - E(t) = integral of the dissipated power.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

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

}  // namespace beltc::testing
