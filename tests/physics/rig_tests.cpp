// The tensioner test rig (issue 3, test c and the mapping loop): the
// hydraulic strut under a sinusoidal displacement against the closed-form
// force of its Maxwell element, and the mechanical tensioner's friction loop
// against the work of its friction torques.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>

#include "beltc/runtime/program.hpp"
#include "beltc/runtime/rig.hpp"
#include "compiler/frontend.hpp"
#include "compiler/results.hpp"
#include "interpreter/simulate.hpp"
#include "physics_support.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

constexpr double kPi = std::numbers::pi;

struct Loop {
  std::vector<std::vector<double>> rows;  // time, displacement, force, angle[, strut, hydraulic]
  std::vector<std::string> summary;       // the condition's row of rigs.csv
};

// Compiles a rig-only file, runs its one rig at one condition and reads back
// what it wrote.
Loop runRig(const std::string& text, const std::string& condition) {
  const auto model = testing::compileOrFail(text);
  if (!model) return {};
  EXPECT_TRUE(model->rigOnly);
  rt::RunOptions options;
  options.outputDirectory = testing::buildPath(
      "tests/physics/rig-" +
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  options.quiet = true;
  std::filesystem::remove_all(options.outputDirectory);
  EXPECT_EQ(interp::simulate(*model, options), 0);
  Loop loop;
  const auto cells = testing::readCsv(options.outputDirectory + "/Rig-" + condition + ".csv");
  for (std::size_t r = 1; r < cells.size(); ++r) {
    std::vector<double> row;
    for (const std::string& c : cells[r]) row.push_back(std::stod(c));
    loop.rows.push_back(row);
  }
  for (const auto& row : testing::readCsv(options.outputDirectory + "/rigs.csv"))
    if (row.size() > 3 && row[0] + "-" + row[2] + "mm-" + row[3] + "Hz" == "Rig-" + condition)
      loop.summary = row;
  EXPECT_FALSE(loop.rows.empty());
  EXPECT_FALSE(loop.summary.empty());
  return loop;
}

// (c) A hydraulic tensioner whose strut runs from the pulley centre along the
// rig's axis to an anchor 1 m away, so that its length is 1 m + s to within
// (s^2 / 2L)^2 / 2 m = 1.3e-11 m at s = 1 mm, L = 0.1 m (the pulley leaves
// the axis by s^2 / 2L on its arc). With s = A sin(wt) the check valve closes
// at wt = pi/2, when the strut starts to contract, and the damper force F
// obeys dF/dt = -c ds/dt - F / tau (tau = d / c, eqs 11-12), so from F = 0
// at t0
//   F(t) = -c A w [(cos wt / tau + w sin wt)
//                  - e^-(t - t0)/tau (cos wt0 / tau + w sin wt0)] / (1/tau^2 + w^2)
// until F has fallen back to zero during the extension; then the valve is
// open and F = 0 until the next contraction. The model must follow this to
// 1e-6 of the peak (integrated at rtol 1e-10; the geometry's departure from
// the straight line is 1e-8 of the amplitude).
void checkMaxwellForce(double frequency) {
  const double A = 1e-3, c = 1e6, d = 5e3, tau = d / c, w = 2 * kPi * frequency;
  std::ostringstream s;
  s.precision(17);
  s << "drive Strut {\n"
    << "  tensioner T { type = hydraulic  pivot = (0, 0) mm  arm = 100 mm  angle = -90 deg\n"
    << "    inertia = 1e-4 kg*m^2  pulley_mass = 0.1 kg\n"
    << "    strut_attachment = 100 mm  strut_anchor = (-1000, -100) mm\n"
    << "    strut_preload = 300 N  strut_rate = 10 N/mm\n"
    << "    oil_stiffness = 1000 N/mm  oil_damping = 5 N*s/mm }\n"
    << "  rig Rig { tensioner = T  direction = 0 deg  amplitude = 1 mm  frequency = " << frequency
    << " Hz\n"
    << "    settle = 2 cycles  record = 1 cycles  samples = 2000  rtol = 1e-10  atol = 1e-6 }\n"
    << "}\n";
  const Loop loop = runRig(s.str(), "1mm-" + std::to_string(static_cast<int>(frequency)) + "Hz");
  const auto closedForm = [&](double t, double t0) {
    return -c * A * w *
           ((std::cos(w * t) / tau + w * std::sin(w * t)) -
            std::exp(-(t - t0) / tau) * (std::cos(w * t0) / tau + w * std::sin(w * t0))) /
           (1 / (tau * tau) + w * w);
  };
  const double period = 1 / frequency;
  double peak = 0;
  for (const auto& row : loop.rows) peak = std::max(peak, row[5]);
  ASSERT_GT(peak, 0);
  double worst = 0;
  int open = 0;
  for (const auto& row : loop.rows) {
    const double t = row[0];
    // The last closing of the valve at or before t, and where F returns to
    // zero after it (bisection on the closed form during the extension).
    double t0 = (std::floor(t / period - 0.25) + 0.25) * period;
    if (t0 > t) t0 -= period;
    double lo = t0 + 0.5 * period, hi = t0 + period;
    ASSERT_GT(closedForm(lo, t0), 0);
    ASSERT_LT(closedForm(hi, t0), 0);
    for (int i = 0; i < 100; ++i)
      ((closedForm(0.5 * (lo + hi), t0) > 0) ? lo : hi) = 0.5 * (lo + hi);
    const double expected = t < lo ? closedForm(t, t0) : 0.0;
    worst = std::max(worst, std::abs(row[5] - expected) / peak);
    if (t > hi + 1e-9 * period) {
      // Extending with the valve open: no hydraulic force at all.
      EXPECT_EQ(row[5], 0.0) << "t = " << t;
      ++open;
    }
  }
  EXPECT_LT(worst, 1e-6) << frequency << " Hz";
  EXPECT_GT(open, 100);  // the open phase was seen
  std::cout << "Maxwell strut at " << frequency << " Hz: largest deviation " << worst
            << " of the peak " << peak << " N\n";
}

TEST(Rig, HydraulicStrutFollowsTheMaxwellElementInContractionOnly) {
  checkMaxwellForce(10);  // w tau = 0.31: the damper dominates
  checkMaxwellForce(40);  // w tau = 1.26: the series stiffness shows
}

// The mechanical tensioner's mapping loop. Moved slowly (so that the arm's
// inertia is negligible), the force where the pulley passes its nominal
// position is (M0 - M_unload) / L moving into the belt and (M0 + M_load) / L
// moving out (the leverage there is exactly the arm length); the work per
// period is the friction torques times the angle swept, (M_load + M_unload)
// (angle(+A) - angle(-A)), with the angles from the arm's exact geometry.
TEST(Rig, MechanicalLoopIsTheFrictionBand) {
  const double L = 0.08, A = 2e-3, M0 = 36, loading = 4, unloading = 2;
  const std::string text =
      "drive Mapping {\n"
      "  tensioner T { pivot = (-50, 200) mm  arm = 80 mm  angle = -90 deg\n"
      "    inertia = 1.5e-4 kg*m^2  pulley_mass = 0.15 kg\n"
      "    spring_rate = 25 N*m/rad  spring_torque = 36 N*m\n"
      "    friction_loading = 4 N*m  friction_unloading = 2 N*m }\n"
      "  rig Rig { tensioner = T  direction = 0 deg  amplitude = 2 mm  frequency = 1 Hz\n"
      "    settle = 1 cycles  record = 1 cycles  samples = 4000 }\n"
      "}\n";
  const Loop loop = runRig(text, "2mm-1Hz");
  ASSERT_EQ(loop.rows.size(), 4001u);
  EXPECT_NEAR(loop.rows[0][1], 0, 1e-12);
  EXPECT_NEAR(loop.rows[0][2], (M0 - unloading) / L, 1e-9 * M0 / L);     // going in
  EXPECT_NEAR(loop.rows[2000][2], (M0 + loading) / L, 1e-9 * M0 / L);    // going out
  EXPECT_NEAR(loop.rows[4000][2], (M0 - unloading) / L, 1e-9 * M0 / L);  // going in again
  // The angle swept: the pulley centre at x = L cos(angle) = +-A.
  const double swept = std::acos(-A / L) - std::acos(A / L);
  const double work = (loading + unloading) * swept;
  // The loop work is integrated by trapezoids over the samples; at each
  // reversal one interval straddles the jump of the friction force, which
  // costs (1 - cos(2 pi / 4000)) / 2 of the stroke: 6e-7 of the work.
  EXPECT_NEAR(std::stod(loop.summary[7]), work, 2e-6 * work);
  std::cout << "friction loop work " << loop.summary[7] << " J, closed form " << work
            << " J, relative difference " << std::stod(loop.summary[7]) / work - 1 << "\n";
}

}  // namespace
}  // namespace beltc

