// `beltc design` end to end: the table on the terminal, design.csv and
// design.json with --out (the same numbers in both), the exit status of a
// design that does not close, and the files it refuses. `beltc modes` the
// same way: modes.csv, campbell.csv and modes.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "beltc/runtime/format.hpp"
#include "test_paths.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace {
namespace fs = std::filesystem;

std::string beltc() {
  return testing::beltcBinary();
}

fs::path workDirectory() {
  return testing::freshDirectory(
      "beltc-design-" +
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

// design.csv's rows by analysis, speed, element and quantity.
std::map<std::string, std::string> csvValues(const fs::path& file) {
  std::map<std::string, std::string> values;
  const auto rows = testing::readCsv(file.string());
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].size() == 6)
      values[rows[i][0] + "|" + rows[i][1] + "|" + rows[i][2] + "|" + rows[i][3]] = rows[i][5];
  return values;
}

TEST(DesignCommand, WritesTheSameNumbersToTheTerminalTheCsvAndTheJson) {
  const fs::path dir = workDirectory();
  const ProcessResult r = runProcess(
      {beltc(), "design", testing::sourcePath("examples/reference.belt"), "--out", dir.string()},
      true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("Idle at 800 rpm: closes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Sweep at 1700 rpm: closes"), std::string::npos) << r.output;

  std::ifstream in(dir / "design.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["drive"], "Reference");
  EXPECT_EQ(json["closes"], true);
  EXPECT_EQ(json["belt"]["friction"], 0.8);
  // Idle at 800 rpm, the sweep from 700 to 1700 rpm in steps of 250.
  const auto& points = json["operating_points"];
  ASSERT_EQ(points.size(), 6u);
  const std::map<std::string, std::string> csv = csvValues(dir / "design.csv");
  int compared = 0;
  for (const auto& p : points) {
    const std::string at =
        p["analysis"].get<std::string>() + "|" + rt::roundTrip(p["speed_rpm"].get<double>());
    ASSERT_EQ(csv.at(at + "||status"), "closes");
    ASSERT_EQ(p["pulleys"].size(), 7u);
    ASSERT_EQ(p["spans"].size(), 7u);
    for (const auto& q : p["pulleys"]) {
      const std::string e = at + "|pulley " + q["name"].get<std::string>() + "|";
      EXPECT_EQ(std::stod(csv.at(e + "hub load")), q["hub_load_N"].get<double>());
      EXPECT_EQ(std::stod(csv.at(e + "slip margin")), q["slip_margin"].get<double>());
      EXPECT_GT(q["slip_margin"].get<double>(), 1);
      ++compared;
    }
    const auto& arm = p["tensioners"][0];
    EXPECT_EQ(std::stod(csv.at(at + "|tensioner Tensioner|take-up")),
              arm["take_up_mm_per_deg"].get<double>());
  }
  EXPECT_EQ(compared, 42);
}

TEST(DesignCommand, ADesignThatDoesNotCloseSaysWhyAndExitsWithTwo) {
  const fs::path dir = workDirectory();
  std::string text = testing::readExample("two-pulley.belt");
  // The alternator's load raised until its pulley slips (its wrap of 165 deg
  // allows e^(0.8 beta) = 10.0, the crank's of 195 deg 15.2; at 13.8 N*m the
  // spans carry about 551 and 49 N, a ratio of 12.3 less m'v^2).
  const std::string load = "load = ";
  const std::size_t at = text.find(load, text.find("pulley Alternator"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "load = 13.8 N*m");
  std::ofstream(dir / "slipping.belt") << text;
  const ProcessResult r = runProcess(
      {beltc(), "design", (dir / "slipping.belt").string(), "--out", (dir / "out").string()}, true);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find(": does not close\n  - pulley Alternator slips"), std::string::npos)
      << r.output;
  std::ifstream in(dir / "out" / "design.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["closes"], false);
  EXPECT_EQ(json["operating_points"][0]["closes"], false);
  EXPECT_FALSE(json["operating_points"][0]["problems"].empty());
}

TEST(DesignCommand, RefusesAFileOfRigsAndOneWithoutAnalyses) {
  const fs::path dir = workDirectory();
  ProcessResult r =
      runProcess({beltc(), "design", testing::sourcePath("examples/rig-mechanical.belt")}, true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("holds test rigs only: it has no drive to lay out"), std::string::npos)
      << r.output;
  std::string text = testing::readExample("two-pulley.belt");
  text.erase(text.find("  analysis"), text.rfind('}') - text.find("  analysis"));
  std::ofstream(dir / "still.belt") << text;
  r = runProcess({beltc(), "design", (dir / "still.belt").string()}, true);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("has no analysis: the design is laid out at the speeds of its analyses"),
            std::string::npos)
      << r.output;
}

TEST(ModesCommand, WritesTheSameModesToTheCsvTheCampbellDiagramAndTheJson) {
  const fs::path dir = workDirectory();
  const ProcessResult r = runProcess(
      {beltc(), "modes", testing::sourcePath("examples/reference.belt"), "--out", dir.string()},
      true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("Idle at 800 rpm\n  arms free:\n"), std::string::npos) << r.output;
  std::ifstream in(dir / "modes.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["drive"], "Reference");
  EXPECT_EQ(json["excitation_orders"], nlohmann::json::array({2.0, 4.0}));
  const auto& points = json["operating_points"];
  ASSERT_EQ(points.size(), 6u);
  // campbell.csv: a row per operating point, set and mode, as the JSON has them.
  std::map<std::string, double> campbell;
  const auto rows = testing::readCsv((dir / "campbell.csv").string());
  ASSERT_EQ(rows[0].size(), 6u);
  for (std::size_t i = 1; i < rows.size(); ++i)
    campbell[rows[i][0] + "|" + rows[i][1] + "|" + rows[i][2] + "|" + rows[i][3]] =
        std::stod(rows[i][4]);
  std::size_t modes = 0;
  for (const auto& p : points) {
    ASSERT_EQ(p["linearised"], true);
    for (const auto& [set, key] :
         {std::pair<std::string, std::string>{"free", "arms_free"}, {"stuck", "arms_stuck"}}) {
      const auto& list = p[key]["modes"];
      ASSERT_FALSE(list.empty());
      for (std::size_t k = 0; k < list.size(); ++k, ++modes) {
        const std::string at = p["analysis"].get<std::string>() + "|" +
                               rt::roundTrip(p["speed_rpm"].get<double>()) + "|" + set + "|" +
                               std::to_string(k + 1);
        EXPECT_EQ(campbell.at(at), list[k]["frequency_Hz"].get<double>()) << at;
        if (k > 0) {
          EXPECT_GE(list[k]["frequency_Hz"].get<double>(),
                    list[k - 1]["frequency_Hz"].get<double>());
        }
      }
    }
  }
  EXPECT_EQ(campbell.size(), modes);
  // Each resonance: where its mode's line in campbell.csv, linear between
  // the sweep's neighbouring speeds (700 to 1700 rpm, 250 apart), meets the
  // order's, k n / 60.
  ASSERT_FALSE(json["resonances"].empty());
  for (const auto& res : json["resonances"]) {
    EXPECT_EQ(res["analysis"], "Sweep");
    const double n = res["speed_rpm"].get<double>(), k = res["order"].get<double>();
    ASSERT_GT(n, 700);
    ASSERT_LT(n, 1700);
    const double below = 700 + 250 * std::floor((n - 700) / 250);
    const std::string line =
        "|" + res["set"].get<std::string>() + "|" + std::to_string(res["mode"].get<int>());
    const double f0 = campbell.at("Sweep|" + rt::roundTrip(below) + line);
    const double f1 = campbell.at("Sweep|" + rt::roundTrip(below + 250) + line);
    const double f = f0 + (f1 - f0) * (n - below) / 250;
    EXPECT_NEAR(k * n / 60, f, 1e-9 * f) << line;
    EXPECT_NEAR(res["frequency_Hz"].get<double>(), f, 1e-9 * f) << line;
  }
}

// `modes = true` on an analysis: beltc sim and beltc run write its modes
// beside the summary, the rows `beltc modes` has for that analysis; the next
// run without it removes them (the results directory's manifest lists them).
TEST(ModesCommand, AnAnalysisWithModesHasThemWrittenBesideItsSummary) {
  const fs::path dir = workDirectory();
  std::string text = testing::readExample("two-pulley.belt");
  const std::size_t idle = text.find("analysis Idle {");
  ASSERT_NE(idle, std::string::npos);
  text.insert(text.find('\n', idle) + 1, "    modes = true\n");
  text.insert(text.rfind('}'), "  analysis Other { speed = 900 rpm  settle = 2 cycles }\n");
  std::ofstream(dir / "two.belt") << text;
  const std::string file = (dir / "two.belt").string();
  ProcessResult r = runProcess({beltc(), "modes", file, "--out", (dir / "modes").string()}, true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string expected;
  for (const auto& row : testing::readCsv((dir / "modes" / "campbell.csv").string()))
    if (row[0] != "Other") {
      for (std::size_t i = 0; i < row.size(); ++i) expected += (i ? "," : "") + row[i];
      expected += "\n";
    }
  ASSERT_NE(expected.find("\nIdle,800,free,1,"), std::string::npos) << expected;
  for (const char* command : {"sim", "run"}) {
    const fs::path out = dir / command;
    r = runProcess({beltc(), command, file, "--out", out.string(), "--no-series"}, true);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("linear modes in " + out.string() +
                            "/ (modes.csv, campbell.csv, modes.json)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(testing::readFile((out / "campbell.csv").string()), expected) << command;
    EXPECT_TRUE(fs::exists(out / "modes.csv"));
    EXPECT_TRUE(fs::exists(out / "modes.json"));
    EXPECT_TRUE(fs::exists(out / "summary.csv"));
  }
  // Without `modes = true` the next run into the directory leaves none.
  text.erase(text.find("    modes = true\n"), 17);
  std::ofstream(dir / "two.belt") << text;
  r = runProcess({beltc(), "sim", file, "--out", (dir / "sim").string(), "--no-series"}, true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "sim" / "campbell.csv"));
  EXPECT_TRUE(fs::exists(dir / "sim" / "summary.csv"));
}

TEST(ModesCommand, RefusesAFileOfRigsAndSaysWhereThereIsNoEquilibriumToLineariseAbout) {
  const fs::path dir = workDirectory();
  ProcessResult r =
      runProcess({beltc(), "modes", testing::sourcePath("examples/rig-mechanical.belt")}, true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("holds test rigs only: it has no drive to linearise"), std::string::npos)
      << r.output;
  // A tensioner without a spring: no static equilibrium to linearise about.
  const std::string text = testing::referenceWithoutSpring();
  std::ofstream(dir / "loose.belt") << text;
  r = runProcess({beltc(), "modes", (dir / "loose.belt").string()}, true);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("Idle at 800 rpm\n  no linearisation: Newton's method found no static "
                          "equilibrium"),
            std::string::npos)
      << r.output;
  // An equilibrium the drive cannot take (the arm beyond its stop) is none
  // either.
  r = runProcess(
      {beltc(), "modes", testing::sourcePath("tests/differential/drives/arm-beyond-stop.belt")},
      true);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(
      r.output.find("  no linearisation: arm-beyond-stop.belt:9:13: tensioner T would have to "
                    "pass its upper end stop"),
      std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace beltc
