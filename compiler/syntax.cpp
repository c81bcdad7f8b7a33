#include "compiler/syntax.hpp"

#include <charconv>
#include <cstdio>
#include <set>

#include "BeltLexer.h"
#include "BeltParser.h"
#include "antlr4-runtime.h"

namespace beltc {
namespace {

using grammar::BeltLexer;
using grammar::BeltParser;

int codePointLength(const std::string& utf8) {
  int n = 0;
  for (unsigned char c : utf8) n += (c & 0xC0) != 0x80;
  return n;
}

Location tokenLocation(int file, const antlr4::Token* token) {
  if (!token) return {};
  Location loc;
  loc.file = file;
  loc.line = static_cast<int>(token->getLine());
  loc.column = static_cast<int>(token->getCharPositionInLine()) + 1;
  loc.length =
      token->getType() == antlr4::Token::EOF ? 1 : std::max(1, codePointLength(token->getText()));
  return loc;
}

// From the first token of `ctx` to its last, when both are on one line.
Location contextLocation(int file, antlr4::ParserRuleContext* ctx) {
  Location loc = tokenLocation(file, ctx->getStart());
  const antlr4::Token* stop = ctx->getStop();
  if (stop && stop->getLine() == ctx->getStart()->getLine() &&
      stop->getStopIndex() >= ctx->getStart()->getStartIndex()) {
    loc.length = static_cast<int>(stop->getStopIndex() - ctx->getStart()->getStartIndex()) + 1;
  }
  return loc;
}

std::string describeToken(const antlr4::Token* token) {
  switch (token->getType()) {
    case antlr4::Token::EOF:
      return "end of file";
    case BeltLexer::IDENT:
      return "name `" + token->getText() + "`";
    case BeltLexer::NUMBER:
      return "number `" + token->getText() + "`";
    case BeltLexer::STRING:
      return "string " + token->getText();
    default:
      return "`" + token->getText() + "`";
  }
}

std::string describeExpected(const antlr4::misc::IntervalSet& expected,
                             const antlr4::dfa::Vocabulary& vocabulary) {
  std::set<std::string> names;
  for (const ssize_t type : expected.toList()) {
    if (type == static_cast<ssize_t>(antlr4::Token::EOF)) {
      names.insert("end of file");
      continue;
    }
    switch (type) {
      case BeltLexer::IDENT:
        names.insert("a name");
        break;
      case BeltLexer::NUMBER:
        names.insert("a number");
        break;
      case BeltLexer::STRING:
        names.insert("a string");
        break;
      default: {
        std::string literal = vocabulary.getLiteralName(type);
        if (literal.size() >= 2 && literal.front() == '\'')
          literal = literal.substr(1, literal.size() - 2);
        if (!literal.empty()) names.insert("`" + literal + "`");
      }
    }
  }
  std::string text;
  std::size_t i = 0;
  for (const std::string& n : names) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += n;
    ++i;
  }
  return text;
}

// A character as it may be shown in a message: control characters as U+XXXX.
std::string printable(const std::string& character) {
  if (character.size() != 1 || static_cast<unsigned char>(character[0]) >= 0x20) return character;
  char text[8];
  std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(character[0]));
  return text;
}

// How the language writes what typography or a units table would
// (`°`, `N·m`, `→`, `kg·m²`).
std::string asciiSpelling(const std::string& character) {
  static const std::pair<const char*, const char*> kSpellings[] = {
      {"\u00b0", "deg"}, {"\u00b7", "*"},  {"\u00d7", "*"},  {"\u22c5", "*"},
      {"\u2192", "->"},  {"\u00b2", "^2"}, {"\u00b3", "^3"}, {"\u00b5", "u"},
      {"\u03bc", "u"},   {"\u2212", "-"},  {"\u201c", "\""}, {"\u201d", "\""},
      {"\u2013", "-"}};
  for (const auto& [typed, written] : kSpellings)
    if (character == typed) return std::string("; write `") + written + "`";
  return {};
}

