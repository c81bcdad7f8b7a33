#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "beltc/runtime/excitation.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace beltc {
namespace {

using testing::compile;
using testing::twoPulley;
constexpr double kPi = std::numbers::pi;

// What the results depend on (the run's identity is made of this text):
// an analysis without excitation is a different run from the same analysis
// with it, so that a resumed run does not keep the other's results.
TEST(Checker, AnAnalysisWithoutExcitationIsPartOfWhatTheResultsDependOn) {
  const std::string file =
      testing::readFile(testing::sourcePath("tests/differential/drives/uniform-crank.belt"));
  std::string excited = file;
  const std::string none = "    excitation = none\n";
  excited.erase(excited.find(none), none.size());
  const auto a = compile(file), b = compile(excited);
  ASSERT_TRUE(a->model && b->model) << a->messages() << b->messages();
  EXPECT_TRUE(a->model->analyses[0].uniformCrank);
  EXPECT_FALSE(b->model->analyses[0].uniformCrank);
  EXPECT_NE(ir::print(*a->model, false), ir::print(*b->model, false));
}

TEST(Checker, ConvertsToSIAndResolvesReferences) {
  const auto c = compile(twoPulley());
  ASSERT_TRUE(c->model) << c->messages();
  const ir::Model& m = *c->model;
  EXPECT_EQ(m.belt.stiffness, 120e3);
  EXPECT_EQ(m.belt.damping, 15);
  EXPECT_DOUBLE_EQ(m.belt.massPerLength, 0.1);
  ASSERT_EQ(m.pulleys.size(), 2u);
  EXPECT_DOUBLE_EQ(m.pulleys[1].center.y, 0.4);
  EXPECT_DOUBLE_EQ(m.pulleys[1].radius, 0.0275);
  EXPECT_EQ(m.pulleys[1].load.kind, ir::LoadTorque::Kind::Constant);
  EXPECT_EQ(m.pulleys[1].load.constant, 3);
  EXPECT_EQ(m.crank, 0);
  EXPECT_EQ(m.pulleys[0].excitation, 0);
  ASSERT_EQ(m.excitations[0].harmonics.size(), 1u);
  EXPECT_DOUBLE_EQ(m.excitations[0].harmonics[0].amplitude.constant, kPi / 180);
  ASSERT_EQ(m.analyses.size(), 1u);
  EXPECT_DOUBLE_EQ(m.analyses[0].speeds[0], 800 * 2 * kPi / 60);
  // Defaults of an analysis.
  EXPECT_EQ(m.analyses[0].settle.value, 20);
  EXPECT_TRUE(m.analyses[0].settle.inCycles);
  EXPECT_EQ(m.analyses[0].record.value, 2);
  EXPECT_EQ(m.analyses[0].outputInterval, 1e-4);
  EXPECT_EQ(m.analyses[0].integrator, ir::IntegratorKind::DormandPrince);
  EXPECT_DOUBLE_EQ(m.cycleAngle, 4 * kPi);
}

TEST(Checker, StateLayoutFollowsTheDeclarations) {
  const auto c =
      compile(twoPulley("  pulley Idler { center = (100, 200) mm  radius = 30 mm  side = back  "
                        "inertia = 4e-5 kg*m^2 }\n"));
  // The idler is not in the route: an error, and the layout is not made.
  EXPECT_FALSE(c->model);
  EXPECT_TRUE(c->hasCode(Code::PulleyNotInRoute));
}

TEST(Checker, SpeedListsRangesAndDurations) {
  const auto c = compile(twoPulley(
      "  analysis Sweep { speed = 700 rpm .. 1000 rpm step 100 rpm  settle = 0.5 s  record = 3 "
      "cycles\n"
      "                   output every 0.2 ms  integrator = cvode  rtol = 1e-8  atol = 1e-10 }\n"
      "  analysis List { speed = [750, 850] rpm }\n"));
  ASSERT_TRUE(c->model) << c->messages();
  const ir::Analysis& sweep = c->model->analyses[1];
  ASSERT_EQ(sweep.speeds.size(), 4u);
  EXPECT_NEAR(sweep.speeds[3], 1000 * kPi / 30, 1e-12);
  EXPECT_FALSE(sweep.settle.inCycles);
  EXPECT_EQ(sweep.settle.value, 0.5);
  EXPECT_EQ(sweep.record.value, 3);
  EXPECT_EQ(sweep.integrator, ir::IntegratorKind::Cvode);
  EXPECT_EQ(sweep.relativeTolerance, 1e-8);
  EXPECT_EQ(sweep.absoluteTolerance, 1e-10);
  EXPECT_EQ(c->model->analyses[2].speeds.size(), 2u);
}

TEST(Checker, OrdersAreSortedAndTablesConverted) {
  const auto c = compile(R"(drive D {
  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }
  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven by Engine }
  pulley Alt { center = (0, 400) mm  radius = 27.5 mm  inertia = 2.8e-3 kg*m^2
               load = table(angle) { 0 deg: 1 N*m  180 deg: 3 N*m } }
  route Crank -> Alt
  excitation Engine {
    order 4 { amplitude = 0.1 deg }
    order 2 { amplitude = table(speed) { 600 rpm: 1 deg  1200 rpm: 0.5 deg }  phase = 90 deg }
  }
  analysis Idle { speed = 800 rpm }
})");
  ASSERT_TRUE(c->model) << c->messages();
  const auto& h = c->model->excitations[0].harmonics;
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].order, 2);  // sorted by order
  EXPECT_TRUE(h[0].amplitude.isTable);
  EXPECT_DOUBLE_EQ(h[0].amplitude.table.keys[1], 1200 * kPi / 30);
  EXPECT_DOUBLE_EQ(h[0].phase.constant, kPi / 2);
  const ir::LoadTorque& load = c->model->pulleys[1].load;
  EXPECT_EQ(load.kind, ir::LoadTorque::Kind::OverAngle);
  EXPECT_DOUBLE_EQ(load.table.keys[1], kPi);
}

