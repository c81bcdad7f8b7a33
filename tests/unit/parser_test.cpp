#include <gtest/gtest.h>

#include "compiler/syntax.hpp"

namespace beltc {
namespace {

struct Parsed {
  SourceManager sources;
  Diagnostics diagnostics{sources};
  std::optional<ast::Drive> drive;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  const int file = p->sources.add("test.belt", text);
  p->drive = parseDrive(p->sources, file, p->diagnostics);
  return p;
}

TEST(Parser, DeclarationsPropertiesAndLocations) {
  const auto p = parse(
      "drive D {\n"
      "  pulley Alt {\n"
      "    center = (-69, 402) mm\n"
      "    radius = 27.5 mm\n"
      "    load = table(angle) { 0 deg: 2 N*m  90 deg: 3 N*m, }\n"
      "    driven by Engine\n"
      "  }\n"
      "  route A -> B -> C\n"
      "}\n");
  ASSERT_TRUE(p->drive) << p->diagnostics.errorCount();
  const ast::Drive& d = *p->drive;
  EXPECT_EQ(d.name, "D");
  ASSERT_EQ(d.declarations.size(), 1u);
  const ast::Declaration& alt = d.declarations[0];
  EXPECT_EQ(alt.kind, "pulley");
  EXPECT_EQ(alt.name, "Alt");
  EXPECT_EQ(alt.nameLocation.line, 2);
  EXPECT_EQ(alt.nameLocation.column, 10);
  ASSERT_EQ(alt.members.size(), 4u);
  const auto& center = std::get<ast::Property>(alt.members[0].kind);
  EXPECT_EQ(center.key, "center");
  const auto& vector = std::get<ast::VectorValue>(center.value->kind);
  EXPECT_EQ(vector.components[0].number, -69);
  EXPECT_EQ(vector.unit.text, "mm");
  const auto& radius = std::get<ast::Property>(alt.members[1].kind);
  EXPECT_EQ(std::get<ast::Quantity>(radius.value->kind).number, 27.5);
  EXPECT_EQ(radius.keyLocation.line, 4);
  const auto& load = std::get<ast::Property>(alt.members[2].kind);
  const auto& table = std::get<ast::TableValue>(load.value->kind);
  EXPECT_EQ(table.over, "angle");
  ASSERT_EQ(table.entries.size(), 2u);
  EXPECT_EQ(table.entries[1].value.unit.text, "N*m");
  const auto& driven = std::get<ast::Property>(alt.members[3].kind);
  EXPECT_EQ(driven.key, "driven by");
  EXPECT_EQ(std::get<ast::NameValue>(driven.value->kind).name, "Engine");
  ASSERT_EQ(d.routes.size(), 1u);
  EXPECT_EQ(d.routes[0].pulleys.size(), 3u);
  EXPECT_EQ(d.routes[0].pulleys[2].name, "C");
}

TEST(Parser, NumberWithoutUnitIsNotTakenForTheNextKey) {
  // `80` followed by `inertia = ...` on the next line: the name is a key, not a unit.
  const auto p = parse("drive D { pulley P { radius = 80\n inertia = 2 kg*m^2 } }");
  ASSERT_TRUE(p->drive);
  const auto& members = p->drive->declarations[0].members;
  ASSERT_EQ(members.size(), 2u);
  EXPECT_TRUE(
      std::get<ast::Quantity>(std::get<ast::Property>(members[0].kind).value->kind).unit.empty());
}

TEST(Parser, BlocksListsRangesAndUnitExpressions) {
  const auto p = parse(
      "drive D {\n"
      "  excitation E { order 2 { amplitude = 1.4 deg  phase = -10 deg } }\n"
      "  analysis A { speed = 630 rpm .. 1700 rpm step 50 rpm  other = [1, 2, 3] rpm\n"
      "               output every 0.1 ms  stiffness = 2000 N*m/rad^1.5 }\n"
      "}\n");
  ASSERT_TRUE(p->drive);
  const auto& e = p->drive->declarations[0];
  const auto& order = std::get<ast::Block>(e.members[0].kind);
  EXPECT_EQ(order.kind, "order");
  EXPECT_EQ(std::get<ast::Quantity>(order.argument.kind).number, 2);
  EXPECT_EQ(order.properties[1].key, "phase");
  EXPECT_EQ(std::get<ast::Quantity>(order.properties[1].value->kind).number, -10);
  const auto& a = p->drive->declarations[1];
  const auto& range =
      std::get<ast::RangeValue>(std::get<ast::Property>(a.members[0].kind).value->kind);
  EXPECT_EQ(range.from.number, 630);
  ASSERT_TRUE(range.step);
  EXPECT_EQ(range.step->number, 50);
  const auto& list =
      std::get<ast::ListValue>(std::get<ast::Property>(a.members[1].kind).value->kind);
  EXPECT_EQ(list.items.size(), 3u);
  EXPECT_EQ(list.unit.text, "rpm");
  EXPECT_EQ(std::get<ast::Property>(a.members[2].kind).key, "output every");
  const auto& unit =
      std::get<ast::Quantity>(std::get<ast::Property>(a.members[3].kind).value->kind).unit;
  ASSERT_EQ(unit.factors.size(), 3u);
  EXPECT_TRUE(unit.factors[2].divides);
  EXPECT_EQ(unit.factors[2].exponent, 1.5);
}

TEST(Parser, CommentsAndStrings) {
  const auto p = parse(
      "// line comment\n/* block\n comment */ drive D { excitation E {\n"
      "  timeseries \"a \\\"quoted\\\" file.csv\" { time = \"t [s]\" } } }\n");
  ASSERT_TRUE(p->drive);
  const auto& block = std::get<ast::Block>(p->drive->declarations[0].members[0].kind);
  EXPECT_EQ(std::get<ast::StringValue>(block.argument.kind).text, "a \"quoted\" file.csv");
}

TEST(Parser, ReportsEverySyntaxErrorWithItsLocation) {
  const auto p = parse("drive D {\n  pulley P { radius = = 3 mm }\n  pulley Q { x = 1 ; }\n}\n");
  EXPECT_FALSE(p->drive);
  ASSERT_EQ(p->diagnostics.errorCount(), 2);
  EXPECT_EQ(p->diagnostics.all()[0].location.line, 2);
  EXPECT_EQ(p->diagnostics.all()[0].location.column, 23);
  EXPECT_EQ(p->diagnostics.all()[1].code, Code::StrayCharacter);
  EXPECT_EQ(p->diagnostics.all()[1].location.line, 3);
}

TEST(Parser, GarbageNeverCrashes) {
  // Truncations of a valid file at every position give diagnostics, not crashes.
  const std::string text =
      "drive D { belt B { EA = 120 kN } pulley P { center = (1, 2) mm  load = table(time) "
      "{ 0 s: 1 N*m } } route P -> Q analysis A { speed = [1, 2] rpm  output every 1 ms } }";
  for (std::size_t n = 0; n < text.size(); ++n) {
    const auto p = parse(text.substr(0, n));
    EXPECT_FALSE(p->drive) << n;
    EXPECT_GT(p->diagnostics.errorCount(), 0) << n;
  }
  EXPECT_TRUE(parse(text)->drive);
}

// The echoed source line: a control character shows as `?` (and is named in
// the message), a long line as a window around the caret.
TEST(Parser, EchoedLinesArePrintableAndShort) {
  const auto control = parse("drive D {\n  belt B { EA = 1 kN \x01 }\n}\n");
  ASSERT_EQ(control->diagnostics.all().size(), 1u);
  EXPECT_EQ(control->diagnostics.format(control->diagnostics.all()[0]),
            "test.belt:2:22: error: unexpected character `U+0001` [E103]\n"
            "      belt B { EA = 1 kN ? }\n"
            "                         ^\n");
  std::string line = "drive D { belt B {";
  for (int i = 0; i < 40; ++i) line += " DA = 15 N*s";
  const auto long_ = parse(line + " ; } }\n");
  ASSERT_EQ(long_->diagnostics.all().size(), 1u);
  const std::string text = long_->diagnostics.format(long_->diagnostics.all()[0]);
  const std::size_t echo = text.find('\n') + 1, caret = text.find('\n', echo) + 1;
  const std::string echoed = text.substr(echo, caret - echo - 1);
  EXPECT_EQ(echoed.substr(0, 7), "    ...") << text;
  EXPECT_LE(echoed.size(), 4u + 3 + 160);
  // The caret stands under the `;`.
  EXPECT_EQ(echoed[text.find('^', caret) - caret], ';') << text;
}

TEST(Parser, NumbersOutOfRangeAreDiagnosed) {
  const auto p = parse("drive D { pulley P { radius = 1e999 mm } }");
  EXPECT_FALSE(p->drive);
  EXPECT_EQ(p->diagnostics.all().at(0).code, Code::OutOfRange);
}

}  // namespace
}  // namespace beltc