// Turns ANTLR's complaints into diagnostics with readable messages.
class DiagnosticListener : public antlr4::BaseErrorListener {
 public:
  DiagnosticListener(int file, Diagnostics& diagnostics) : file_(file), diagnostics_(diagnostics) {}

  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line,
                   size_t column, const std::string& antlrMessage, std::exception_ptr e) override {
    Location loc;
    loc.file = file_;
    loc.line = static_cast<int>(line);
    loc.column = static_cast<int>(column) + 1;
    if (!seen_.insert({loc.line, loc.column}).second) return;  // one complaint per position
    auto* parser = dynamic_cast<antlr4::Parser*>(recognizer);
    parser_ = parser;
    if (!offending || !parser) {
      reportSyntaxError(loc, antlrMessage);
      return;
    }
    loc = tokenLocation(file_, offending);
    switch (offending->getType()) {
      case BeltLexer::UNTERMINATED_STRING:
        diagnostics_.report(Code::UnterminatedString, loc,
                            "string has no closing `\"` on this line");
        return;
      case BeltLexer::UNTERMINATED_COMMENT:
        loc.length = 2;
        diagnostics_.report(Code::UnterminatedComment, loc,
                            "comment is not closed: `*/` is missing");
        return;
      case BeltLexer::STRAY:
        diagnostics_.report(Code::StrayCharacter, loc,
                            "unexpected character `" + printable(offending->getText()) + "`" +
                                asciiSpelling(offending->getText()));
        return;
      default:
        break;
    }
    if (reportNoViableChoice(parser, offending, e)) return;
    const antlr4::misc::IntervalSet expectedTokens = parser->getExpectedTokens();
    if (isRouteEnd(parser, expectedTokens, offending)) return;
    if (auto* block = dynamic_cast<BeltParser::BlockContext*>(parser->getContext());
        block && block->kind && expectedTokens.contains(static_cast<ssize_t>(BeltLexer::T__0))) {
      reportSyntaxError(loc,
                          "unexpected " + describeToken(offending) + "; is `=` missing after `" +
                              block->kind->getText() + "`? (`" + block->kind->getText() +
                              " = value`; a block reads `order 2 { ... }`)");
      return;
    }
    std::string message = "unexpected " + describeToken(offending);
    const std::string expected = describeExpected(expectedTokens, parser->getVocabulary());
    if (!expected.empty()) message += "; expected " + expected;
    reportSyntaxError(loc, message);
  }

 private:
  // One syntax error per line and per declaration: after the first, the
  // parser's recovery would mostly report its own confusion. (Other
  // declarations still get theirs: independent errors in one run.)
  void reportSyntaxError(Location loc, std::string message) {
    const bool newLine = linesWithSyntaxError_.insert(loc.line).second;
    const antlr4::Token* declaration = enclosingDeclaration();
    const bool newDeclaration =
        !declaration || declarationsWithSyntaxError_.insert(declaration->getTokenIndex()).second;
    if (newLine && newDeclaration) diagnostics_.report(Code::SyntaxError, loc, std::move(message));
  }

  // The first token of the declaration being parsed, if any.
  const antlr4::Token* enclosingDeclaration() const {
    for (antlr4::tree::ParseTree* c = parser_ ? parser_->getContext() : nullptr; c; c = c->parent)
      if (auto* d = dynamic_cast<BeltParser::DeclarationContext*>(c)) return d->getStart();
    return nullptr;
  }

  // Where the parser could not choose between alternatives it only notices
  // a token or two after the mistake, and the tokens it expected are those of
  // the choice, not of the place: said at the mistake instead. A name where a
  // property would start and not followed by `=` (`radius: 80 mm`, or
  // `radius = 80 mm mm` with `mm` left over), or a token that cannot follow
  // the one before it (`80 mm^` and then a new line).
  bool reportNoViableChoice(antlr4::Parser* parser, antlr4::Token* offending,
                            std::exception_ptr e) {
    const antlr4::Token* start = nullptr;
    try {
      if (e) std::rethrow_exception(e);
    } catch (const antlr4::NoViableAltException& noViable) {
      start = noViable.getStartToken();
    } catch (...) {
    }
    if (!start || start == offending || offending->getTokenIndex() == 0) return false;
    antlr4::TokenStream* tokens = parser->getTokenStream();
    const antlr4::Token* before = tokens->get(offending->getTokenIndex() - 1);
    if (start->getType() != BeltLexer::IDENT) {
      reportSyntaxError(tokenLocation(file_, offending),
                        "unexpected " + describeToken(offending) + " after `" + before->getText() +
                            "`" +
                            (before->getText() == "^" ? "; the exponent follows it (`kg*m^2`)"
                                                      : std::string()));
      return true;
    }
    const std::string name = "`" + start->getText() + "`";
    if (before == start && reportUnclosedDeclaration(parser, start, offending)) return true;
    if (before == start && offending->getLine() == start->getLine() &&
        offending->getType() != BeltLexer::IDENT) {
      reportSyntaxError(tokenLocation(file_, offending),
                          "unexpected " + describeToken(offending) + " after " + name +
                              "; a property reads `" + start->getText() + " = value`");
      return true;
    }
    const antlr4::Token* previous =
        start->getTokenIndex() > 0 ? tokens->get(start->getTokenIndex() - 1) : nullptr;
    const bool trailing = previous && previous->getLine() == start->getLine() &&
                          previous->getType() != BeltLexer::T__0;  // not after `{`
    reportSyntaxError(tokenLocation(file_, start),
                        "unexpected name " + name + ": a property reads `name = value`" +
                            (trailing ? " (is " + name + " left over from the value before it?)"
                                      : std::string()));
    return true;
  }

  // `kind Name {` where a member of a declaration was expected: the `}`
  // closing that declaration is missing.
  bool reportUnclosedDeclaration(antlr4::Parser* parser, const antlr4::Token* kind,
                                 antlr4::Token* name) {
    BeltParser::DeclarationContext* declaration = nullptr;
    for (antlr4::tree::ParseTree* c = parser->getContext(); c && !declaration; c = c->parent)
      declaration = dynamic_cast<BeltParser::DeclarationContext*>(c);
    if (!declaration || !declaration->kind || !declaration->name ||
        name->getType() != BeltLexer::IDENT ||  // then a token (EOF at least) follows
        parser->getTokenStream()->get(name->getTokenIndex() + 1)->getType() != BeltLexer::T__0)
      return false;
    const std::string outer = declaration->kind->getText() + " " + declaration->name->getText();
    reportSyntaxError(tokenLocation(file_, kind),
                      "`" + kind->getText() + " " + name->getText() + " {` inside `" + outer +
                          "`: is the `}` that closes `" + outer + "` missing?");
    return true;
  }

  // `route Crank` and then the next declaration: the route is too short, not
  // missing an arrow in the middle of the next line.
  bool isRouteEnd(antlr4::Parser* parser, const antlr4::misc::IntervalSet& expected,
                  antlr4::Token* offending) {
    if (!dynamic_cast<BeltParser::RouteContext*>(parser->getContext()) ||
        expected.size() != 1 || !expected.contains(static_cast<ssize_t>(BeltLexer::ARROW)))
      return false;
    const antlr4::Token* last = parser->getTokenStream()->get(offending->getTokenIndex() - 1);
    if (last->getLine() == offending->getLine()) return false;
    diagnostics_.report(Code::RouteTooShort, tokenLocation(file_, last),
                        "the route ends at `" + last->getText() +
                            "`: it lists at least two pulleys, joined by `->` "
                            "(`route Crank -> Alt`)");
    return true;
  }

 public:

 private:
  int file_;
  Diagnostics& diagnostics_;
  std::set<std::pair<int, int>> seen_;
  std::set<int> linesWithSyntaxError_;
  std::set<std::size_t> declarationsWithSyntaxError_;  // by their first token
  antlr4::Parser* parser_ = nullptr;                   // the one reporting
};

