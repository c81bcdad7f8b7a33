// The options of a generated program (program.hpp, parseRunOptions).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "beltc/runtime/program.hpp"

namespace beltc::rt {
namespace {

OptionsResult parse(std::vector<const char*> args, RunOptions& options, std::string& message) {
  args.insert(args.begin(), "drive");
  return parseRunOptions(static_cast<int>(args.size()), args.data(), options, message);
}

TEST(RunOptions, EveryOptionIsRead) {
  RunOptions o;
  std::string message;
  ASSERT_EQ(parse({"--out", "r", "--analysis", "Idle", "--no-series", "--quiet", "--jobs", "3"}, o,
                  message),
            OptionsResult::Run)
      << message;
  EXPECT_EQ(o.outputDirectory, "r");
  EXPECT_EQ(o.onlyAnalysis, "Idle");
  EXPECT_FALSE(o.writeSeries);
  EXPECT_TRUE(o.quiet);
  EXPECT_EQ(o.jobs, 3);
  RunOptions defaults;
  ASSERT_EQ(parse({}, defaults, message), OptionsResult::Run);
  EXPECT_EQ(defaults.jobs, 0);  // one per hardware thread
  EXPECT_EQ(parse({"--help"}, defaults, message), OptionsResult::Help);
}

TEST(RunOptions, BadValuesAreErrorsThatSayWhy) {
  for (const char* jobs : {"0", "-2", "two", "3x", ""}) {
    RunOptions o;
    std::string message;
    EXPECT_EQ(parse({"--jobs", jobs}, o, message), OptionsResult::Error) << jobs;
    EXPECT_EQ(message, "--jobs needs a positive whole number, not `" + std::string(jobs) + "`");
  }
  RunOptions o;
  std::string message;
  EXPECT_EQ(parse({"--jobs"}, o, message), OptionsResult::Error);
  EXPECT_EQ(message, "--jobs needs a value");
  EXPECT_EQ(parse({"--fast"}, o, message), OptionsResult::Error);
  EXPECT_EQ(message, "unknown option `--fast`");
}

}  // namespace
}  // namespace beltc::rt
