// summary.json: the numbers of summary.csv with what a script needs to read
// them without parsing column headers (docs/results.md, "summary.json").
#pragma once

#include <string>
#include <vector>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/results_directory.hpp"

namespace beltc::rt {

inline constexpr const char* kSummaryJson = "summary.json";
// Its format, in its "format" member; a report refuses any other.
inline constexpr const char* kSummaryFormat = "beltc summary 1";

// One operating point as the run committed it.
struct SummaryPoint {
  const AnalysisSpec* analysis;
  double speed;            // rad/s
  std::string seriesFile;  // empty: none written
  const TaskOutcome* outcome;
};

// Writes DIR/summary.json (complete or absent, as every file): the program's
// identity and description, the run's settings, each analysis' settings,
// the summary's columns split into element, kind, quantity, statistic and
// unit, the series' columns, and a record per operating point. False, with
// `error`, if it cannot be written.
bool writeSummaryJson(const ResultsDirectory& directory, const RunOptions& options,
                      const std::vector<OutputColumn>& columns,
                      const std::vector<AnalysisSpec>& analyses,
                      const std::vector<SummaryPoint>& points, std::string& error);

}  // namespace beltc::rt