class AstBuilder {
 public:
  AstBuilder(int file, Diagnostics& diagnostics) : file_(file), diagnostics_(diagnostics) {}

  ast::Drive drive(BeltParser::DriveContext* ctx) {
    ast::Drive d;
    d.name = ctx->name->getText();
    d.nameLocation = at(ctx->name);
    d.closeLocation = at(ctx->getStop());
    for (BeltParser::ItemContext* item : ctx->item()) {
      if (item->declaration()) d.declarations.push_back(declaration(item->declaration()));
      if (item->route()) d.routes.push_back(route(item->route()));
    }
    return d;
  }

 private:
  Location at(const antlr4::Token* token) const { return tokenLocation(file_, token); }
  Location at(antlr4::ParserRuleContext* ctx) const { return contextLocation(file_, ctx); }

  ast::Declaration declaration(BeltParser::DeclarationContext* ctx) {
    ast::Declaration d;
    d.kind = ctx->kind->getText();
    d.kindLocation = at(ctx->kind);
    d.name = ctx->name->getText();
    d.nameLocation = at(ctx->name);
    d.closeLocation = at(ctx->getStop());
    for (BeltParser::MemberContext* m : ctx->member()) {
      if (m->property()) d.members.push_back({property(m->property())});
      if (m->block()) d.members.push_back({block(m->block())});
    }
    return d;
  }

