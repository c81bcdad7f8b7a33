#include "compiler/diagnostics.hpp"

#include <algorithm>
#include <array>
#include <ostream>
#include <sstream>

namespace beltc {

namespace {
using enum Severity;
constexpr std::array kCatalogue = {
    CodeInfo{"E100", Error, "syntax error"},
    CodeInfo{"E101", Error, "unterminated string"},
    CodeInfo{"E102", Error, "unterminated comment"},
    CodeInfo{"E103", Error, "stray character"},
    CodeInfo{"E104", Error, "file cannot be read"},
    CodeInfo{"E200", Error, "undefined name"},
    CodeInfo{"E201", Error, "duplicate name"},
    CodeInfo{"E202", Error, "unknown declaration kind"},
    CodeInfo{"E203", Error, "unknown property"},
    CodeInfo{"E204", Error, "property given twice"},
    CodeInfo{"E205", Error, "missing property"},
    CodeInfo{"E206", Error, "wrong kind of value"},
    CodeInfo{"E207", Error, "unknown keyword"},
    CodeInfo{"E208", Error, "conflicting properties"},
    CodeInfo{"W209", Warning, "unused element"},
    CodeInfo{"E210", Error, "declared twice where one is allowed"},
    CodeInfo{"E211", Error, "limit exceeded"},
    CodeInfo{"E212", Error, "reserved or overlong name"},
    CodeInfo{"E300", Error, "unknown unit"},
    CodeInfo{"E301", Error, "dimension mismatch"},
    CodeInfo{"E400", Error, "value out of range"},
    CodeInfo{"E401", Error, "table not sorted"},
    CodeInfo{"E402", Error, "table empty"},
    CodeInfo{"W403", Warning, "speed outside the table"},
    CodeInfo{"W404", Warning, "cyclic irregularity given alone"},
    CodeInfo{"E405", Error, "output interval longer than the recording"},
    CodeInfo{"W406", Warning, "output too coarse for the excitation"},
    CodeInfo{"E407", Error, "crank would turn backwards"},
    CodeInfo{"W408", Warning, "speed beyond any engine"},
    CodeInfo{"W409", Warning, "friction coefficient beyond any belt's"},
    CodeInfo{"E500", Error, "no route"},
    CodeInfo{"E501", Error, "route too short"},
    CodeInfo{"E502", Error, "pulley twice in the route"},
    CodeInfo{"E503", Error, "not exactly one driven body (the crank or its hub)"},
    CodeInfo{"E504", Error, "pulley not in the route"},
    CodeInfo{"E505", Error, "second route"},
    CodeInfo{"E506", Error, "route names something that is not a pulley"},
    CodeInfo{"E600", Error, "overlapping pulleys"},
    CodeInfo{"E601", Error, "no common tangent"},
    CodeInfo{"E602", Error, "span runs through a pulley"},
    CodeInfo{"E603", Error, "route is not a belt loop"},
    CodeInfo{"W604", Warning, "small wrap angle"},
    CodeInfo{"E605", Error, "infeasible tensioner geometry"},
    CodeInfo{"W606", Warning, "spring pulls the pulley out of the belt"},
    CodeInfo{"W607", Warning, "arm pulley can touch another pulley within the stops"},
    CodeInfo{"W608", Warning, "rig drives the arm past its stops"},
    CodeInfo{"W609", Warning, "arm moves a span through a pulley within the stops"},
    CodeInfo{"W610", Warning, "too stiff for an explicit integrator"},
    CodeInfo{"E611", Error, "more steps than a run may take"},
    CodeInfo{"W612", Warning, "the route closes with the belt running either way"},
    CodeInfo{"E700", Error, "malformed CSV"},
    CodeInfo{"E701", Error, "CSV column missing"},
    CodeInfo{"E702", Error, "time series shorter than a cycle"},
    CodeInfo{"E703", Error, "time series not increasing"},
    CodeInfo{"E704", Error, "time series speed mismatch"},
    CodeInfo{"W705", Warning, "time series does not close"},
    CodeInfo{"W706", Warning, "time series mean speed differs from its duration's"},
    CodeInfo{"E800", Error, "a coupling joins a body to itself"},
    CodeInfo{"E801", Error, "a coupling joins two pulleys of the belt"},
    CodeInfo{"E802", Error, "a rotor no coupling reaches from the belt"},
    CodeInfo{"E803", Error, "a rotor reached by more than one chain"},
    CodeInfo{"E804", Error, "a clutch or a coupling with friction drives a prescribed body"},
    CodeInfo{"E805", Error, "a body between two couplings with a Coulomb term"},
    CodeInfo{"E900", Error, "a pulley that slips without a friction coefficient"},
    CodeInfo{"E901", Error, "belt slip without belt damping"},
    CodeInfo{"W902", Warning, "creep on some of the belt's pulleys only"},
};
}  // namespace

const CodeInfo& codeInfo(Code code) {
  return kCatalogue.at(static_cast<std::size_t>(code));
}

Diagnostic& Diagnostics::report(Code code, Location location, std::string message) {
  diagnostics_.push_back(Diagnostic{code, location, std::move(message), {}});
  return diagnostics_.back();
}

void Diagnostics::note(Location location, std::string message) {
  if (!diagnostics_.empty()) diagnostics_.back().notes.push_back({location, std::move(message)});
}

int Diagnostics::errorCount() const {
  return static_cast<int>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                                        [](const Diagnostic& d) { return d.severity() == Error; }));
}

