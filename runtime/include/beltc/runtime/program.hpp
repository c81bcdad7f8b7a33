// The `main` of a generated drive program: options, then the analyses.
#pragma once

#include <functional>
#include <iostream>
#include <string>
#include <string_view>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/interrupt.hpp"
#include "beltc/runtime/report.hpp"
#include "beltc/runtime/results_directory.hpp"
#include "beltc/runtime/rig.hpp"

namespace beltc::rt {

enum class OptionsResult { Run, Help, Version, Error };

// Parses `--out DIR`, `--analysis NAME`, `--no-series`, `--quiet`, `--jobs N`,
// `--resume`, `--help`, `--version`, as beltc's `run` does (`--out=DIR`,
// `-jN` and `-j N` included). Without --out, `options.outputDirectory` is
// left as it is.
OptionsResult parseRunOptions(int argc, const char* const* argv, RunOptions& options,
                              std::string& message);
std::string usage(const std::string& program, const ProgramInfo& info);
// `--jobs N`: true if `text` is a whole number >= 1 (then in `jobs`).
bool parseJobs(std::string_view text, int& jobs);

// Checks `--analysis NAME` against the analyses and rigs, takes the output
// directory (results_directory.hpp), runs them, and says where the results
// are.
int runProgram(const ProgramInfo& info, const std::vector<AnalysisSpec>& analyses,
               const std::vector<RigSpec>& rigs, const RunOptions& options,
               const std::function<int(ResultsDirectory&)>& runTheAnalyses);

// The `main` of a generated program: parses the options, installs the stop
// handlers, and runs (the analyses with `runTheAnalyses`).
int programMain(int argc, char** argv, const ProgramInfo& info,
                const std::vector<AnalysisSpec>& analyses, const std::vector<RigSpec>& rigs,
                const std::function<int(const RunOptions&, ResultsDirectory&)>& runTheAnalyses);

// Whether a run with these options runs analyses (not for a drive without
// any, nor for `--analysis RIG`).
bool runsAnalyses(const std::vector<AnalysisSpec>& analyses, const RunOptions& options);

// After a run that wrote its results (status 0 or 2, or 128 + a signal:
// interrupted), DIR/report.html (report.hpp) from what is in DIR: results of
// `identity` only. Says where it is (or why not); returns the status, or 1
// if no report could be written after a run that was not interrupted.
int reportAfterRun(const RunOptions& options, std::string_view version, std::string_view identity,
                   const std::string& driveFile, int status);
// Prints the report's warnings, and where it is or why not: false if not.
bool sayReport(const ReportOutcome& outcome, const std::string& directory, bool quiet);

// The `main` of a generated program that holds rigs only.
int rigMain(int argc, char** argv, const ProgramInfo& info, const std::vector<RigSpec>& rigs);

// M has a default constructor and static `analyses()` and `rigs()`.
template <DriveModel M>
int driveMain(int argc, char** argv, const ProgramInfo& info) {
  M model;
  return programMain(argc, argv, info, M::analyses(), M::rigs(),
                     [&](const RunOptions& options, ResultsDirectory& directory) {
                       return runAnalyses(model, M::analyses(), options, directory);
                     });
}

}  // namespace beltc::rt
