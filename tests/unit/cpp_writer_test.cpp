// The writer of generated C++ (codegen/cpp_writer.hpp) and the width of what
// it writes.
#include "codegen/cpp_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "codegen/emit.hpp"
#include "compiler/frontend.hpp"
#include "test_paths.hpp"

namespace beltc::codegen {
namespace {

TEST(CppWriter, BlocksIndentWhatTheyHold) {
  CppWriter w;
  w.open("struct A {");
  w.access(" public:");
  w.line("int x;");
  w.line();
  w.open("void f() {", 4);
  w.line("x = 1;");
  w.close();
  w.close("};");
  EXPECT_EQ(w.text(), "struct A {\n public:\n  int x;\n\n  void f() {\n      x = 1;\n  }\n};\n");
}

TEST(CppWriter, CommentsAreWrappedWithinTheWidth) {
  CppWriter w;
  w.indent(4);
  std::string words;
  for (int i = 0; i < 60; ++i) words += (i ? " " : "") + std::string("word") + std::to_string(i);
  w.comment(words);
  std::istringstream lines(w.text());
  std::string line, joined;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_LE(static_cast<int>(line.size()), kWidth) << line;
    ASSERT_EQ(line.rfind("    // ", 0), 0u) << line;
    joined += (joined.empty() ? "" : " ") + line.substr(7);
  }
  EXPECT_GT(count, 1);
  EXPECT_EQ(joined, words);  // no word lost, none split
}

TEST(CppWriter, ListsBreakBeforeTheWidthUnderTheirFirstItem) {
  CppWriter w;
  w.indent(2);
  std::vector<std::string> items;
  for (int i = 0; i < 40; ++i) items.push_back(std::to_string(1000 + i));
  w.list("int a[] = {", items, "};");
  std::istringstream lines(w.text());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("  int a[] = {1000, 1001,", 0), 0u) << line;
  int count = 1;
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_EQ(line.rfind(std::string(13, ' ') + "10", 0), 0u) << line;  // under `1000`
  }
  EXPECT_GT(count, 1);
  for (std::istringstream all(w.text()); std::getline(all, line);)
    EXPECT_LE(static_cast<int>(line.size()), kWidth) << line;
  EXPECT_NE(w.text().find("1039};\n"), std::string::npos);

  CppWriter small;
  small.list("f(", {"a", "b"}, ");");
  EXPECT_EQ(small.text(), "f(a, b);\n");
}

// Every example's generated program: no line longer than the width, none
// ending in a space.
TEST(GeneratedCode, LinesOfEveryExampleFitTheWidth) {
  int examples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::sourcePath("examples"))) {
    if (entry.path().extension() != ".belt") continue;
    ++examples;
    SourceManager sources;
    Diagnostics diagnostics(sources);
    const std::optional<ir::Model> model =
        compileDrive(entry.path().string(), sources, diagnostics);
    ASSERT_TRUE(model) << entry.path();
    std::istringstream lines(emitCpp(*model));
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      EXPECT_LE(static_cast<int>(line.size()), kWidth) << entry.path() << ":" << number;
      EXPECT_TRUE(line.empty() || line.back() != ' ') << entry.path() << ":" << number;
    }
  }
  EXPECT_GE(examples, 5);
}

}  // namespace
}  // namespace beltc::codegen
