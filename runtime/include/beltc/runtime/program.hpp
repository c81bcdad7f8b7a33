// The `main` of a generated drive program: options, then the analyses.
#pragma once

#include <functional>
#include <iostream>
#include <string>
#include <string_view>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/rig.hpp"

namespace beltc::rt {

enum class OptionsResult { Run, Help, Error };

// Parses `--out DIR`, `--analysis NAME`, `--no-series`, `--quiet`, `--jobs N`,
// `--help`.
OptionsResult parseRunOptions(int argc, const char* const* argv, RunOptions& options,
                              std::string& message);
std::string usage(const std::string& program, const std::string& driveName);
// `--jobs N`: true if `text` is a whole number >= 1 (then in `jobs`).
bool parseJobs(std::string_view text, int& jobs);

// Checks `--analysis NAME` against the analyses and rigs, runs them, and says
// where the results are.
int runProgram(const std::string& driveName, const std::vector<AnalysisSpec>& analyses,
               const std::vector<RigSpec>& rigs, const RunOptions& options,
               const std::function<int()>& runTheAnalyses);

// The `main` of a generated program that holds rigs only.
int rigMain(int argc, char** argv, const std::string& driveName, const std::vector<RigSpec>& rigs);

// M has a default constructor and static `analyses()` and `rigs()`.
template <DriveModel M>
int driveMain(int argc, char** argv) {
  RunOptions options;
  std::string message;
  M model;
  switch (parseRunOptions(argc, argv, options, message)) {
    case OptionsResult::Help:
      std::cout << usage(argv[0], std::string(model.name()));
      return 0;
    case OptionsResult::Error:
      std::cerr << "error: " << message << "\n" << usage(argv[0], std::string(model.name()));
      return 1;
    case OptionsResult::Run:
      break;
  }
  return runProgram(std::string(model.name()), M::analyses(), M::rigs(), options,
                    [&] { return runAnalyses(model, M::analyses(), options); });
}

}  // namespace beltc::rt
