#include "beltc/runtime/report.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "beltc/runtime/files.hpp"
#include "beltc/runtime/results_directory.hpp"
#include "beltc/runtime/summary_json.hpp"

namespace beltc::rt {

namespace fs = std::filesystem;

namespace {
using Json = nlohmann::ordered_json;

bool readText(const fs::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

const char* assetText(std::string_view name) {
  for (const ReportAsset& a : reportAssets())
    if (name == a.name) return a.text;
  return "";
}

// A series file as read: its columns, as many whole rows as it holds.
struct Series {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  std::size_t rows = 0;
  std::string problem;  // why it is cut short ("truncated after row 12 ...")
};

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

Series readSeries(const std::string& text) {
  Series s;
  std::size_t start = 0;
  std::size_t line = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      s.problem = "its last line is cut short (after " + std::to_string(s.rows) + " rows)";
      break;
    }
    const std::string row = text.substr(start, end - start);
    start = end + 1;
    if (line++ == 0) {
      s.header = splitCsvLine(row);
      s.columns.assign(s.header.size(), {});
      continue;
    }
    std::vector<double> values;
    const char* p = row.c_str();
    bool ok = true;
    for (std::size_t c = 0; c < s.header.size() && ok; ++c) {
      char* next = nullptr;
      values.push_back(std::strtod(p, &next));
      ok = next != p && (*next == (c + 1 < s.header.size() ? ',' : '\0'));
      p = next + (*next == ',' ? 1 : 0);
    }
    if (!ok) {
      s.problem = "row " + std::to_string(s.rows + 1) + " is not " +
                  std::to_string(s.header.size()) + " numbers";
      break;
    }
    for (std::size_t c = 0; c < values.size(); ++c) s.columns[c].push_back(values[c]);
    ++s.rows;
  }
  if (s.header.empty() && s.problem.empty()) s.problem = "it is empty";
  return s;
}

// Samples as little-endian 32-bit floats, base64: 16/3 bytes a sample, and
// 7 significant digits, more than a plot shows.
std::string base64Floats(const std::vector<double>& values) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes(values.size() * 4, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float f = static_cast<float>(values[i]);
    std::uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    for (int b = 0; b < 4; ++b) bytes[4 * i + b] = static_cast<char>((u >> (8 * b)) & 0xff);
  }
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u;
    };
    const std::uint32_t n = (byte(i) << 16) | (byte(i + 1) << 8) | byte(i + 2);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

// JSON inside <script>: no `<`, `>` or `&` at all (they occur only inside
// its strings, where \u003c and the like read the same), so that nothing in
// a name can end the element or open a comment in it.
std::string scriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

