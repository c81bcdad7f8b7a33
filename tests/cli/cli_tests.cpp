// Nothing lost, nothing run that beltc did not build: the program cache
// (private, verified, safe under concurrency), results that are complete or
// marked (disk full, interruption, stale files, resume) and processes that
// die with beltc. Each test reproduces a defect that beltc once had.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "test_paths.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string beltc() {
  return testing::beltcBinary();
}

std::string example(const std::string& name) {
  return testing::sourcePath("examples/" + name);
}

// A fresh directory for one test, named after it.
fs::path workDirectory() {
  return testing::freshDirectory(
      "beltc-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

using testing::filesIn;
using testing::resultFilesIn;

int countLines(const std::string& text, const std::string& start) {
  int n = 0;
  for (std::size_t at = 0; (at = text.find("\n" + start, at)) != std::string::npos; ++at) ++n;
  return n;
}

// The reference drive with a long sweep (22 points of about 0.2 s each in
// the generated program): long enough to be interrupted midway.
fs::path longSweep(const fs::path& dir) {
  const fs::path drive = dir / "long-sweep.belt";
  std::ofstream(drive) << testing::referenceWithSweep(50, 100);
  return drive;
}

// A process started without waiting for it.
class Background {
 public:
  explicit Background(const std::vector<std::string>& argv, bool ownGroup = false) {
    pid_ = fork();
    if (pid_ == 0) {
      if (ownGroup) setpgid(0, 0);
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  pid_t pid() const { return pid_; }
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_;
};

// Waits (up to a minute) until `done` holds.
bool eventually(const std::function<bool()>& done) {
  for (int i = 0; i < 6000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

class Cache : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = workDirectory();
    setenv("BELTC_CACHE_DIR", (work_ / "cache").c_str(), 1);
  }
  fs::path work_;
};

// The one program of a cache's entries.
fs::path cachedProgram(const fs::path& cache) {
  for (const auto& entry : fs::directory_iterator(cache))
    if (entry.is_directory() && fs::exists(entry.path() / "drive")) return entry.path() / "drive";
  return {};
}

TEST_F(Cache, IsCreatedPrivate) {
  const ProcessResult r = runProcess({beltc(), "build", example("two-pulley.belt"), "-o",
                                      (work_ / "program").string()},
                                     true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  struct stat info {};
  ASSERT_EQ(stat((work_ / "cache").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0700u);
  EXPECT_EQ(info.st_uid, geteuid());
}

// Once, another user could plant a program that the next `beltc run` ran with
// the runner's rights: a cache others may write to, or that another user
// owns, is refused, and nothing in it runs.
TEST_F(Cache, ThatOthersCanWriteToIsRefusedAndNothingInItRuns) {
  ASSERT_EQ(runProcess({beltc(), "build", example("two-pulley.belt"), "-o",
                        (work_ / "program").string()},
                       true)
                .exitCode,
            0);
  // The planted program leaves a mark if it ever runs.
  const fs::path planted = cachedProgram(work_ / "cache");
  ASSERT_FALSE(planted.empty());
  const fs::path mark = work_ / "planted-program-ran";
  std::ofstream(planted) << "#!/bin/sh\ntouch " << mark.string() << "\n";
  fs::permissions(work_ / "cache", fs::perms::all);  // 0777
  const ProcessResult r = runProcess(
      {beltc(), "run", example("two-pulley.belt"), "--out", (work_ / "out").string()}, true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("error: others can write to the program cache " +
                          (work_ / "cache").string() + " (mode 0777)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(mark));
  EXPECT_FALSE(fs::exists(work_ / "out"));
}

TEST_F(Cache, OwnedByAnotherUserIsRefused) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to give the cache to another user";
  fs::create_directories(work_ / "cache");
  ASSERT_EQ(chmod((work_ / "cache").c_str(), 0700), 0);
  ASSERT_EQ(chown((work_ / "cache").c_str(), 65534, 65534), 0);
  const ProcessResult r = runProcess(
      {beltc(), "run", example("two-pulley.belt"), "--out", (work_ / "out").string()}, true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("belongs to uid 65534, not to you (uid 0)"), std::string::npos)
      << r.output;
}

// Without HOME and XDG_CACHE_HOME the cache went to the shared
// /tmp/beltc-cache; now to $XDG_RUNTIME_DIR, else to a directory named after
// the user.
TEST_F(Cache, WithoutAHomeGoesToAPerUserDirectory) {
  unsetenv("BELTC_CACHE_DIR");
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
  unsetenv("HOME");
  unsetenv("XDG_CACHE_HOME");
  setenv("XDG_RUNTIME_DIR", (work_ / "runtime").c_str(), 1);
  ProcessResult r = runProcess({beltc(), "cache"}, true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("program cache " + (work_ / "runtime" / "beltc").string() + ": 0 programs"),
            0u)
      << r.output;
  unsetenv("XDG_RUNTIME_DIR");
  r = runProcess({beltc(), "cache"}, true);
  EXPECT_EQ(r.output.find("program cache /tmp/beltc-cache-" + std::to_string(geteuid()) + ":"), 0u)
      << r.output;
  if (!home.empty()) setenv("HOME", home.c_str(), 1);
}

// An empty program once said "cannot start", a truncated one crashed (139),
// one with flipped bytes exited 127: each damaged entry is found by its
// recorded content hash and compiled again.
TEST_F(Cache, ADamagedProgramIsCompiledAgain) {
  const std::string drive = example("two-pulley.belt");
  const std::vector<std::string> run = {beltc(), "run", drive, "--quiet", "--no-series", "--out",
                                        (work_ / "out").string()};
  ASSERT_EQ(runProcess(run, true).exitCode, 0);
  const fs::path program = cachedProgram(work_ / "cache");
  const std::string intact = testing::readFile(program.string());
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"empty", ""},
      {"truncated", intact.substr(0, intact.size() / 2)},
      {"flipped", [&] {
         std::string s = intact;
         for (std::size_t i = 64; i < 128; ++i) s[i] = static_cast<char>(~s[i]);
         return s;
       }()},
  };
  for (const auto& [what, contents] : damages) {
    std::ofstream(program, std::ios::binary | std::ios::trunc) << contents;
    const ProcessResult r = runProcess(run, true);
    EXPECT_EQ(r.exitCode, 0) << what << ": " << r.output;
    EXPECT_NE(r.output.find("note: the cached program " + program.parent_path().string() +
                            " is damaged"),
              std::string::npos)
        << what << ": " << r.output;
    // Compiled again (not necessarily to the same bytes: a sanitizer build
    // records the temporary's path), and intact by the cache's record.
    const std::string rebuilt = testing::readFile(program.string());
    EXPECT_TRUE(rebuilt != contents && !rebuilt.empty()) << what;
    EXPECT_NE(testing::readFile((program.parent_path() / "entry").string())
                  .find("size " + std::to_string(rebuilt.size()) + "\n"),
              std::string::npos)
        << what;
  }
}

// Two runs of one drive at once failed 3 times in 34 (the emitted code was
// rewritten while the other compiler read it): 8 at once all succeed, and
// builds to one path each publish a whole program.
TEST_F(Cache, ConcurrentRunsAndBuildsAllSucceed) {
  const std::string drive = example("two-pulley.belt");
  std::vector<std::unique_ptr<Background>> runs;
  for (int i = 0; i < 8; ++i)
    runs.push_back(std::make_unique<Background>(std::vector<std::string>{
        beltc(), "run", drive, "--quiet", "--out", (work_ / ("out-" + std::to_string(i))).string(),
        "-j1"}));
  for (auto& r : runs) EXPECT_EQ(r->wait(), 0);
  for (int i = 0; i < 8; ++i)
    EXPECT_TRUE(fs::exists(work_ / ("out-" + std::to_string(i)) / "summary.csv")) << i;
  const std::string same = (work_ / "program").string();
  std::vector<std::unique_ptr<Background>> builds;
  for (int i = 0; i < 4; ++i)
    builds.push_back(std::make_unique<Background>(
        std::vector<std::string>{beltc(), "build", example("three-pulley.belt"), "-o", same}));
  for (auto& b : builds) EXPECT_EQ(b->wait(), 0);
  const ProcessResult r =
      runProcess({same, "--quiet", "--no-series", "--out", (work_ / "built").string()}, true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::size_t programs = 0;
  for (const auto& entry : fs::directory_iterator(work_ / "cache")) programs += entry.is_directory();
  EXPECT_EQ(programs, 2u);  // two drives, each compiled into one entry
}

// `beltc build` recompiled every time; it now takes the cached program, and
// `beltc cache` shows it.
TEST_F(Cache, BuildUsesTheCache) {
  const std::vector<std::string> build = {beltc(), "build", example("two-pulley.belt"), "-o",
                                          (work_ / "program").string()};
  ASSERT_EQ(runProcess(build, true).exitCode, 0);
  const fs::path cached = cachedProgram(work_ / "cache");
  const auto compiled = fs::last_write_time(cached);
  std::this_thread::sleep_for(20ms);
  ASSERT_EQ(runProcess(build, true).exitCode, 0);
  EXPECT_EQ(fs::last_write_time(cached), compiled);
  // (EXPECT_TRUE: a failing EXPECT_EQ would diff two programs line by line.)
  EXPECT_TRUE(testing::readFile(cached.string()) == testing::readFile((work_ / "program").string()));
  const ProcessResult list = runProcess({beltc(), "cache"}, true);
  EXPECT_NE(list.output.find(": 1 program, "), std::string::npos) << list.output;
  EXPECT_NE(list.output.find(cached.parent_path().filename().string()), std::string::npos);
  EXPECT_NE(list.output.find("two-pulley.belt"), std::string::npos) << list.output;
}

// A compile killed midway left its partial program behind for ever; its
// temporary goes at the next use of the cache.
TEST_F(Cache, AKilledCompileLeavesNothingBehind) {
  Background run({beltc(), "run", example("two-pulley.belt"), "--quiet", "--out",
                  (work_ / "out").string()});
  const auto temporaries = [&] {
    int n = 0;
    std::error_code e;
    for (const auto& entry : fs::directory_iterator(work_ / "cache", e))
      n += entry.path().filename().string().starts_with("tmp-");
    return n;
  };
  ASSERT_TRUE(eventually([&] { return temporaries() > 0; }));
  kill(run.pid(), SIGKILL);
  run.wait();
  EXPECT_EQ(temporaries(), 1);
  const ProcessResult next = runProcess({beltc(), "run", example("two-pulley.belt"), "--quiet",
                                         "--out", (work_ / "out").string()},
                                        true);
  EXPECT_EQ(next.exitCode, 0) << next.output;
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(Cache, CleanRemovesTheEntriesUnusedThatLong) {
  for (const char* drive : {"two-pulley.belt", "three-pulley.belt"})
    ASSERT_EQ(runProcess({beltc(), "build", example(drive), "-o", (work_ / "program").string()},
                         true)
                  .exitCode,
              0);
  // The two-pulley program was last used ten days ago.
  ProcessResult list = runProcess({beltc(), "cache"}, true);
  ASSERT_NE(list.output.find(": 2 programs, "), std::string::npos) << list.output;
  for (const auto& entry : fs::directory_iterator(work_ / "cache"))
    if (entry.is_directory() &&
        testing::readFile((entry.path() / "entry").string()).find("two-pulley") !=
            std::string::npos)
      fs::last_write_time(entry.path() / "entry", fs::file_time_type::clock::now() - 240h);
  ProcessResult clean = runProcess({beltc(), "cache", "clean", "--older-than", "7"}, true);
  EXPECT_EQ(clean.exitCode, 0);
  EXPECT_EQ(clean.output.find("removed 1 program ("), 0u) << clean.output;
  list = runProcess({beltc(), "cache"}, true);
  EXPECT_NE(list.output.find(": 1 program, "), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("three-pulley"), std::string::npos) << list.output;
  clean = runProcess({beltc(), "cache", "clean"}, true);
  EXPECT_EQ(clean.output.find("removed 1 program ("), 0u) << clean.output;
  EXPECT_NE(runProcess({beltc(), "cache"}, true).output.find(": 0 programs"), std::string::npos);
}

// With the disk full, `sim` and `run` exited 0 with summary.csv cut at 4096
// bytes mid-row. A file-size limit (as a full disk, for any user) and, where
// a small file system can be mounted, a real full disk: the error names the
// file and why, the exit status is 1, and no file looks complete.
TEST(Results, AFullDiskIsAnErrorAndNoFileLooksComplete) {
  const fs::path work = workDirectory();
  setenv("BELTC_CACHE_DIR", (work / "cache").c_str(), 1);
  ASSERT_EQ(runProcess({beltc(), "build", example("reference.belt"), "-o",
                        (work / "program").string()},
                       true)
                .exitCode,
            0);
  for (const bool series : {true, false}) {
    for (const bool generated : {true, false}) {
      const fs::path out = work / (std::string(generated ? "generated" : "interpreted") +
                                   (series ? "-series" : "-summary"));
      std::vector<std::string> command = {"prlimit", "--fsize=4096"};
      if (generated)
        command.push_back((work / "program").string());
      else
        command.insert(command.end(), {beltc(), "sim", example("reference.belt")});
      command.insert(command.end(), {"--quiet", "--out", out.string()});
      if (!series) command.push_back("--no-series");
      const ProcessResult r = runProcess(command, true);
      ASSERT_TRUE(r.started) << r.startError;
      // The series, or (without series) the manifest's record of the rows.
      const std::string file = series ? "Idle-800rpm.csv" : "manifest.txt";
      EXPECT_EQ(r.exitCode, 1) << r.output;
      EXPECT_NE(r.output.find("error: cannot write " + (out / file).string() + ": File too large"),
                std::string::npos)
          << r.output;
      EXPECT_FALSE(fs::exists(out / "summary.csv")) << out;
      EXPECT_FALSE(fs::exists(out / "Idle-800rpm.csv")) << out;
      for (const auto& entry : fs::directory_iterator(out))
        EXPECT_EQ(entry.path().filename(), "manifest.txt") << entry.path();
    }
  }
  const fs::path small = work / "small";
  fs::create_directories(small);
  if (mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0) {
    std::cout << "no tmpfs (not permitted here): the file-size limit stood for a full disk\n";
    return;
  }
  const ProcessResult r = runProcess(
      {beltc(), "sim", example("reference.belt"), "--quiet", "--out", (small / "out").string()},
      true);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(small / "out" / "summary.csv"));
  umount(small.c_str());
}

// An earlier run's series were left beside a new run's summary: the new run
// removes what the previous run's manifest lists.
TEST(Results, ARunRemovesThePreviousRunsFiles) {
  const fs::path work = workDirectory();
  const fs::path out = work / "out";
  const std::string drive = example("reference.belt");
  ASSERT_EQ(runProcess({beltc(), "sim", drive, "--quiet", "--out", out.string()}, true).exitCode, 0);
  // The summary and its JSON, the design, the modes (three files), six series
  // and the manifest.
  EXPECT_EQ(filesIn(out).size(), 13u);
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  const ProcessResult r = runProcess(
      {beltc(), "sim", drive, "--quiet", "--analysis", "Idle", "--out", out.string()}, true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("note: removed 8 files of the previous run in " + out.string() +
                          " that this run does not write"),
            std::string::npos)
      << r.output;
  std::vector<std::string> names;
  for (const auto& [name, text] : filesIn(out)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"Idle-800rpm.csv", "design.json", "manifest.txt",
                                             "notes.txt", "summary.csv", "summary.json"}));
  EXPECT_EQ(testing::readCsv((out / "summary.csv").string()).size(), 2u);
}

TEST(Results, ADirectoryInUseByAnotherRunIsRefused) {
  const fs::path work = workDirectory();
  const int fd = ::open(work.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  const ProcessResult r = runProcess(
      {beltc(), "sim", example("two-pulley.belt"), "--quiet", "--out", work.string()}, true);
  close(fd);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("error: " + work.string() +
                          " is in use by another run (wait for it, or choose another --out)"),
            std::string::npos)
      << r.output;
}

class Interruption : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = workDirectory();
    setenv("BELTC_CACHE_DIR", (work_ / "cache").c_str(), 1);
    drive_ = longSweep(work_).string();
    ASSERT_EQ(runProcess({beltc(), "build", drive_, "-o", program()}, true).exitCode, 0);
  }
  std::string program() const { return (work_ / "program").string(); }
  // Waits until the run in `out` has committed at least `rows` points.
  bool committed(const fs::path& out, int rows) const {
    return eventually([&] {
      return countLines(testing::readFile((out / "manifest.txt").string()), "row\t") >= rows;
    });
  }
  fs::path work_;
  std::string drive_;
};

// SIGINT and SIGTERM stop a run cleanly: the points finished stay written,
// the summary marks those not run, the exit status is 128 + the signal; and
// --resume then runs the rest, giving the files of an uninterrupted run byte
// for byte (the generated program and the interpreter alike).
TEST_F(Interruption, AStoppedRunResumesToTheSameFiles) {
  const fs::path whole = work_ / "whole";
  ASSERT_EQ(runProcess({program(), "--quiet", "-j1", "--out", whole.string()}, true).exitCode, 0);
  const auto reference = resultFilesIn(whole);
  for (const int signal : {SIGINT, SIGTERM}) {
    for (const bool generated : {true, false}) {
      const fs::path out = work_ / ("stopped-" + std::to_string(signal) + (generated ? "g" : "i"));
      std::vector<std::string> command =
          generated ? std::vector<std::string>{program()}
                    : std::vector<std::string>{beltc(), "sim", drive_};
      command.insert(command.end(), {"--quiet", "-j1", "--out", out.string()});
      Background run(command);
      ASSERT_TRUE(committed(out, 3));
      kill(run.pid(), signal);
      EXPECT_EQ(run.wait(), 128 + signal);
      const auto rows = testing::readCsv((out / "summary.csv").string());
      ASSERT_EQ(rows.size(), 23u);  // the header and 22 points, the last ones not run
      EXPECT_EQ(rows[1][2], "ok");
      EXPECT_EQ(rows.back()[2], "not run (interrupted)");
      EXPECT_LT(resultFilesIn(out).size(), reference.size());
      command.push_back("--resume");
      const ProcessResult resumed = runProcess(command, true);
      EXPECT_EQ(resumed.exitCode, 0) << resumed.output;
      EXPECT_TRUE(resultFilesIn(out) == reference) << out;
    }
  }
}

// Interrupted with --report, a run still writes the report of the points it
// finished; the page says the others were not run, and the status stays the
// interruption's.
TEST_F(Interruption, AnInterruptedRunWithReportReportsWhatItFinished) {
  const fs::path out = work_ / "out";
  Background run({beltc(), "run", drive_, "--quiet", "-j1", "--report", "--out", out.string()});
  ASSERT_TRUE(committed(out, 2));
  kill(run.pid(), SIGINT);
  EXPECT_EQ(run.wait(), 128 + SIGINT);
  ASSERT_TRUE(fs::exists(out / "report.html"));
  const std::string page = testing::readFile((out / "report.html").string());
  EXPECT_NE(page.find("the run was interrupted: the operating points not run have no results"),
            std::string::npos);
  EXPECT_NE(page.find("not run (interrupted)"), std::string::npos);
}

// Killing beltc, even with SIGKILL, orphaned the generated program, which
// went on running under PID 1: now it is stopped with beltc (it stops
// cleanly and says so in its manifest). Killing the whole process group
// leaves unfinished files under their temporary names only, and --resume
// completes the run.
TEST_F(Interruption, TheProgramDiesWithBeltc) {
  const fs::path out = work_ / "out";
  Background run({beltc(), "run", drive_, "--quiet", "-j1", "--out", out.string()});
  ASSERT_TRUE(committed(out, 2));
  kill(run.pid(), SIGKILL);
  run.wait();
  ASSERT_TRUE(eventually([&] {
    return testing::readFile((out / "manifest.txt").string()).ends_with("end\tinterrupted\n");
  }));
  const fs::path group = work_ / "group";
  Background killed({beltc(), "run", drive_, "--quiet", "-j1", "--out", group.string()}, true);
  ASSERT_TRUE(committed(group, 2));
  kill(-killed.pid(), SIGKILL);
  killed.wait();
  EXPECT_FALSE(fs::exists(group / "summary.csv"));
  const ProcessResult resumed = runProcess(
      {beltc(), "run", drive_, "--quiet", "-j2", "--out", group.string(), "--resume"}, true);
  EXPECT_EQ(resumed.exitCode, 0) << resumed.output;
  const fs::path whole = work_ / "whole";
  ASSERT_EQ(runProcess({program(), "--quiet", "--out", whole.string()}, true).exitCode, 0);
  EXPECT_TRUE(resultFilesIn(group) == resultFilesIn(whole));
}

// --resume keeps only results of the same drive and settings.
TEST(Results, ResumeKeepsOnlyResultsOfTheSameDriveAndSettings) {
  const fs::path work = workDirectory();
  const fs::path out = work / "out";
  ASSERT_EQ(runProcess({beltc(), "sim", example("two-pulley.belt"), "--quiet", "--out",
                        out.string()},
                       true)
                .exitCode,
            0);
  const ProcessResult r = runProcess(
      {beltc(), "sim", example("two-pulley.belt"), "--no-series", "--out", out.string(),
       "--resume"},
      true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("note: cannot resume: " + out.string() +
                          " holds the results of other options; every operating point runs"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("resumed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "Idle-800rpm.csv"));
}

// Operating points that ran but whose results no engineer would take at face
// value were a silent "ok": a hub the belt does not load (at 20 000 rpm the
// span forces stay below m'v^2) and a speed beyond any engine get warnings,
// in the summary's warnings column and on stderr.
TEST(Results, DoubtfulOperatingPointsCarryWarnings) {
  const fs::path work = workDirectory();
  std::string text = testing::readExample("two-pulley.belt");
  text.replace(text.find("speed = 800 rpm"), 15, "speed = [800, 20000, 25000] rpm");
  std::ofstream(work / "fast.belt") << text;
  const ProcessResult r = runProcess({beltc(), "sim", (work / "fast.belt").string(), "--quiet",
                                      "--no-series", "--out", (work / "out").string()},
                                     true);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const auto rows = testing::readCsv((work / "out" / "summary.csv").string());
  ASSERT_EQ(rows.size(), 4u);
  ASSERT_EQ(rows[0].back(), "warnings");
  // Flung off its pulleys, the belt carries no more than m'v^2: unloaded
  // hubs, and no grip (slip margins of 0).
  const auto slips = [](const std::string& pulley) {
    return "pulley " + pulley +
           " would slip: its slip margin falls below 1 (to 0; the run takes the belt as holding: "
           "the pulley has no `slip = capstan`)";
  };
  const std::string unloaded = "the hub of Crank is unloaded throughout the recording; " +
                               slips("Crank") +
                               "; the hub of Alternator is unloaded throughout the recording; " +
                               slips("Alternator");
  EXPECT_EQ(rows[1].size(), rows[0].size() - 1);  // 800 rpm: no warning, an empty last cell
  EXPECT_EQ(rows[2].back(), unloaded);
  EXPECT_EQ(rows[3].back(),
            "a crank speed of 25000 rpm is beyond any engine (road engines reach about 9 000 rpm "
            "and racing engines 20 000 rpm); " + unloaded);
  EXPECT_NE(r.output.find("warning: TwoPulley: Idle at 20000 rpm: " + unloaded), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("[W408]"), std::string::npos) << r.output;
}

// Newton's method failing on the static equilibrium names the balance that
// fails most (here an arm without spring: nothing holds it; on a massless
// belt, since with m' v^2 the arm comes to rest where its spans carry just
// the centrifugal tension, which presses on no pulley).
TEST(Results, AFailedStaticEquilibriumNamesTheBalanceThatFailsMost) {
  const fs::path work = workDirectory();
  const std::string text = testing::referenceWithoutSpring();
  std::ofstream(work / "loose.belt") << text;
  const ProcessResult r =
      runProcess({beltc(), "sim", (work / "loose.belt").string(), "--quiet", "--no-series",
                  "--analysis", "Idle", "--out", (work / "out").string()},
                 true);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("Newton's method found no static equilibrium under the mean loads ("),
            std::string::npos)
      << r.output;
  // The element, and where the drive file declares it.
  const std::size_t declared = text.find("pulley TensionerPulley");
  const std::string line =
      std::to_string(std::count(text.begin(), text.begin() + declared, '\n') + 1);
  EXPECT_NE(r.output.find("); the balance of pulley `TensionerPulley` (loose.belt:" + line +
                          ":10) fails most"),
            std::string::npos)
      << r.output;
}

// The command line's rough edges, each as a user met it.
class CommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = workDirectory();
    setenv("BELTC_CACHE_DIR", (work_ / "cache").c_str(), 1);
  }
  // Runs in `dir` (the results of run and sim go to results/ there).
  ProcessResult runIn(const fs::path& dir, const std::vector<std::string>& command) {
    const fs::path here = fs::current_path();
    fs::current_path(dir);
    ProcessResult r = runProcess(command, true);
    fs::current_path(here);
    return r;
  }
  fs::path work_;
};

TEST_F(CommandLine, VersionIsPrinted) {
  ProcessResult r = runProcess({beltc(), "--version"}, true);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output, "beltc " BELTC_VERSION "\n");
  ASSERT_EQ(runProcess({beltc(), "build", example("two-pulley.belt"), "-o",
                        (work_ / "program").string()},
                       true)
                .exitCode,
            0);
  r = runProcess({(work_ / "program").string(), "--version"}, true);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output.find("TwoPulley: generated by beltc " BELTC_VERSION " (identity "), 0u)
      << r.output;
}

