// Small file helpers of the command line (writing goes through
// rt::AtomicFile, so that no output is ever half written).
#pragma once

#include <filesystem>
#include <string>

#include "beltc/runtime/files.hpp"

namespace beltc {

using rt::writeFileAtomically;

// The whole file; false, with "cannot read PATH: REASON" in `error`, if it
// cannot be read.
bool readWholeFile(const std::filesystem::path& path, std::string& contents, std::string& error);

// Sets the file's modification time to now (a cache entry's last use).
void touch(const std::filesystem::path& path);

// The first `count` lines of `text`, with "..." when there are more.
std::string firstLines(const std::string& text, int count);

}  // namespace beltc