// A string member, or "" where it is absent or not a string.
std::string member(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// What in summary.json is not as this beltc writes it (the members the
// report reads), or empty.
std::string structureProblem(const Json& s) {
  const auto isArrayOfObjects = [&](const char* key) {
    const auto it = s.find(key);
    return it != s.end() && it->is_array() &&
           std::all_of(it->begin(), it->end(), [](const Json& e) { return e.is_object(); });
  };
  for (const char* key : {"operating_points", "columns", "series_columns", "analyses"})
    if (!isArrayOfObjects(key)) return std::string("`") + key + "` is not a list of records";
  if (!s.contains("model") || !s["model"].is_object()) return "`model` is not a record";
  for (const Json& c : s["series_columns"])
    if (member(c, "name").empty()) return "a series column has no name";
  for (const Json& c : s["columns"])
    if (member(c, "name").empty()) return "a summary column has no name";
  for (const Json& p : s["operating_points"]) {
    if (member(p, "analysis").empty() || !p.contains("speed_rpm") || !p["speed_rpm"].is_number() ||
        !p.contains("status") || !p["status"].is_string() || !p.contains("values") ||
        !p["values"].is_object())
      return "an operating point lacks its analysis, speed, status or values";
    if (p.contains("series") && !p["series"].is_null()) {
      // A file of the directory itself, never a path out of it.
      const std::string file = member(p, "series");
      if (file.empty() || file.find('/') != std::string::npos || file.starts_with("."))
        return "an operating point's series is not a file name of the directory";
    }
  }
  return {};
}

std::string dumped(const Json& j, int indent = -1) {
  // Names are the drive file's bytes: invalid UTF-8 is replaced, not thrown at.
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

std::vector<std::vector<double>> decimateMinMax(const std::vector<std::vector<double>>& columns,
                                                std::size_t buckets) {
  const std::size_t n = columns.empty() ? 0 : columns[0].size();
  if (buckets == 0 || 2 * buckets >= n) return columns;
  std::vector<std::vector<double>> out(columns.size());
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * n / buckets, last = (b + 1) * n / buckets - 1;
    out[0].push_back(columns[0][first]);
    out[0].push_back(columns[0][last]);
    for (std::size_t c = 1; c < columns.size(); ++c) {
      const auto begin = columns[c].begin() + static_cast<std::ptrdiff_t>(first);
      const auto end = columns[c].begin() + static_cast<std::ptrdiff_t>(last) + 1;
      const auto [low, high] = std::minmax_element(begin, end);
      const bool lowFirst = low <= high;
      out[c].push_back(lowFirst ? *low : *high);
      out[c].push_back(lowFirst ? *high : *low);
    }
  }
  return out;
}

namespace {
ReportOutcome reportOf(const ReportRequest& request) {
  ReportOutcome outcome;
  const fs::path dir(request.directory);
  const std::string shown = request.directory;
  // Not while a run writes the directory (it holds the lock exclusively).
  const int lock = ::open(request.directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock >= 0 && flock(lock, LOCK_SH | LOCK_NB) != 0) {
    ::close(lock);
    outcome.error = shown + " is in use by a run: write its report when the run is done";
    return outcome;
  }
  struct Unlock {
    int fd;
    ~Unlock() {
      if (fd >= 0) ::close(fd);
    }
  } unlock{lock};
  const ManifestInfo manifest = readManifestInfo(request.directory);
  if (!manifest.exists) {
    outcome.error = shown + " is not a beltc results directory (it has no manifest.txt)";
    return outcome;
  }
  if (!manifest.valid) {
    outcome.error = shown +
                    "/manifest.txt is not of this beltc's results format: the results are "
                    "of another beltc; run the drive again";
    return outcome;
  }
  std::string summaryText;
  if (!readText(dir / kSummaryJson, summaryText)) {
    outcome.error = shown + " has no summary.json: its results are of an older beltc (before " +
                    "0.1.0's summary.json) or of rigs only; run the drive again";
    return outcome;
  }
  Json summary = Json::parse(summaryText, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) {
    outcome.error = shown + "/summary.json is truncated or not JSON: run the drive again";
    return outcome;
  }
  const std::string format = member(summary, "format");
  const std::string version = member(summary, "beltc");
  if (format != kSummaryFormat || version != request.version) {
    outcome.error = shown + " holds results of beltc " + (version.empty() ? "?" : version) + " (" +
                    (format.empty() ? "no format" : format) + "); this is beltc " +
                    std::string(request.version) + " (" + kSummaryFormat + "): run the drive again";
    return outcome;
  }
  if (const std::string problem = structureProblem(summary); !problem.empty()) {
    outcome.error = shown + "/summary.json is not as beltc " + std::string(request.version) +
                    " writes it (" + problem + "): run the drive again";
    return outcome;
  }
  const std::string identity = member(summary, "identity");
  if (identity != manifest.program) {
    outcome.error = shown + "/summary.json is of another run than its manifest.txt (identity " +
                    identity + ", the manifest's " + manifest.program + "): run the drive again";
    return outcome;
  }
  if (!request.identity.empty() && identity != request.identity) {
    outcome.error = shown + " holds results of another drive: " + member(summary, "source") +
                    " (drive " + member(summary, "drive") + ", content hash " +
                    member(summary, "source_hash") + "), not of " + request.driveFile +
                    " as it is now; run it again";
    return outcome;
  }
  if (manifest.end != "complete")
    outcome.warnings.push_back(
        manifest.end == "interrupted"
            ? "the run was interrupted: the operating points not run have no results"
            : "the run did not finish (manifest.txt has no end): its results may be incomplete");

  // The run time of each point (the manifest's: summary.json stays the
  // same from run to run).
  for (Json& p : summary["operating_points"]) {
    p["run_time_s"] = nullptr;
    for (const auto& [key, run] : manifest.runs)
      if (key.first == member(p, "analysis") &&
          std::strtod(key.second.c_str(), nullptr) == p["speed_rpm"].get<double>() &&
          run.size() == 4)
        p["run_time_s"] = std::strtod(run[3].c_str(), nullptr);
  }

  // The series: read whole, then decimated to the budget.
  struct PointSeries {
    std::size_t point;
    Series series;
  };
  std::vector<PointSeries> all;
  const std::size_t expectedColumns = summary["series_columns"].size();
  std::size_t samples = 0;
  const Json& points = summary["operating_points"];
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Json& p = points[k];
    const std::string file = member(p, "series");
    if (file.empty()) continue;
    std::string text;
    if (!readText(dir / file, text)) {
      outcome.warnings.push_back(file + " is missing: " + member(p, "analysis") + " at " +
                                 dumped(p["speed_rpm"]) + " rpm has no time traces");
      continue;
    }
    Series s = readSeries(text);
    if (!s.header.empty() && s.header.size() != expectedColumns) {
      outcome.warnings.push_back(file + " has " + std::to_string(s.header.size()) +
                                 " columns, summary.json names " + std::to_string(expectedColumns) +
                                 ": left out");
      continue;
    }
    if (!s.problem.empty())
      outcome.warnings.push_back(file + " is truncated: " + s.problem + "; its traces stop at " +
                                 (s.rows ? dumped(Json(s.columns[0].back())) + " s" : "the start"));
    if (s.rows == 0) continue;
    samples += s.rows * s.header.size();
    all.push_back({k, std::move(s)});
  }
  const std::size_t budget = request.seriesBudget * 3 / 16;  // floats
  // When they must be cut: the longest series cut to the same number of
  // rows, as many as the budget leaves once the shorter ones are whole; at
  // fewest 500 rows a series, and then only as many series as fit (spread
  // over the points).
  std::vector<std::size_t> keep(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) keep[i] = i;
  std::size_t rowsEach = 0;  // 0: not decimated
  if (samples > budget && !all.empty()) {
    const std::size_t width = all[0].series.header.size();
    std::vector<std::size_t> lengths;
    for (const PointSeries& ps : all) lengths.push_back(ps.series.rows);
    std::sort(lengths.begin(), lengths.end());
    std::size_t rowsLeft = budget / width;
    rowsEach = rowsLeft / lengths.size();
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      rowsEach = rowsLeft / (lengths.size() - i);
      if (lengths[i] > rowsEach) break;
      rowsLeft -= lengths[i];
    }
    if (rowsEach < 500) {
      rowsEach = 500;
      const std::size_t fit = std::max<std::size_t>(1, budget / (width * rowsEach));
      keep.clear();
      for (std::size_t j = 0; j < fit && j < all.size(); ++j)
        keep.push_back(fit == 1 ? 0 : j * (all.size() - 1) / (fit - 1));
      keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    }
  }
  Json series = Json::array();
  for (const std::size_t i : keep) {
    const PointSeries& ps = all[i];
    const std::size_t rows = ps.series.rows;
    const bool cut = rowsEach && rows > rowsEach;
    const std::vector<std::vector<double>> columns =
        cut ? decimateMinMax(ps.series.columns, rowsEach / 2) : ps.series.columns;
    Json cols = Json::array();
    for (const std::vector<double>& c : columns) cols.push_back(base64Floats(c));
    series.push_back({{"point", ps.point},
                      {"rows", rows},
                      {"shown", columns[0].size()},
                      {"decimated", cut},
                      {"columns", cols}});
  }

  Json data = {{"summary", summary}, {"series", series}, {"series_points", all.size()}};
  // What beltc run and sim write beside the summary.
  std::string text;
  if (readText(dir / "design.json", text)) {
    Json design = Json::parse(text, nullptr, false);
    if (design.is_discarded())
      outcome.warnings.push_back("design.json is truncated or not JSON: no design table");
    else
      data["design"] = design;
  }
  if (readText(dir / "modes.json", text)) {
    Json modes = Json::parse(text, nullptr, false);
    if (modes.is_discarded())
      outcome.warnings.push_back("modes.json is truncated or not JSON: no Campbell diagram");
    else
      data["modes"] = modes;
  }
  data["warnings"] = outcome.warnings;

  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<title>beltc report</title>\n";  // the drive's name: report.js
  html += "<style>\n" + std::string(assetText("uplot.css")) + "\n</style>\n";
  html += "<style>\n" + std::string(assetText("report.css")) + "\n</style>\n";
  html += "<script>\n" + std::string(assetText("uplot.js")) + "\n</script>\n";
  html += "</head>\n<body>\n<noscript>The report draws its plots with JavaScript.</noscript>\n";
  html += "<script type=\"application/json\" id=\"beltc-data\">" + scriptSafe(dumped(data)) +
          "</script>\n";
  html += "<script>\n" + std::string(assetText("report.js")) + "\n</script>\n";
  html += "</body>\n</html>\n";
  if (!writeFileAtomically((dir / kReportFile).string(), html, outcome.error)) return outcome;
  outcome.written = true;
  outcome.bytes = html.size();
  return outcome;
}
}  // namespace

ReportOutcome writeReport(const ReportRequest& request) {
  try {
    return reportOf(request);
  } catch (const std::bad_alloc&) {
    ReportOutcome outcome;
    outcome.error = "out of memory writing the report of " + request.directory;
    return outcome;
  } catch (const std::exception& e) {
    // What the checks above let through (summary.json's members are checked
    // before they are read): a message, never a crash.
    ReportOutcome outcome;
    outcome.error = "cannot write the report of " + request.directory + ": " + e.what();
    return outcome;
  }
}

}  // namespace beltc::rt