  ast::Route route(BeltParser::RouteContext* ctx) {
    ast::Route r;
    r.location = at(ctx->ROUTE()->getSymbol());
    for (antlr4::tree::TerminalNode* name : ctx->IDENT())
      r.pulleys.push_back({name->getText(), at(name->getSymbol())});
    return r;
  }

  ast::Property property(BeltParser::PropertyContext* ctx) {
    ast::Property p;
    if (auto* plain = dynamic_cast<BeltParser::PlainPropertyContext*>(ctx)) {
      p.key = plain->key->getText();
      p.keyLocation = at(plain->key);
      p.value = value(plain->value());
    } else if (auto* driven = dynamic_cast<BeltParser::DrivenPropertyContext*>(ctx)) {
      p.key = "driven by";
      p.keyLocation = at(driven->getStart());
      if (driven->excitation) {
        ast::Value v;
        v.kind = ast::NameValue{driven->excitation->getText()};
        v.location = at(driven->excitation);
        p.value = v;
      }
    } else if (auto* output = dynamic_cast<BeltParser::OutputPropertyContext*>(ctx)) {
      p.key = "output every";
      p.keyLocation = at(output->getStart());
      p.keyLocation.length = static_cast<int>(output->EVERY()->getSymbol()->getStopIndex() -
                                              output->getStart()->getStartIndex()) +
                             1;
      p.value = value(output->value());
    }
    return p;
  }

  ast::Block block(BeltParser::BlockContext* ctx) {
    ast::Block b;
    b.kind = ctx->kind->getText();
    b.kindLocation = at(ctx->kind);
    b.location = at(ctx->kind);
    BeltParser::BlockArgumentContext* arg = ctx->argument;
    b.argument.location = at(arg);
    if (arg->number()) {
      ast::Quantity q;
      q.location = at(arg);
      number(arg->number(), q);
      b.argument.kind = q;
    } else {
      b.argument.kind = ast::StringValue{unescape(arg->STRING()->getText())};
    }
    for (BeltParser::BlockPropertyContext* p : ctx->blockProperty()) {
      ast::Property property;
      property.key = p->key->getText();
      property.keyLocation = at(p->key);
      property.value = value(p->value());
      b.properties.push_back(std::move(property));
    }
    return b;
  }

