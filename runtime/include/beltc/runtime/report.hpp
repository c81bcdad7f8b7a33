// The HTML report of a results directory (docs/results.md, "The report"):
// DIR/report.html, one self-contained file (the plotting library, the
// report's own script and styles, and the results inlined) that opens
// without a network or any other file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace beltc::rt {

inline constexpr const char* kReportFile = "report.html";

// A script or style sheet the report inlines (generated: report_assets.cpp).
struct ReportAsset {
  const char* name;  // "uplot.js", "report.js", ...
  const char* text;
};
const std::vector<ReportAsset>& reportAssets();

struct ReportRequest {
  std::string directory;
  std::string_view version;  // the beltc whose results it reads: others are refused
  // When not empty, the identity the results must have (the drive the
  // caller has in hand): results of another drive are refused.
  std::string identity;
  std::string driveFile;  // that drive's file, for the message
  // Bytes of time-series samples the report may hold at most, before
  // decimation (each sample a 32-bit float, base64: 16/3 bytes).
  std::size_t seriesBudget = 3'000'000;
};

struct ReportOutcome {
  bool written = false;
  std::string error;                  // why not (refused, or a file that cannot be written)
  std::vector<std::string> warnings;  // what is missing or truncated: the report shows the rest
  std::size_t bytes = 0;              // of report.html
};

// Reads DIR (summary.json, manifest.txt, the series, design.json and the
// modes files where there are), and writes DIR/report.html.
ReportOutcome writeReport(const ReportRequest& request);

// Min/max decimation of one series into `buckets` buckets (exposed for its
// test): the samples are cut into runs of equal count; each run gives two
// points, at its first and its last instant, holding each column's least
// and greatest value in the order they occur, so that no peak is lost.
// `columns[c][i]` is column c's sample i; columns[0] is the time.
std::vector<std::vector<double>> decimateMinMax(const std::vector<std::vector<double>>& columns,
                                                std::size_t buckets);

}  // namespace beltc::rt
