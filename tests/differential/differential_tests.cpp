// Differential tests: each drive is built with `beltc build` (with
// -Werror, so the generated code must compile without warnings), run, and
// simulated by the interpreter with `beltc sim`; every number in every output
// file must agree to a relative 1e-9. (In practice they agree bit for bit:
// both call the same kernels in the same order.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "test_paths.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace {
namespace fs = std::filesystem;

std::string beltcPath() {
  return testing::beltcBinary();
}

// Every drive in examples/, and the drives in tests/differential/drives/ that
// reach what the examples leave out.
std::vector<std::string> drives() {
  std::vector<std::string> paths;
  for (const char* dir : {"examples", "tests/differential/drives"})
    for (const auto& entry : fs::directory_iterator(testing::sourcePath(dir)))
      if (entry.path().extension() == ".belt")
        paths.push_back(std::string(dir) + "/" + entry.path().filename().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Compares two CSV files cell by cell: text must be equal, numbers equal to a
// relative 1e-9. Returns the largest relative difference seen.
double compareCsv(const fs::path& a, const fs::path& b) {
  const auto x = testing::readCsv(a), y = testing::readCsv(b);
  EXPECT_EQ(x.size(), y.size()) << a;
  double worst = 0;
  for (std::size_t r = 0; r < std::min(x.size(), y.size()); ++r) {
    EXPECT_EQ(x[r].size(), y[r].size()) << a << " row " << r;
    for (std::size_t c = 0; c < std::min(x[r].size(), y[r].size()); ++c) {
      char* endX = nullptr;
      char* endY = nullptr;
      const double u = std::strtod(x[r][c].c_str(), &endX);
      const double v = std::strtod(y[r][c].c_str(), &endY);
      if (r == 0 || *endX || *endY || x[r][c].empty()) {
        EXPECT_EQ(x[r][c], y[r][c]) << a << " row " << r << " column " << c;
        continue;
      }
      const double difference = std::abs(u - v) / std::max({std::abs(u), std::abs(v), 1e-300});
      worst = std::max(worst, u == v ? 0.0 : difference);
      EXPECT_LE(difference, 1e-9) << a << " row " << r << " column " << c << ": " << u << " vs "
                                  << v;
    }
  }
  return worst;
}

// The same for JSON: equal but for numbers within a relative 1e-9.
double compareJson(const nlohmann::json& x, const nlohmann::json& y, const std::string& where) {
  if (x.is_number() && y.is_number()) {
    const double u = x.get<double>(), v = y.get<double>();
    const double difference = std::abs(u - v) / std::max({std::abs(u), std::abs(v), 1e-300});
    EXPECT_LE(difference, 1e-9) << where << ": " << u << " vs " << v;
    return u == v ? 0.0 : difference;
  }
  EXPECT_EQ(x.type(), y.type()) << where;
  double worst = 0;
  if (x.is_object() && y.is_object()) {
    EXPECT_EQ(x.size(), y.size()) << where;
    for (const auto& [key, value] : x.items()) {
      EXPECT_TRUE(y.contains(key)) << where << "." << key;
      if (y.contains(key)) worst = std::max(worst, compareJson(value, y[key], where + "." + key));
    }
  } else if (x.is_array() && y.is_array()) {
    EXPECT_EQ(x.size(), y.size()) << where;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
      worst = std::max(worst, compareJson(x[i], y[i], where + "[" + std::to_string(i) + "]"));
  } else {
    EXPECT_EQ(x, y) << where;
  }
  return worst;
}

double compareJson(const fs::path& a, const fs::path& b) {
  std::ifstream x(a), y(b);
  return compareJson(nlohmann::json::parse(x), nlohmann::json::parse(y), a.filename().string());
}

class Differential : public ::testing::TestWithParam<std::string> {};

TEST_P(Differential, GeneratedProgramAgreesWithTheInterpreter) {
  const std::string name = fs::path(GetParam()).stem().string();
  const fs::path work = fs::temp_directory_path() / ("beltc-differential-" + name);
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string drive = testing::sourcePath(GetParam());
  const std::string program = (work / name).string();
  testing::addProgramFlags("-Werror");
  setenv("BELTC_CACHE_DIR", (work / "cache").c_str(), 1);
  const ProcessResult build = runProcess({beltcPath(), "build", drive, "-o", program}, true);
  ASSERT_EQ(build.exitCode, 0) << build.output;
  const ProcessResult generated =
      runProcess({program, "--out", (work / "generated").string(), "--quiet"}, true);
  // 0, or 2 where operating points fail at run time (they must fail alike).
  ASSERT_TRUE(generated.exitCode == 0 || generated.exitCode == 2) << generated.output;
  const ProcessResult interpreted = runProcess(
      {beltcPath(), "sim", drive, "--out", (work / "interpreted").string(), "--quiet"}, true);
  ASSERT_EQ(interpreted.exitCode, generated.exitCode) << interpreted.output;
  int files = 0;
  double worst = 0;
  for (const auto& entry : fs::directory_iterator(work / "generated")) {
    // The manifest's run lines hold each point's run time.
    if (entry.path().filename() == "manifest.txt") continue;
    const fs::path other = work / "interpreted" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    if (entry.path().extension() == ".json")
      worst = std::max(worst, compareJson(entry.path(), other));
    else
      worst = std::max(worst, compareCsv(entry.path(), other));
    ++files;
  }
  EXPECT_GE(files, 2);  // the summary and at least one time series
  std::cout << name << ": " << files << " files, largest relative difference " << worst << "\n";
  fs::remove_all(work);
}

INSTANTIATE_TEST_SUITE_P(Drives, Differential, ::testing::ValuesIn(drives()), [](const auto& info) {
  std::string name = fs::path(info.param).stem().string();
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
});

using testing::filesIn;

// Operating points are independent runs, each from its own static
// equilibrium: simulated on several threads (--jobs) they give the same files
// byte for byte, and the same messages in the same order, as one after
// another. The reference drive has six operating points; the drive with an
// arm beyond its stop fails at both of its points (messages on stderr); the
// hydraulic rig runs its test conditions on the threads in the same way.
TEST(Parallel, OperatingPointsOnSeveralThreadsWriteTheSameFiles) {
  const fs::path work = fs::temp_directory_path() / "beltc-parallel";
  fs::remove_all(work);
  fs::create_directories(work);
  setenv("BELTC_CACHE_DIR", (work / "cache").c_str(), 1);
  for (const char* file : {"examples/reference.belt", "tests/differential/drives/arm-beyond-stop.belt",
                           "examples/rig-hydraulic.belt"}) {
    const std::string drive = testing::sourcePath(file);
    const std::string program = (work / "program").string();
    const ProcessResult build = runProcess({beltcPath(), "build", drive, "-o", program}, true);
    ASSERT_EQ(build.exitCode, 0) << build.output;
    // With one thread, per program (beltc sim also prints the checker's warnings).
    std::map<bool, std::map<std::string, std::string>> reference;
    std::map<bool, std::string> referenceMessages;
    std::map<bool, int> referenceStatus;
    for (const std::string jobs : {"1", "2", "4"}) {
      for (const bool generated : {true, false}) {
        // A directory per drive: a run into another drive's results says so.
        const fs::path out = work / fs::path(file).stem() /
                             ((generated ? "generated-" : "interpreted-") + jobs);
        std::vector<std::string> command =
            generated ? std::vector<std::string>{program}
                      : std::vector<std::string>{beltcPath(), "sim", drive};
        command.insert(command.end(), {"--out", out.string(), "--quiet", "--jobs", jobs});
        const ProcessResult r = runProcess(command, true);
        const auto files = testing::resultFilesIn(out);
        if (jobs == "1") {
          referenceStatus[generated] = r.exitCode;
          referenceMessages[generated] = r.output;
          reference[generated] = files;
          continue;
        }
        EXPECT_EQ(r.exitCode, referenceStatus[generated]) << file << " --jobs " << jobs;
        EXPECT_EQ(r.output, referenceMessages[generated]) << file << " --jobs " << jobs;
        EXPECT_EQ(files.size(), reference[generated].size()) << file << " --jobs " << jobs;
        for (const auto& [name, text] : reference[generated]) {
          const auto found = files.find(name);
          ASSERT_NE(found, files.end()) << name;
          EXPECT_TRUE(found->second == text) << file << ": " << name << " differs with --jobs " << jobs;
        }
      }
    }
    EXPECT_EQ(referenceStatus[true], referenceStatus[false]);
    const std::string& messages = referenceMessages[true];
    const std::size_t files = reference[true].size();
    if (std::string(file).find("arm-beyond-stop") != std::string::npos) {
      EXPECT_EQ(referenceStatus[true], 2);
      // Both failures, the lower speed first.
      const std::size_t first = messages.find("at 700 rpm");
      EXPECT_NE(first, std::string::npos) << messages;
      EXPECT_NE(messages.find("at 900 rpm", first), std::string::npos) << messages;
    } else if (std::string(file).find("rig-hydraulic") != std::string::npos) {
      EXPECT_EQ(referenceStatus[true], 0);
      EXPECT_GE(files, 3u);  // rigs.csv and a loop per condition
    } else {
      EXPECT_EQ(referenceStatus[true], 0);
      EXPECT_EQ(files, 8u);  // the summary, its JSON and six time series
    }
  }
  fs::remove_all(work);
}

// A file in the way of the run that no run wrote (here a directory where a
// time series goes) is refused before anything runs, whatever the number of
// threads: the error once, naming it, exit status 1, and nothing written.
// (A write that fails during the run: tests/cli, disk full.)
TEST(Parallel, AFileInTheWayIsRefusedBeforeTheRun) {
  const fs::path work = fs::temp_directory_path() / "beltc-parallel-unwritable";
  const std::string drive = testing::sourcePath("examples/reference.belt");
  for (const std::string jobs : {"1", "3"}) {
    fs::remove_all(work);
    fs::create_directories(work / "Sweep-950rpm.csv");
    const ProcessResult r = runProcess(
        {beltcPath(), "sim", drive, "--out", work.string(), "--quiet", "--jobs", jobs}, true);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const std::string error = "error: " + (work / "Sweep-950rpm.csv").string() +
                              " was not written by a beltc run (no manifest lists it); remove "
                              "it, or choose another --out\n";
    EXPECT_EQ(r.output.substr(r.output.size() - std::min(r.output.size(), error.size())), error)
        << r.output;
    EXPECT_EQ(r.output.find("error:"), r.output.rfind("error:")) << r.output;
    EXPECT_FALSE(fs::exists(work / "summary.csv"));
    EXPECT_FALSE(fs::exists(work / "Idle-800rpm.csv"));
  }
  fs::remove_all(work);
}

// The README: exit status 1 for errors on the command line, of beltc and of a
// generated program alike, with a message that says what is wrong.
TEST(CommandLine, ErrorsExitWithStatusOne) {
  const std::string drive = testing::sourcePath("examples/two-pulley.belt");
  const fs::path out = fs::temp_directory_path() / "beltc-command-line";
  const std::vector<std::vector<std::string>> bad = {
      {beltcPath(), "sim", drive, "--jobs", "0", "--out", out.string()},
      {beltcPath(), "sim", drive, "--jobs", "two", "--out", out.string()},
      {beltcPath(), "run", drive, "--bogus"},
      {beltcPath(), "frob", drive},
      {beltcPath()},
  };
  for (const auto& command : bad) {
    const ProcessResult r = runProcess(command, true);
    EXPECT_EQ(r.exitCode, 1) << command.back() << ": " << r.output;
    EXPECT_FALSE(r.output.empty());
  }
  const ProcessResult jobs = runProcess(bad[0], true);
  EXPECT_NE(jobs.output.find("--jobs: needs a positive whole number, not `0`"), std::string::npos)
      << jobs.output;
  EXPECT_EQ(runProcess({beltcPath(), "--help"}, true).exitCode, 0);
  fs::remove_all(out);
}

// A drive file's name goes into the generated code's comments: one with a
// newline and a backslash in it still builds (without warnings) and runs.
TEST(CommandLine, AnyDriveFileNameBuilds) {
  const fs::path dir = fs::temp_directory_path() / "beltc-file-name";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path drive = dir / "new\nline \\ \"quoted\".belt";
  fs::copy_file(testing::sourcePath("examples/two-pulley.belt"), drive);
  testing::addProgramFlags("-Werror");
  setenv("BELTC_CACHE_DIR", (dir / "cache").c_str(), 1);
  const ProcessResult build = runProcess(
      {beltcPath(), "build", drive.string(), "-o", (dir / "program").string()}, true);
  ASSERT_EQ(build.exitCode, 0) << build.output;
  const ProcessResult run =
      runProcess({(dir / "program").string(), "--no-series", "--out", (dir / "out").string()}, true);
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace beltc
