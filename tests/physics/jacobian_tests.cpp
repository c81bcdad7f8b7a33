// The exact Jacobian of the right-hand side (InterpretedModel::jacobian:
// forward mode over the equation IR's kernels) against central differences
// of the right-hand side itself, on every example and test drive, at the
// static equilibrium of its first operating point and away from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "compiler/frontend.hpp"
#include "interpreter/interpreted_model.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc::testing {
namespace {

// Every example and test drive with a belt and an analysis (not the files
// of rigs only: they have no drive to linearise).
std::vector<std::string> everyDrive() {
  std::vector<std::string> files;
  for (const char* dir : {"examples", "tests/differential/drives"})
    for (const auto& e : std::filesystem::directory_iterator(sourcePath(dir))) {
      if (e.path().extension() != ".belt") continue;
      SourceManager sources;
      Diagnostics diagnostics(sources);
      const auto m = compileDrive(e.path().string(), sources, diagnostics);
      if (!m || (!m->rigOnly && !m->analyses.empty())) files.push_back(e.path().string());
    }
  std::sort(files.begin(), files.end());
  return files;
}

class EveryDrive : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDrive, TheExactJacobianMatchesCentralDifferences) {
  SourceManager sources;
  Diagnostics diagnostics(sources);
  const auto m = compileDrive(GetParam(), sources, diagnostics);
  ASSERT_TRUE(m) << GetParam();
  interp::InterpretedModel model(*m);
  const ir::Analysis& a = m->analyses.front();
  model.setOperatingPoint(a.speeds.front());
  model.setUniformCrank(a.uniformCrank);
  interp::InterpretedModel::State y(model.stateSize());
  std::string message;
  bool solved = false;
  rt::staticEquilibrium(model, y, message, &solved);
  ASSERT_TRUE(solved) << message;
  const std::string name = std::filesystem::path(GetParam()).stem().string();
  // At the equilibrium, as the linear modes take it: the static flag on.
  model.setStaticMode(true);
  model.resetModes(0.0, y);
  const Eigen::MatrixXd exact = model.jacobian(0.0, y);
  expectAgree(exact, centralDifferences(model, 0.0, y), name + " at the equilibrium");
  // The rows of the coordinates are the rates: d q_i / dt = qdot_i.
  const int n = model.coordinateCount();
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < model.stateSize(); ++k)
      EXPECT_EQ(exact(i, k), k == n + i ? 1.0 : 0.0) << name << " row " << i;
  // Away from it (every coordinate moved, every rate non-zero), in the modes
  // that state has.
  interp::InterpretedModel::State moved = y;
  for (int k = 0; k < model.stateSize(); ++k) moved[k] += 1e-4 * std::cos(1.0 + k);
  model.resetModes(0.0, moved);
  expectAgree(model.jacobian(0.0, moved), centralDifferences(model, 0.0, moved),
              name + " away from the equilibrium");
  // The dynamic model, in the modes a run would have there: the crank
  // turning (with its excitation), the loads as they vary, friction (stuck
  // at the equilibrium's rest, sliding away from it), stops, valves and
  // clutches in their modes.
  model.setStaticMode(false);
  for (const auto* state : {&y, &moved}) {
    model.resetModes(0.0123, *state);
    expectAgree(model.jacobian(0.0123, *state), centralDifferences(model, 0.0123, *state),
                name + (state == &y ? " in the dynamic model at rest" : " in the dynamic model"));
  }
  model.resetModes(0.0, y);
}

INSTANTIATE_TEST_SUITE_P(Drives, EveryDrive, ::testing::ValuesIn(everyDrive()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = std::filesystem::path(info.param).stem().string();
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace beltc::testing