  ast::Value value(BeltParser::ValueContext* ctx) {
    ast::Value v;
    v.location = at(ctx);
    if (auto* q = dynamic_cast<BeltParser::QuantityValueContext*>(ctx)) {
      v.kind = quantity(q->quantity());
    } else if (auto* r = dynamic_cast<BeltParser::RangeValueContext*>(ctx)) {
      ast::RangeValue range{quantity(r->from), quantity(r->to), std::nullopt};
      if (r->step) range.step = quantity(r->step);
      v.kind = std::move(range);
    } else if (auto* vec = dynamic_cast<BeltParser::VectorValueContext*>(ctx)) {
      ast::VectorValue vector;
      for (auto* c : vec->quantity()) vector.components.push_back(quantity(c));
      if (vec->unit()) vector.unit = unit(vec->unit());
      v.kind = std::move(vector);
    } else if (auto* list = dynamic_cast<BeltParser::ListValueContext*>(ctx)) {
      ast::ListValue l;
      for (auto* c : list->quantity()) l.items.push_back(quantity(c));
      if (list->unit()) l.unit = unit(list->unit());
      v.kind = std::move(l);
    } else if (auto* table = dynamic_cast<BeltParser::TableValueContext*>(ctx)) {
      ast::TableValue t;
      t.over = table->over->getText();
      t.overLocation = at(table->over);
      for (auto* e : table->tableEntry())
        t.entries.push_back({quantity(e->key), quantity(e->entry)});
      v.kind = std::move(t);
    } else if (auto* name = dynamic_cast<BeltParser::NameValueContext*>(ctx)) {
      v.kind = ast::NameValue{name->IDENT()->getText()};
    } else if (auto* str = dynamic_cast<BeltParser::StringValueContext*>(ctx)) {
      v.kind = ast::StringValue{unescape(str->STRING()->getText())};
    }
    return v;
  }

  ast::Quantity quantity(BeltParser::QuantityContext* ctx) {
    ast::Quantity q;
    q.location = at(ctx);
    number(ctx->number(), q);
    if (ctx->unit()) q.unit = unit(ctx->unit());
    return q;
  }

  void number(BeltParser::NumberContext* ctx, ast::Quantity& q) {
    const std::string digits = ctx->NUMBER()->getText();
    q.numberText = (ctx->sign ? ctx->sign->getText() : "") + digits;
    double value = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || ptr != digits.data() + digits.size()) {
      diagnostics_.report(Code::OutOfRange, at(ctx),
                          "number `" + q.numberText + "` is out of range");
      value = 0;
    }
    q.number = ctx->sign && ctx->sign->getText() == "-" ? -value : value;
  }

  ast::Unit unit(BeltParser::UnitContext* ctx) {
    ast::Unit u;
    u.location = at(ctx);
    u.text = ctx->getText();
    const auto factors = ctx->unitFactor();
    for (std::size_t i = 0; i < factors.size(); ++i) {
      UnitFactor f;
      f.symbol = factors[i]->getStart()->getText();
      f.divides = i > 0 && ctx->op[i - 1]->getText() == "/";
      if (factors[i]->exponent) {
        ast::Quantity e;
        number(factors[i]->exponent, e);
        f.exponent = e.number;
      }
      u.factors.push_back(f);
      u.factorLocations.push_back(at(factors[i]));
    }
    return u;
  }

  static std::string unescape(const std::string& quoted) {
    std::string text;
    for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
      if (quoted[i] == '\\' && i + 2 < quoted.size()) ++i;
      text += quoted[i];
    }
    return text;
  }

  int file_;
  Diagnostics& diagnostics_;
};

}  // namespace

std::optional<ast::Drive> parseDrive(const SourceManager& sources, int fileIndex,
                                     Diagnostics& diagnostics) {
  const SourceFile& file = sources.file(fileIndex);
  antlr4::ANTLRInputStream input(file.text);
  BeltLexer lexer(&input);
  DiagnosticListener listener(fileIndex, diagnostics);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&listener);
  antlr4::CommonTokenStream tokens(&lexer);
  tokens.fill();  // all of it, so that an error message may look at the tokens after the error
  BeltParser parser(&tokens);
  parser.removeErrorListeners();
  parser.addErrorListener(&listener);
  const int errorsBefore = diagnostics.errorCount();
  BeltParser::FileContext* tree = parser.file();
  if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
  AstBuilder builder(fileIndex, diagnostics);
  ast::Drive drive = builder.drive(tree->drive());
  if (diagnostics.errorCount() > errorsBefore) return std::nullopt;
  return drive;
}

}  // namespace beltc