TEST_F(CommandLine, FilesThatCannotBeReadOrWrittenSayWhy) {
  ProcessResult r = runProcess({beltc(), "check", (work_ / "nowhere.belt").string()}, true);
  EXPECT_NE(r.output.find("nowhere.belt`: No such file or directory [E104]"), std::string::npos)
      << r.output;
  r = runProcess({beltc(), "check", work_.string()}, true);
  EXPECT_NE(r.output.find("`: Is a directory [E104]"), std::string::npos) << r.output;
  // --out in a directory the user may not write to said "No such file or
  // directory"; as root, the run drops to nobody to meet the permission.
  const fs::path locked = work_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  fs::permissions(work_, fs::perms::all);
  std::vector<std::string> command = {beltc(), "sim", example("two-pulley.belt"), "--out",
                                      (locked / "out").string()};
  if (geteuid() == 0)
    command.insert(command.begin(), {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"});
  r = runProcess(command, true);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("error: cannot create " + (locked / "out").string() +
                          ": Permission denied"),
            std::string::npos)
      << r.output;
  command = {beltc(), "emit", example("two-pulley.belt"), "-o", (locked / "drive.cpp").string()};
  if (geteuid() == 0)
    command.insert(command.begin(), {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"});
  r = runProcess(command, true);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("error: cannot write " + (locked / "drive.cpp").string() +
                          ": Permission denied"),
            std::string::npos)
      << r.output;
}

TEST_F(CommandLine, TyposGetTheWordMeant) {
  ProcessResult r = runProcess({beltc(), "run", example("two-pulley.belt"), "--ot", "x"}, true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.output, "error: unknown option `--ot`; did you mean `--out`? (beltc run --help)\n");
  r = runProcess({beltc(), "sim", example("reference.belt"), "--analysis", "Nope", "--out",
                  (work_ / "out").string()},
                 true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("reference.belt has no analysis or rig named `Nope`; it has Idle and "
                          "Sweep\n"),
            std::string::npos)
      << r.output;
  r = runProcess({beltc(), "sim", example("reference.belt"), "--analysis", "Swep", "--out",
                  (work_ / "out").string()},
                 true);
  EXPECT_NE(r.output.find("named `Swep`; did you mean `Sweep`?"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(work_ / "out"));  // said before anything runs
}

// BELTC_CXX=/nope called a compiler that cannot start "a bug in beltc".
TEST_F(CommandLine, ACompilerThatCannotStartIsTheSetUpNotABug) {
  setenv("BELTC_CXX", "/nope", 1);
  const ProcessResult r = runProcess({beltc(), "run", example("two-pulley.belt"), "--quiet",
                                      "--out", (work_ / "out").string()},
                                     true);
  unsetenv("BELTC_CXX");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("error: cannot start the C++ compiler `/nope`: No such file or "
                          "directory (set BELTC_CXX to choose one)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("bug"), std::string::npos) << r.output;
}

// A built program refused -j1 and wrote to results/ where run wrote to
// results/<drive>; a drive file named ...belt wrote into the current
// directory.
TEST_F(CommandLine, AProgramTakesRunsOptionsAndResultsAreNamedSafely) {
  ASSERT_EQ(runProcess({beltc(), "build", example("two-pulley.belt"), "-o",
                        (work_ / "program").string()},
                       true)
                .exitCode,
            0);
  const ProcessResult r =
      runIn(work_, {(work_ / "program").string(), "-j1", "--jobs=1", "--quiet", "--no-series"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(work_ / "results" / "two-pulley" / "summary.csv"));
  fs::copy_file(example("two-pulley.belt"), work_ / "...belt");
  const ProcessResult dots = runIn(work_, {beltc(), "sim", "...belt", "--quiet", "--no-series"});
  EXPECT_EQ(dots.exitCode, 0) << dots.output;
  EXPECT_TRUE(fs::exists(work_ / "results" / "__" / "summary.csv"));
  EXPECT_FALSE(fs::exists(work_ / "summary.csv"));
}

}  // namespace
}  // namespace beltc
