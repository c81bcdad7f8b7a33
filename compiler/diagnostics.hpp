// Diagnostics: every user-facing problem is one of these, never a crash.
// Printed as `file:line:col: error: message [E123]`, then the source line and
// a caret, then notes pointing at related places. Codes are stable; the
// catalogue with an example for each is docs/diagnostics.md.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "compiler/source.hpp"

namespace beltc {

enum class Severity { Error, Warning };

// The catalogue. The severity of each code is fixed (see codeInfo).
enum class Code {
  // syntax and files
  SyntaxError,          // E100
  UnterminatedString,   // E101
  UnterminatedComment,  // E102
  StrayCharacter,       // E103
  UnreadableFile,       // E104
  // names and structure
  UndefinedName,          // E200
  DuplicateName,          // E201
  UnknownDeclaration,     // E202
  UnknownProperty,        // E203
  DuplicateProperty,      // E204
  MissingProperty,        // E205
  WrongValueKind,         // E206
  UnknownKeyword,         // E207
  ConflictingProperties,  // E208
  UnusedElement,          // W209
  SecondDeclaration,      // E210
  LimitExceeded,          // E211
  ReservedName,           // E212
  // units
  UnknownUnit,        // E300
  DimensionMismatch,  // E301
  // values
  OutOfRange,         // E400
  TableNotSorted,     // E401
  TableEmpty,         // E402
  SpeedOutsideTable,  // W403
  IrregularityOnly,   // W404
  OutputLongerThanRecord,  // E405
  OutputTooCoarse,         // W406
  CrankTurnsBack,          // E407
  SpeedBeyondAnyEngine,    // W408
  ImplausibleFriction,     // W409
  // route
  RouteMissing,           // E500
  RouteTooShort,          // E501
  RouteRepeatsPulley,     // E502
  PrescribedPulleyCount,  // E503
  PulleyNotInRoute,       // E504
  SecondRoute,            // E505
  WrongRouteElement,      // E506
  // geometry
  OverlappingPulleys,  // E600
  NoCommonTangent,     // E601
  SpanThroughPulley,   // E602
  NotABeltLoop,        // E603
  SmallWrapAngle,      // W604
  InfeasibleArm,       // E605
  SpringPullsOut,      // W606
  ContactWithinStops,  // W607
  RigPastStops,        // W608
  SpanThroughPulleyWithinStops,  // W609
  StiffForExplicitIntegrator,    // W610
  BeyondTheStepLimit,            // E611
  BothSensesClose,               // W612
  // time series
  CsvMalformed,         // E700
  CsvColumnMissing,     // E701
  SeriesTooShort,       // E702
  SeriesNotIncreasing,  // E703
  SeriesSpeedMismatch,  // E704
  SeriesNotClosed,      // W705
  SeriesMeanSpeed,      // W706
  // rotors and couplings
  CouplesOneBody,        // E800
  CouplesTwoPulleys,     // E801
  RotorNotReached,       // E802
  RotorReachedTwice,     // E803
  DrivenBodyPrescribed,  // E804
  TwoDraggingClutches,   // E805
  // belt slip
  SlipWithoutFriction,  // E900
  SlipWithoutDamping,   // E901
  PartialCreep,         // W902
};

struct CodeInfo {
  const char* id;  // "E301"
  Severity severity;
  const char* title;  // for the catalogue
};
const CodeInfo& codeInfo(Code code);

struct Note {
  Location location;
  std::string message;
};

struct Diagnostic {
  Code code;
  Location location;
  std::string message;
  std::vector<Note> notes;

  Severity severity() const { return codeInfo(code).severity; }
};

class Diagnostics {
 public:
  explicit Diagnostics(const SourceManager& sources) : sources_(sources) {}

  // Records a diagnostic; the returned reference stays valid until the next
  // report() (use it to add notes right away).
  Diagnostic& report(Code code, Location location, std::string message);
  void note(Location location, std::string message);  // to the last diagnostic

  int errorCount() const;
  int warningCount() const;
  bool hasErrors() const { return errorCount() > 0; }
  const std::vector<Diagnostic>& all() const { return diagnostics_; }

  // Prints the diagnostics ordered by position (stable), at most `limit` of
  // them (0: all; as -fmax-errors does: 60 000 errors were 360 000 lines),
  // then a count line of all of them.
  static constexpr int kDefaultLimit = 50;
  void print(std::ostream& out, int limit = kDefaultLimit) const;
  std::string format(const Diagnostic& d) const;

 private:
  void printLocation(std::ostream& out, const Location& loc, const char* label,
                     const std::string& message, const char* code) const;
  const SourceManager& sources_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace beltc