TEST(Checker, IrregularityImpliesOneOrderAndWarns) {
  const auto c = compile(R"(drive D {
  belt B { EA = 120 kN  DA = 15 N*s  mass = 0.1 kg/m  tension = 300 N }
  pulley Crank { center = (0, 0) mm  radius = 80 mm  driven by Engine }
  pulley Alt { center = (0, 400) mm  radius = 27.5 mm  inertia = 2.8e-3 kg*m^2 }
  route Crank -> Alt
  excitation Engine { irregularity = 4 %  order = 2 }
  analysis Idle { speed = 800 rpm }
})");
  ASSERT_TRUE(c->model) << c->messages();
  EXPECT_TRUE(c->hasCode(Code::IrregularityOnly));
  const auto& h = c->model->excitations[0].harmonics;
  ASSERT_EQ(h.size(), 1u);
  // delta = (w_max - w_min) / w_mean = 2 k A  =>  A = 0.04 / 4
  EXPECT_DOUBLE_EQ(h[0].amplitude.constant, 0.01);
}

TEST(Checker, AllIndependentErrorsInOneRun) {
  const auto c = compile(R"(drive D {
  belt B { EA = -1 kN  DA = 15 N  mass = 0.1 kg/m  tension = 300 N }
  pulley Crank { center = (0, 0) mm  radius = 80  driven by Engin }
  pulley Alt { center = (0, 400) mm  radius = 27.5 mm  inertia = 2.8e-3 kg*m^2  lod = 3 N*m }
  route Crank -> Alt
  excitation Engine { order 2 { amplitude = 1 deg } }
})");
  EXPECT_FALSE(c->model);
  EXPECT_TRUE(c->hasCode(Code::OutOfRange));
  EXPECT_TRUE(c->hasCode(Code::DimensionMismatch));
  EXPECT_TRUE(c->hasCode(Code::UndefinedName));
  EXPECT_TRUE(c->hasCode(Code::UnknownProperty));
  EXPECT_EQ(c->diagnostics.errorCount(), 5) << c->messages();
}

