// What a program (generated, or the interpreter's run) says of itself: in
// messages, in the results directory's manifest and in summary.json.
#pragma once

#include <string_view>

namespace beltc::rt {

// What a program (generated, or the interpreter's run) says of itself.
struct ProgramInfo {
  std::string_view drive;    // the drive's name, in messages
  std::string_view results;  // default output directory: results/<this>
  // What determines the results (the drive file, its time series, beltc's
  // version): a run resumes only the results of the same identity.
  std::string_view identity;
  std::string_view version;     // of the beltc that generated it
  std::string_view source;      // the drive file's name, as given to beltc
  std::string_view sourceHash;  // of the drive file's text
  // The drive's elements and nominal layout, a JSON object
  // (compiler/description.hpp), written into summary.json.
  std::string_view description;
};

}  // namespace beltc::rt