namespace beltc {
namespace {

// A rig condition that fails is reported as the operating points are, after
// the drive's name ("error: <drive>: rig ..."), and its row says why; the
// others run. (Here the oil's stiffness is made NaN at run time, which no
// drive file can give: the damper's integration fails.)
TEST(Rig, AFailedConditionIsReportedWithTheDrivesName) {
  const auto model = testing::compileOrFail(testing::readExample("rig-hydraulic.belt"));
  ASSERT_TRUE(model);
  std::vector<rt::RigSpec> rigs = runtimeRigs(*model);
  ASSERT_FALSE(rigs.empty());
  rigs[0].amplitudes.resize(1);
  rigs[0].frequencies.resize(1);
  rigs.push_back(rigs[0]);
  rigs[1].name = "Broken";
  rigs[1].tensioner.strut.oilStiffness = std::nan("");
  rt::RunOptions options;
  options.outputDirectory = testing::buildPath("tests/physics/rig-failed-condition");
  options.quiet = true;
  std::filesystem::remove_all(options.outputDirectory);
  std::ostringstream errors;
  std::streambuf* before = std::cerr.rdbuf(errors.rdbuf());
  const int status = rt::runProgram({"RigDrive", "rig", "identity", "0", "", "", ""}, {}, rigs, options,
                                    [](rt::ResultsDirectory&) { return 0; });
  std::cerr.rdbuf(before);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(errors.str().rfind("error: RigDrive: rig Broken at ", 0), 0u) << errors.str();
  const auto rows = testing::readCsv(options.outputDirectory + "/rigs.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][4], "ok");
  EXPECT_EQ(rows[2][4].rfind("failed: ", 0), 0u) << rows[2][4];
}

}  // namespace
}  // namespace beltc