TEST(Checker, ExplicitRouteClosureIsAccepted) {
  std::string text = twoPulley();
  text.replace(text.find("route Crank -> Alt"), 18, "route Crank -> Alt -> Crank");
  const auto c = compile(text);
  ASSERT_TRUE(c->model) << c->messages();
  EXPECT_EQ(c->model->route.size(), 2u);
}

// A drive file over 4 MB (a huge table typed in) is refused with one
// diagnostic before it is parsed, not with minutes of parsing or an
// exhausted memory.
TEST(Checker, AnOversizedDriveFileIsRefused) {
  std::string text = testing::twoPulley();
  text.append(5 << 20, ' ');
  const auto c = compile(text);
  EXPECT_FALSE(c->model);
  EXPECT_TRUE(c->hasCode(Code::LimitExceeded)) << c->messages();
  EXPECT_EQ(c->diagnostics.all().size(), 1u) << c->messages();
}

}  // namespace
}  // namespace beltc

namespace beltc {
namespace {

// A crank speed over time, w = w_mean (1 + 0.03 cos p + 0.01 sin 2p) over one
// two-stroke cycle at 1500 rpm, becomes the angle deviation
// 0.03 sin p - 0.005 cos 2p (zero mean) over the nominal crank angle p. The
// trapezoidal rule errs by a relative (k h)^2 / 12 on the k-th harmonic:
// 0.03 * 0.0014 + 0.005 * 0.0057 = 7.2e-5 rad for h = 2 pi / 48.
// A CSV file saved by a spreadsheet may begin with a UTF-8 byte-order mark:
// it is not part of the first column's name, and the series reads the same.
TEST(Checker, ByteOrderMarkInACsvFileIsIgnored) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "beltc-bom";
  fs::create_directories(dir);
  const std::string drives = testing::sourcePath("tests/differential/drives");
  const std::string drive = testing::readFile(drives + "/speed-series.belt");
  std::ofstream(dir / "speed-series.csv")
      << "\xEF\xBB\xBF" << testing::readFile(drives + "/speed-series.csv");
  SourceManager sources, plainSources;
  Diagnostics diagnostics(sources), plainDiagnostics(plainSources);
  const auto withMark = compileDriveText("series.belt", drive, sources, diagnostics, dir.string());
  const auto plain = compileDriveText("series.belt", drive, plainSources, plainDiagnostics, drives);
  std::ostringstream messages;
  diagnostics.print(messages);
  ASSERT_TRUE(withMark) << messages.str();
  ASSERT_TRUE(plain);
  EXPECT_EQ(withMark->excitations[0].series.deviation, plain->excitations[0].series.deviation);
  fs::remove_all(dir);
}

TEST(Checker, SpeedSeriesIsIntegratedToTheAngleDeviation) {
  SourceManager sources;
  Diagnostics diagnostics(sources);
  const auto model = compileDriveText(
      "series.belt",
      testing::readFile(testing::sourcePath("tests/differential/drives/speed-series.belt")),
      sources, diagnostics, testing::sourcePath("tests/differential/drives"));
  ASSERT_TRUE(model);
  const ir::TimeSeries& s = model->excitations[0].series;
  EXPECT_NEAR(s.measuredSpeed, 1500 * kPi / 30, 1e-9);
  ASSERT_EQ(s.crankAngle.size(), 48u);  // the closing row dropped
  EXPECT_DOUBLE_EQ(model->cycleAngle, 2 * kPi);
  const rt::PeriodicSpline angle(s.crankAngle, s.deviation, 2 * kPi);
  double worstAngle = 0, worstSpeed = 0;
  for (std::size_t i = 0; i < s.crankAngle.size(); ++i) {
    const double p = s.crankAngle[i];
    // The file gives the times to 1e-6 ms of a 40 ms cycle: 1e-7 rad.
    EXPECT_NEAR(p, 2 * kPi * static_cast<double>(i) / 48, 1e-7);
    worstAngle = std::max(
        worstAngle, std::abs(s.deviation[i] - (0.03 * std::sin(p) - 0.005 * std::cos(2 * p))));
    // The crank speed the model takes from the angle's spline, against the
    // measured one, relative to the mean.
    worstSpeed = std::max(worstSpeed, std::abs(angle.evaluate(p).slope -
                                               (0.03 * std::cos(p) + 0.01 * std::sin(2 * p))));
  }
  // The speed's spline integrated exactly: fourth order in the spacing
  // h = 2 pi / 48 (about h^4 / 180 times the fifth derivative, 6e-7; measured
  // 4.6e-8 rad and 3.7e-7), where the trapezoid rule's second order left
  // 7.5e-5 rad.
  EXPECT_LT(worstAngle, 2e-7);
  EXPECT_LT(worstSpeed, 2e-6);
}

}  // namespace
}  // namespace beltc

