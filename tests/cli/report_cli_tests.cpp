// summary.json and `beltc report` end to end (docs/results.md, "summary.json"
// and "The report"): the same numbers as summary.csv with the metadata, and
// the report's refusals and partial reports. What the page shows is checked
// in a browser by tests/report/report_test.py.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "beltc/runtime/report.hpp"
#include "test_paths.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace {
namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string beltc() {
  return testing::beltcBinary();
}

fs::path workDirectory() {
  return testing::freshDirectory(
      "beltc-report-" +
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

Json readJson(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

// The two-pulley drive simulated by the interpreter into DIR/results.
fs::path simulated(const fs::path& dir, const std::string& example = "two-pulley.belt") {
  const fs::path out = dir / "results";
  const ProcessResult r = runProcess({beltc(), "sim", testing::sourcePath("examples/" + example),
                                      "--out", out.string(), "--quiet"},
                                     true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return out;
}

ProcessResult report(const fs::path& dir, const std::string& drive = "") {
  std::vector<std::string> args = {beltc(), "report", dir.string()};
  if (!drive.empty()) args.push_back(testing::sourcePath("examples/" + drive));
  return runProcess(args, true);
}

TEST(SummaryJson, HoldsSummaryCsvsNumbersAndWhatAScriptNeedsToReadThem) {
  const fs::path out = simulated(workDirectory(), "reference.belt");
  const Json j = readJson(out / "summary.json");
  EXPECT_EQ(j["format"], "beltc summary 1");
  EXPECT_EQ(j["drive"], "Reference");
  EXPECT_EQ(j["source"], "reference.belt");
  EXPECT_EQ(j["beltc"], BELTC_VERSION);
  // The identity is the manifest's (the one --resume and the report go by).
  const std::string manifest = testing::readFile((out / "manifest.txt").string());
  EXPECT_NE(manifest.find("program\t" + j["identity"].get<std::string>() + "\n"),
            std::string::npos);
  ASSERT_EQ(j["analyses"].size(), 2u);
  EXPECT_EQ(j["analyses"][1]["name"], "Sweep");
  EXPECT_EQ(j["analyses"][1]["speeds_rpm"].size(), 5u);
  EXPECT_EQ(j["analyses"][1]["record"], 2.0);
  EXPECT_EQ(j["analyses"][1]["record_unit"], "cycles");
  EXPECT_EQ(j["analyses"][1]["output_every_s"], 2e-4);
  EXPECT_EQ(j["analyses"][1]["integrator"], "dopri5");

  // Every number of summary.csv, the same double, under the column's name
  // without its unit; each column's element, kind, quantity, statistic, unit.
  const auto rows = testing::readCsv((out / "summary.csv").string());
  const auto& header = rows[0];
  ASSERT_EQ(j["columns"].size(), header.size() - 4);  // analysis, speed, status, warnings
  for (std::size_t c = 3; c + 1 < header.size(); ++c) {
    const Json& column = j["columns"][c - 3];
    EXPECT_EQ(column["name"].get<std::string>() + " [" + column["unit"].get<std::string>() + "]",
              header[c]);
  }
  ASSERT_EQ(j["operating_points"].size(), rows.size() - 1);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const Json& p = j["operating_points"][r - 1];
    EXPECT_EQ(p["analysis"], rows[r][0]);
    EXPECT_EQ(p["status"], rows[r][2]);
    EXPECT_GT(p["steps"].get<long>(), 0);
    EXPECT_GE(p["events"].get<long>(), 0);
    for (std::size_t c = 3; c + 1 < header.size(); ++c) {
      const Json& v = p["values"][j["columns"][c - 3]["name"].get<std::string>()];
      EXPECT_EQ(v.get<double>(), std::strtod(rows[r][c].c_str(), nullptr)) << header[c];
    }
  }
  const auto kindOf = [&](const std::string& name) {
    for (const Json& c : j["columns"])
      if (c["name"] == name)
        return c["kind"].get<std::string>() + "/" + c["quantity"].get<std::string>() + "/" +
               (c["statistic"].is_null() ? "-" : c["statistic"].get<std::string>()) + "/" +
               c["unit"].get<std::string>();
    return std::string("absent");
  };
  EXPECT_EQ(kindOf("AC->Crank.force.max"), "span/force/max/N");
  EXPECT_EQ(kindOf("Crank.speed_irregularity"), "pulley/speed_irregularity/-/%");
  EXPECT_EQ(kindOf("Tensioner.angle.amplitude"), "tensioner/angle/amplitude/deg");
  EXPECT_EQ(kindOf("OAP.engaged.fraction"), "clutch/engaged/fraction/%");
  EXPECT_EQ(kindOf("AlternatorRotor.speed.mean"), "rotor/speed/mean/rpm");
  // The layout a report draws.
  EXPECT_EQ(j["model"]["pulleys"].size(), 7u);
  EXPECT_EQ(j["model"]["tensioners"][0]["type"], "mechanical");
  EXPECT_EQ(j["model"]["spans"][0]["name"], "Crank->TensionerPulley");
}

TEST(ReportCommand, WritesOneFileThatNeedsNoOtherAndRefusesAnotherDrivesResults) {
  const fs::path dir = workDirectory();
  const fs::path out = simulated(dir);
  const ProcessResult ok = report(out, "two-pulley.belt");
  ASSERT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_NE(ok.output.find("report in " + out.string() + "/report.html"), std::string::npos);
  const std::string page = testing::readFile((out / "report.html").string());
  // Self-contained: the plotting library inlined, nothing fetched.
  EXPECT_NE(page.find("uPlot"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("fetch("), std::string::npos);
  EXPECT_EQ(page.find("XMLHttpRequest"), std::string::npos);

  const ProcessResult other = report(out, "three-pulley.belt");
  EXPECT_EQ(other.exitCode, 1);
  EXPECT_NE(other.output.find("holds results of another drive: two-pulley.belt"), std::string::npos)
      << other.output;
  EXPECT_NE(other.output.find("three-pulley.belt as it is now"), std::string::npos);
}

TEST(ReportCommand, RefusesResultsOfAnotherBeltcAndDirectoriesThatHoldNone) {
  const fs::path dir = workDirectory();
  const fs::path out = simulated(dir);
  Json j = readJson(out / "summary.json");
  j["beltc"] = "0.0.9";
  std::ofstream(out / "summary.json") << j.dump();
  ProcessResult r = report(out);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("holds results of beltc 0.0.9"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("this is beltc " BELTC_VERSION), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "report.html"));

  fs::remove(out / "summary.json");  // as an older beltc left it
  r = report(out);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("has no summary.json: its results are of an older beltc"),
            std::string::npos)
      << r.output;

  // Not while a run holds the directory.
  const int fd = ::open(out.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  r = report(out);
  close(fd);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find(out.string() + " is in use by a run"), std::string::npos) << r.output;

  fs::create_directories(dir / "empty");
  r = report(dir / "empty");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("is not a beltc results directory"), std::string::npos) << r.output;
}

// A summary.json whose members are not as beltc writes them is refused with
// a message, never a crash; nor does a series name lead out of the directory.
TEST(ReportCommand, RefusesASummaryJsonOfAnotherShape) {
  const fs::path out = simulated(workDirectory());
  const Json original = readJson(out / "summary.json");
  const auto refused = [&](const std::function<void(Json&)>& change, const std::string& why) {
    Json j = original;
    change(j);
    std::ofstream(out / "summary.json", std::ios::trunc) << j.dump();
    const ProcessResult r = report(out);
    EXPECT_EQ(r.exitCode, 1) << why << ": " << r.output;
    EXPECT_NE(r.output.find("summary.json is not as beltc " BELTC_VERSION " writes it (" + why),
              std::string::npos)
        << r.output;
  };
  refused([](Json& j) { j["operating_points"] = 3; }, "`operating_points` is not a list");
  refused([](Json& j) { j["operating_points"][0] = "x"; }, "`operating_points` is not a list");
  refused([](Json& j) { j["operating_points"][0]["values"] = 1; },
          "an operating point lacks its analysis, speed, status or values");
  refused([](Json& j) { j["operating_points"][0]["series"] = "../../etc/passwd"; },
          "an operating point's series is not a file name of the directory");
  refused([](Json& j) { j["series_columns"][1].erase("name"); }, "a series column has no name");
  refused([](Json& j) { j.erase("model"); }, "`model` is not a record");
  Json j = original;
  j["beltc"] = 7;  // of the wrong type: taken as no version
  std::ofstream(out / "summary.json", std::ios::trunc) << j.dump();
  const ProcessResult r = report(out);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("holds results of beltc ?"), std::string::npos) << r.output;
}

