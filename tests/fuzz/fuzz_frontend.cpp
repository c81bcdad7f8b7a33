// libFuzzer target of the front end (scripts/fuzz): any bytes as a drive
// file go through parsing, checking and lowering, and a model that comes out
// is printed and emitted. Whatever the input, beltc must not crash, hang or
// leak, and every diagnostic must point into the file.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "codegen/emit.hpp"
#include "compiler/frontend.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace beltc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SourceManager sources;
  Diagnostics diagnostics(sources);
  // Time series are looked up next to the drives of the diagnostics suite,
  // whose files the seed corpus names.
  const std::optional<ir::Model> model = compileDriveText(
      "fuzz.belt", text, sources, diagnostics, BELTC_SOURCE_DIR "/tests/errors");
  std::ostringstream out;
  diagnostics.print(out, 0);
  for (const Diagnostic& d : diagnostics.all())
    if (!d.location.valid()) std::abort();  // a diagnostic without a location
  if (model) {
    out << ir::print(*model);
    out << emitCpp(*model);
  }
  return 0;
}