namespace beltc {
namespace {

// Inputs bounded like drive files are (issue 8): a time-series file is read
// only if it is a regular file of at most 16 MB, with at most 100 000 rows
// and lines of at most 64 KB; each limit is one short message at the drive
// file, never an echo of the CSV's content. (100 MB of zero bytes took 10 s
// and 2.5 GB; a 3-million-row series passed and emitted 136 MB of C++.)
class SeriesLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest runs them at once.
    dir_ = std::filesystem::temp_directory_path() /
           ("beltc-series-limits-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The drive of tests/errors/series-missing-file.belt, reading `file`.
  std::unique_ptr<testing::Compiled> compileWith(const std::string& file) {
    std::string drive =
        testing::readFile(testing::sourcePath("tests/errors/series-missing-file.belt"));
    drive.replace(drive.find("series/nowhere.csv"), 18, file);
    auto c = std::make_unique<testing::Compiled>();
    c->model = compileDriveText("series.belt", drive, c->sources, c->diagnostics, dir_.string());
    return c;
  }
  // The one diagnostic, which must be an error with `code` that says `words`.
  void expectOne(const testing::Compiled& c, Code code, const std::string& words) {
    EXPECT_FALSE(c.model);
    ASSERT_EQ(c.diagnostics.all().size(), 1u) << c.messages();
    EXPECT_EQ(c.diagnostics.all()[0].code, code) << c.messages();
    EXPECT_NE(c.diagnostics.all()[0].message.find(words), std::string::npos) << c.messages();
    EXPECT_LT(c.messages().size(), 600u) << c.messages();
  }
  std::filesystem::path dir_;
};

TEST_F(SeriesLimits, AFileOver16MegabytesIsNotRead) {
  std::ofstream(dir_ / "zeros.csv", std::ios::binary) << std::string(17 << 20, '\0');
  expectOne(*compileWith("zeros.csv"), Code::LimitExceeded,
            "has 17 MB; a time series has at most 16 MB");
}

TEST_F(SeriesLimits, ALongLineIsOneShortMessage) {
  std::ofstream(dir_ / "wide.csv") << std::string(10 << 20, 'x') << ",y\n0,0\n";
  expectOne(*compileWith("wide.csv"), Code::LimitExceeded,
            "line 1 of the time-series file has 1.02e+04 KB; a line has at most 64 KB");
}

TEST_F(SeriesLimits, MoreThan100000RowsAreRefused) {
  std::ofstream out(dir_ / "long.csv");
  out << "crank angle [deg],angle deviation [deg]\n";
  for (int i = 0; i <= 150000; ++i) out << i * 720.0 / 150000 << ",0\n";
  out.close();
  expectOne(*compileWith("long.csv"), Code::LimitExceeded,
            "has 150002 lines; a time series has at most 100000 rows");
}

TEST_F(SeriesLimits, ADeviceIsNotRead) {
  expectOne(*compileWith("/dev/zero"), Code::UnreadableFile, "/dev/zero`: not a regular file");
}

// The note used to echo the first line of any readable file (a line of
// /etc/shadow): a file that is no CSV is said to be none, unquoted, and the
// columns of one without the wanted column are named in short excerpts.
TEST_F(SeriesLimits, AFileThatIsNoCsvIsNotQuoted) {
  const std::string secret = "root:$6$secretsalt$secrethash:19000:0:99999:7:::";
  std::ofstream(dir_ / "shadow") << secret << "\n" << secret << "\n";
  const auto c = compileWith("shadow");
  expectOne(*c, Code::CsvMalformed, "is not a CSV file of a time series");
  EXPECT_EQ(c->messages().find("secret"), std::string::npos) << c->messages();

  std::ofstream(dir_ / "wide-header.csv")
      << secret << "," << std::string(200, 'a') << ",c,d,e,f,g,h,i,j,k\n0,1,2,3,4,5,6,7,8,9,10\n";
  const auto w = compileWith("wide-header.csv");
  EXPECT_FALSE(w->model);
  const std::string messages = w->messages();
  EXPECT_NE(
      messages.find("\"root:$6$secretsalt$secrethash:19...\", \"" + std::string(32, 'a') + "...\""),
      std::string::npos)
      << messages;
  EXPECT_NE(messages.find(" and 3 more"), std::string::npos) << messages;
  EXPECT_EQ(messages.find("99999"), std::string::npos) << messages;
}

// 60 003 errors printed 360 010 lines: at most 50 are printed, then how many
// more there are, and the count of all.
TEST(Diagnostics, AtMostFiftyArePrinted) {
  std::string text = "drive D {\n";
  for (int i = 0; i < 200; ++i) text += "  frob X" + std::to_string(i) + " { }\n";
  text += "}\n";
  const auto c = testing::compile(text);
  EXPECT_GE(c->diagnostics.errorCount(), 200);
  std::ostringstream limited, all;
  c->diagnostics.print(limited);
  c->diagnostics.print(all, 0);
  const std::string shown = limited.str();
  EXPECT_EQ(static_cast<int>(std::count(shown.begin(), shown.end(), '\n')),
            50 * 3 + 2);  // each: the message, the line and the caret
  EXPECT_NE(shown.find("more not shown; --max-errors 0 shows all)\n"), std::string::npos);
  EXPECT_NE(shown.find(std::to_string(c->diagnostics.errorCount()) + " errors"), std::string::npos);
  EXPECT_GT(all.str().size(), 3 * shown.size());
}

}  // namespace
}  // namespace beltc

namespace beltc {
namespace {

// Found by the fuzzer: an overlong UTF-8 sequence (E0 8F 8A) passed the
// check and ANTLR's decoder threw on it. Only well-formed UTF-8 is text:
// no overlong forms, no surrogates, nothing beyond U+10FFFF.
TEST(Checker, OnlyWellFormedUtf8IsText) {
  for (const char* bad : {"\xE0\x8F\x8A", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xF0\x8F\xBF\xBF",
                          "\xC0\xAF", "\xE2\x82"}) {
    const auto c = testing::compile(testing::twoPulley("  // " + std::string(bad) + "\n"));
    EXPECT_FALSE(c->model);
    ASSERT_EQ(c->diagnostics.all().size(), 1u) << c->messages();
    EXPECT_EQ(c->diagnostics.all()[0].code, Code::StrayCharacter) << c->messages();
  }
  for (const char* good :
       {"\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\xED\x9F\xBF", "\xF4\x8F\xBF\xBF"}) {
    const auto c = testing::compile(testing::twoPulley("  // " + std::string(good) + "\n"));
    EXPECT_TRUE(c->model) << c->messages();
  }
}

}  // namespace
}  // namespace beltc