int Diagnostics::warningCount() const {
  return static_cast<int>(diagnostics_.size()) - errorCount();
}

void Diagnostics::printLocation(std::ostream& out, const Location& loc, const char* label,
                                const std::string& message, const char* code) const {
  if (!loc.valid()) {
    out << label << ": " << message;
    if (code) out << " [" << code << "]";
    out << "\n";
    return;
  }
  const SourceFile& file = sources_.file(loc.file);
  out << file.path << ":" << loc.line << ":" << loc.column << ": " << label << ": " << message;
  if (code) out << " [" << code << "]";
  out << "\n";
  const std::string_view line = file.lineText(loc.line);
  if (line.empty()) return;
  // The line by code points (columns count them), control characters but tabs
  // and bytes that are not UTF-8 shown as `?`, and a long line cut to a window
  // around the caret.
  std::vector<std::string_view> points;
  for (std::size_t i = 0; i < line.size();) {
    std::size_t n = 1;  // continuation bytes belong to a multi-byte lead only
    if (static_cast<unsigned char>(line[i]) >= 0xC0)
      while (i + n < line.size() && (static_cast<unsigned char>(line[i + n]) & 0xC0) == 0x80) ++n;
    points.push_back(line.substr(i, n));
    i += n;
  }
  constexpr int kBefore = 60, kWidth = 160;
  const int first = points.size() > kWidth ? std::max(1, loc.column - kBefore) : 1;
  const int last = std::min(static_cast<int>(points.size()), first + kWidth - 1);
  std::string echo = first > 1 ? "..." : "", caret(echo.size(), ' ');
  for (int column = first; column <= last; ++column) {
    const std::string_view p = points[static_cast<std::size_t>(column - 1)];
    const unsigned char lead = static_cast<unsigned char>(p[0]);
    const std::size_t expected = lead < 0x80 ? 1 : lead < 0xC2 ? 0 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3
                                 : lead < 0xF5 ? 4 : 0;
    const bool control = p.size() == 1 && (lead < 0x20 || lead == 0x7f) && lead != '\t';
    echo += control || p.size() != expected ? std::string_view("?") : p;  // or not UTF-8
    if (column < loc.column) caret += p[0] == '\t' ? '\t' : ' ';
  }
  if (last < static_cast<int>(points.size())) echo += "...";
  caret += '^';
  for (int i = 1; i < loc.length && static_cast<int>(caret.size()) < kWidth + 3; ++i) caret += '~';
  out << "    " << echo << "\n    " << caret << "\n";
}

std::string Diagnostics::format(const Diagnostic& d) const {
  std::ostringstream out;
  const CodeInfo& info = codeInfo(d.code);
  printLocation(out, d.location, info.severity == Error ? "error" : "warning", d.message, info.id);
  for (const Note& n : d.notes) printLocation(out, n.location, "note", n.message, nullptr);
  return out.str();
}

void Diagnostics::print(std::ostream& out, int limit) const {
  std::vector<const Diagnostic*> ordered;
  for (const Diagnostic& d : diagnostics_) ordered.push_back(&d);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Diagnostic* a, const Diagnostic* b) {
    const Location& x = a->location;
    const Location& y = b->location;
    if (x.file != y.file) return x.file < y.file;
    if (x.line != y.line) return x.line < y.line;
    return x.column < y.column;
  });
  const std::size_t shown =
      limit > 0 ? std::min(ordered.size(), static_cast<std::size_t>(limit)) : ordered.size();
  for (std::size_t i = 0; i < shown; ++i) out << format(*ordered[i]);
  if (shown < ordered.size())
    out << "(" << ordered.size() - shown << " more not shown; --max-errors 0 shows all)\n";
  const int errors = errorCount();
  const int warnings = warningCount();
  if (errors || warnings) {
    out << errors << (errors == 1 ? " error" : " errors") << ", " << warnings
        << (warnings == 1 ? " warning" : " warnings") << "\n";
  }
}

}  // namespace beltc