// `--analysis RIG` with --report runs the rig only: no design, no report, and
// nothing left that the next run would refuse to overwrite.
TEST(ReportCommand, ARigRunAloneWritesNoReportAndNoDesign) {
  const fs::path dir = workDirectory();
  const std::string drive = testing::sourcePath("tests/differential/drives/tensioner-and-rig.belt");
  ProcessResult r = runProcess({beltc(), "sim", drive, "--analysis", "Mapping", "--report",
                                "--quiet", "--out", (dir / "out").string()},
                               true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/design.json"));
  EXPECT_FALSE(fs::exists(dir / "out/report.html"));
  r = runProcess({beltc(), "sim", drive, "--report", "--quiet", "--out", (dir / "out").string()},
                 true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/design.json"));
  EXPECT_TRUE(fs::exists(dir / "out/report.html"));
}

TEST(ReportCommand, MissingOrTruncatedFilesGiveAReportOfTheRestAndWarningsNamingThem) {
  const fs::path dir = workDirectory();
  const fs::path out = simulated(dir, "three-pulley.belt");
  const Json j = readJson(out / "summary.json");
  std::vector<std::string> series;
  for (const Json& p : j["operating_points"]) series.push_back(p["series"].get<std::string>());
  ASSERT_GE(series.size(), 2u);
  // One series missing, one cut in the middle of a line, design.json cut.
  fs::remove(out / series[0]);
  const std::string text = testing::readFile((out / series[1]).string());
  std::ofstream(out / series[1], std::ios::trunc) << text.substr(0, text.size() / 2 + 3);
  const std::string design = testing::readFile((out / "design.json").string());
  std::ofstream(out / "design.json", std::ios::trunc) << design.substr(0, design.size() / 3);

  const ProcessResult r = report(out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("warning: report: " + series[0] + " is missing"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("warning: report: " + series[1] + " is truncated"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("warning: report: design.json is truncated"), std::string::npos)
      << r.output;
  // The page says so too.
  const std::string page = testing::readFile((out / "report.html").string());
  EXPECT_NE(page.find(series[0] + " is missing"), std::string::npos);
}

TEST(ReportCommand, ABuiltProgramWritesItsReportWithReport) {
  const fs::path dir = workDirectory();
  setenv("BELTC_CACHE_DIR", (dir / "cache").c_str(), 1);
  const fs::path program = dir / "two-pulley";
  ProcessResult r = runProcess(
      {beltc(), "build", testing::sourcePath("examples/two-pulley.belt"), "-o", program.string()},
      true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = runProcess({program.string(), "--out", (dir / "results").string(), "--report"}, true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("report in " + (dir / "results").string() + "/report.html"),
            std::string::npos)
      << r.output;
  // The program cannot lay out the design: its report says so, without a warning.
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_NE(testing::readFile((dir / "results/report.html").string()).find("No design.json"),
            std::string::npos);
}

// On a terminal (a pty from script(1)) a run shows one progress line,
// redrawn in place and cleared before each point's own line; in a pipe, or
// with --quiet, there is none.
TEST(Progress, ALineRedrawnInPlaceOnATerminalAndNoneInAPipe) {
  const fs::path dir = workDirectory();
  const fs::path drive = dir / "long-sweep.belt";
  std::ofstream(drive) << testing::referenceWithSweep(100, 60);
  const std::string command =
      beltc() + " sim " + drive.string() + " -j2 --out " + (dir / "results").string();
  const ProcessResult terminal =
      runProcess({"script", "-qfec", command, (dir / "typescript").string()}, true);
  ASSERT_EQ(terminal.exitCode, 0) << terminal.output;
  EXPECT_NE(terminal.output.find("operating points done"), std::string::npos) << terminal.output;
  EXPECT_NE(terminal.output.find("of 12 operating points done"), std::string::npos);
  EXPECT_NE(terminal.output.find("; running Sweep "), std::string::npos);
  EXPECT_NE(terminal.output.find(" s left"), std::string::npos);
  // Each redraw starts by clearing the line, and no point's own line shares
  // a line with the progress line (the terminal shows \n as \r\n).
  std::string shown = terminal.output;
  for (std::size_t at; (at = shown.find("\r\n")) != std::string::npos;) shown.replace(at, 2, "\n");
  const std::string clear = "\r\033[K";
  ASSERT_NE(shown.find(clear), std::string::npos);
  int redraws = 0;
  for (std::size_t start = 0; start < shown.size();) {
    std::size_t end = shown.find(clear, start);
    if (end == std::string::npos) end = shown.size();
    const std::string piece = shown.substr(start, end - start);
    if (piece.find("operating points done") != std::string::npos) {
      ++redraws;
      EXPECT_EQ(piece.find('\n'), std::string::npos) << piece;
    }
    start = end + clear.size();
  }
  EXPECT_GE(redraws, 2);
  EXPECT_NE(shown.find("Sweep at 1700 rpm: "), std::string::npos) << shown;
  const ProcessResult pipe =
      runProcess({beltc(), "sim", drive.string(), "-j2", "--out", (dir / "piped").string()}, true);
  ASSERT_EQ(pipe.exitCode, 0) << pipe.output;
  EXPECT_EQ(pipe.output.find("operating points done"), std::string::npos) << pipe.output;
  EXPECT_EQ(pipe.output.find('\r'), std::string::npos);
  const ProcessResult quiet =
      runProcess({"script", "-qfec", command + " --quiet", (dir / "typescript").string()}, true);
  EXPECT_EQ(quiet.output.find("operating points done"), std::string::npos) << quiet.output;
}

// Min/max decimation keeps every column's least and greatest value, in the
// order they occur, and the first and last instants.
TEST(ReportDecimation, KeepsEveryPeakAndTheOrderOfEachRunsExtremes) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 1);
  const std::size_t n = 100000;
  std::vector<std::vector<double>> columns(3, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    columns[0][i] = 1e-4 * static_cast<double>(i);
    columns[1][i] = std::sin(1e-3 * static_cast<double>(i)) + 0.01 * noise(random);
    columns[2][i] = noise(random);
  }
  columns[1][54321] = 40;   // a one-sample spike
  columns[2][99999] = -30;  // at the very end
  const auto d = rt::decimateMinMax(columns, 1000);
  ASSERT_EQ(d[0].size(), 2000u);
  EXPECT_EQ(d[0].front(), columns[0].front());
  EXPECT_EQ(d[0].back(), columns[0].back());
  for (std::size_t c = 1; c < 3; ++c) {
    EXPECT_EQ(*std::max_element(d[c].begin(), d[c].end()),
              *std::max_element(columns[c].begin(), columns[c].end()));
    EXPECT_EQ(*std::min_element(d[c].begin(), d[c].end()),
              *std::min_element(columns[c].begin(), columns[c].end()));
  }
  EXPECT_EQ(*std::max_element(d[1].begin(), d[1].end()), 40.0);
  EXPECT_EQ(d[2].back(), -30.0);
  // Short series are left as they are.
  EXPECT_EQ(rt::decimateMinMax(columns, n).size(), 3u);
  EXPECT_EQ(rt::decimateMinMax(columns, n)[1], columns[1]);
}

}  // namespace
}  // namespace beltc
