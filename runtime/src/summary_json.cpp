#include "beltc/runtime/summary_json.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "beltc/runtime/files.hpp"
#include "beltc/runtime/output.hpp"

namespace beltc::rt {

namespace {
using Json = nlohmann::ordered_json;

constexpr double kRpmPerRadPerSecond = 30 / 3.14159265358979323846;

// A cell of summary.csv as a JSON value: its number (the text is the
// shortest that reads back as the double; so does JSON's), or null.
Json number(const std::string& cell) {
  if (cell.empty()) return nullptr;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || !std::isfinite(v)) return cell;
  return v;
}

Json columnJson(const SummaryColumn& c, const std::map<std::string, std::string>& kinds) {
  Json j = {{"name", c.name()}, {"element", c.element}};
  const auto kind = kinds.find(c.element);
  j["kind"] = kind == kinds.end() ? Json() : Json(kind->second);
  j["quantity"] = c.quantity.empty() ? Json() : Json(c.quantity);
  j["statistic"] = c.statistic.empty() ? Json() : Json(c.statistic);
  j["unit"] = c.unit;
  return j;
}

Json analysisJson(const AnalysisSpec& a) {
  Json speeds = Json::array();
  for (const double s : a.speeds) speeds.push_back(s * kRpmPerRadPerSecond);
  return {{"name", a.name},
          {"speeds_rpm", speeds},
          {"settle", a.settle},
          {"settle_unit", a.settleInCycles ? "cycles" : "s"},
          {"record", a.record},
          {"record_unit", a.recordInCycles ? "cycles" : "s"},
          {"output_every_s", a.outputInterval},
          {"integrator", integratorName(a.integrator)},
          {"relative_tolerance", a.relativeTolerance},
          {"absolute_tolerance", a.absoluteTolerance},
          {"uniform_crank", a.uniformCrank},
          {"modes", a.modes}};
}

std::vector<std::string> splitWarnings(const std::string& text) {
  std::vector<std::string> list;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find("; ", start);
    if (end == std::string::npos) end = text.size();
    list.push_back(text.substr(start, end - start));
    start = end + 2;
  }
  return list;
}
}  // namespace

bool writeSummaryJson(const ResultsDirectory& directory, const RunOptions& options,
                      const std::vector<OutputColumn>& columns,
                      const std::vector<AnalysisSpec>& analyses,
                      const std::vector<SummaryPoint>& points, std::string& error) {
  const ProgramInfo& program = directory.program();
  Json description = Json::object();
  if (!program.description.empty())
    description = Json::parse(program.description.begin(), program.description.end());
  std::map<std::string, std::string> kinds;
  if (description.contains("elements"))
    for (const Json& e : description["elements"])
      kinds[e["name"].get<std::string>()] = e["kind"].get<std::string>();

  Json j;
  j["format"] = kSummaryFormat;
  j["drive"] = program.drive;
  j["source"] = program.source;
  j["source_hash"] = program.sourceHash;
  j["identity"] = program.identity;
  j["beltc"] = program.version;
  j["settings"] = {
      {"series", options.writeSeries},
      {"analysis", options.onlyAnalysis.empty() ? Json() : Json(options.onlyAnalysis)}};
  j["model"] = description;
  Json analysisList = Json::array();
  for (const AnalysisSpec& a : analyses)
    if (options.onlyAnalysis.empty() || a.name == options.onlyAnalysis)
      analysisList.push_back(analysisJson(a));
  j["analyses"] = analysisList;

  const std::vector<SummaryColumn> summary = summaryColumns(columns);
  Json summaryList = Json::array();
  for (const SummaryColumn& c : summary) summaryList.push_back(columnJson(c, kinds));
  j["columns"] = summaryList;
  Json seriesColumns = Json::array({{{"name", "time"}, {"unit", "s"}}});
  for (const OutputColumn& c : columns) seriesColumns.push_back(columnJson(seriesColumn(c), kinds));
  j["series_columns"] = seriesColumns;

  Json list = Json::array();
  for (const SummaryPoint& p : points) {
    const TaskOutcome& o = *p.outcome;
    const std::vector<std::string>& cells = o.cells;  // analysis, speed, status, values, warnings
    Json point = {{"analysis", p.analysis->name},
                  {"speed_rpm", number(cells.at(1))},
                  {"status", cells.at(2)},
                  {"series", o.interrupted || p.seriesFile.empty() ? Json() : Json(p.seriesFile)}};
    Json values = Json::object();
    for (std::size_t i = 0; i < summary.size() && i + 4 < cells.size(); ++i)
      values[summary[i].name()] = number(cells[i + 3]);
    point["values"] = values;
    point["warnings"] = splitWarnings(cells.back());
    // What running it took (null for a point not run); its run time is in
    // the manifest only, so that the file does not change from run to run.
    const std::vector<std::string>& run = o.run;
    const auto count = [&](std::size_t i) {
      const Json v = run.size() == 4 ? number(run[i]) : Json();
      return v.is_number() ? Json(static_cast<long>(v.get<double>())) : Json();
    };
    point["steps"] = count(0);
    point["rejected_steps"] = count(1);
    point["events"] = count(2);
    list.push_back(point);
  }
  j["operating_points"] = list;
  // (names are the drive file's bytes: invalid UTF-8 is replaced, not thrown at)
  return writeFileAtomically(directory.path(kSummaryJson),
                             j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n", error);
}

}  // namespace beltc::rt
