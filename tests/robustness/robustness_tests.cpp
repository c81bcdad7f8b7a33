// Mutated drive files: whatever the front end is given, it answers with
// diagnostics (or a model), never with a crash, an exception or a hang; a
// mutant that still checks is emitted and briefly simulated, and any failure
// there is a reported run-time error.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/program.hpp"
#include "beltc/runtime/rig.hpp"
#include "codegen/emit.hpp"
#include "compiler/frontend.hpp"
#include "compiler/results.hpp"
#include "interpreter/interpreted_model.hpp"
#include "test_paths.hpp"

namespace beltc {
namespace {

std::string mutate(const std::string& text, std::mt19937& random) {
  std::string s = text;
  std::uniform_int_distribution<int> kind(0, 5);
  const int mutations = 1 + static_cast<int>(random() % 3);
  static const char* fragments[] = {
      "{",     "}",  "=",  "->", "mm",   "-",     "0", "1e308", "deg", " ", "table(angle) {",
      "route", "\"", "/*", "..", "N*m^", "driven"};
  for (int m = 0; m < mutations && !s.empty(); ++m) {
    const std::size_t at = random() % s.size();
    switch (kind(random)) {
      case 0:
        s.erase(at, 1 + random() % 8);
        break;  // delete a few bytes
      case 1:
        s.insert(at, fragments[random() % std::size(fragments)]);
        break;  // insert a token
      case 2:
        s[at] = static_cast<char>(32 + random() % 95);
        break;  // replace a byte
      case 3:
        s.insert(at, s.substr(random() % s.size(), 1 + random() % 40));
        break;  // duplicate
      case 4:   // change a digit
        for (std::size_t i = at; i < s.size(); ++i)
          if (std::isdigit(static_cast<unsigned char>(s[i]))) {
            s[i] = static_cast<char>('0' + random() % 10);
            break;
          }
        break;
      default:
        s = s.substr(0, at);
        break;  // truncate
    }
  }
  return s;
}

TEST(Robustness, MutatedExamplesGetDiagnosticsNeverCrashes) {
  std::mt19937 random(20261214);
  int compiled = 0, rejected = 0, simulated = 0, failedAtRunTime = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& entry : std::filesystem::directory_iterator(testing::sourcePath("examples"))) {
    if (entry.path().extension() != ".belt") continue;
    const std::string original = testing::readFile(entry.path().string());
    for (int i = 0; i < 400; ++i) {
      const std::string text = mutate(original, random);
      SourceManager sources;
      Diagnostics diagnostics(sources);
      std::optional<ir::Model> model;
      ASSERT_NO_THROW(model = compileDriveText("mutant.belt", text, sources, diagnostics,
                                               testing::sourcePath("examples")))
          << text;
      if (!model) {
        ++rejected;
        EXPECT_GT(diagnostics.errorCount(), 0) << text;
        std::ostringstream out;
        diagnostics.print(out);  // printing must not fail either
        EXPECT_FALSE(out.str().empty());
        continue;
      }
      ++compiled;
      EXPECT_FALSE(emitCpp(*model).empty());
      if (simulated >= 60) continue;
      if (!model->rigs.empty()) {
        // One short condition of each rig.
        std::vector<rt::RigSpec> rigs = runtimeRigs(*model);
        for (rt::RigSpec& rig : rigs) {
          rig.amplitudes.resize(1);
          rig.frequencies.resize(1);
          rig.settlePeriods = 0;
          rig.recordPeriods = 1;
          rig.samplesPerPeriod = 50;
        }
        rt::RunOptions options;
        options.outputDirectory = testing::buildPath("tests/robustness/mutant-rigs");
        std::filesystem::remove_all(options.outputDirectory);
        options.writeSeries = false;
        options.quiet = true;
        int status = 0;
        ASSERT_NO_THROW(status = rt::runProgram({"Mutant", "mutant", "mutant", "0", "", "", ""}, {}, rigs,
                                                options, [](rt::ResultsDirectory&) { return 0; }))
            << text;
        EXPECT_NE(status, 1) << text;
      }
      // A short run of the first operating point of the first analysis.
      std::vector<rt::AnalysisSpec> specs = runtimeAnalyses(*model);
      if (specs.empty()) continue;
      interp::InterpretedModel interpreted(*model);
      rt::AnalysisSpec spec = specs.front();
      spec.settle = 0;
      spec.settleInCycles = false;
      spec.record = 0.02;
      spec.recordInCycles = false;
      rt::OperatingPointResult r;
      ASSERT_NO_THROW(r = rt::runOperatingPoint(interpreted, spec, spec.speeds.front(), nullptr))
          << text;
      ++simulated;
      if (!r.ok) {
        ++failedAtRunTime;
        EXPECT_FALSE(r.message.empty());
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << compiled << " mutants checked, " << rejected << " rejected with diagnostics, "
            << simulated << " simulated (" << failedAtRunTime << " reported a run-time error), "
            << seconds << " s\n";
  EXPECT_GT(rejected, 0);
  EXPECT_GT(compiled, 0);
}

}  // namespace
}  // namespace beltc
