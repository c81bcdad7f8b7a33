// The program cache of `beltc run` and `beltc build`: each generated program
// compiled once, under the hash of its code and of the runtime it compiles
// against.
//
// The cache is a directory of the user's own (created 0700; refused when
// another user owns it or others may write to it): a program found there is
// run with the user's rights. Each entry records its program's size and
// content hash and is verified before every use; a damaged entry is rebuilt.
// A program is compiled in a private temporary directory and published by
// one rename, so that concurrent runs of one drive never see a half-written
// file; a temporary whose process is gone is removed by the next use.
//
// Layout: DIR/<key>/{drive, drive.cpp, entry}; DIR/tmp-<pid>-XXXXXX while a
// program is compiled.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace beltc {

// Where the cache is: $BELTC_CACHE_DIR, else $XDG_CACHE_HOME/beltc, else
// $HOME/.cache/beltc; without a home, $XDG_RUNTIME_DIR/beltc, else
// /tmp/beltc-cache-<uid>: a directory of the user's, never a shared one.
std::filesystem::path cacheLocation();

class ProgramCache {
 public:
  // The cache at cacheLocation(), created if missing; nullopt (with the
  // reason in `error`) when it is not the user's own.
  static std::optional<ProgramCache> open(std::string& error);

  const std::filesystem::path& directory() const { return directory_; }

  // The program compiled from `code` (the emitted C++ of `driveFile`): the
  // cached one if it is intact, else compiled now. Prints progress unless
  // `quiet`, and errors always; nullopt on failure, with the exit status in
  // `status` (1, or 128 + a signal when beltc was interrupted).
  std::optional<std::filesystem::path> program(const std::string& code,
                                               const std::string& driveFile, bool quiet,
                                               int& status);

  struct Entry {
    std::string key;
    std::string driveFile;  // as recorded when it was compiled
    std::uintmax_t bytes = 0;
    std::filesystem::file_time_type lastUsed;
    bool intact = false;
  };
  // Every entry, oldest use first.
  std::vector<Entry> entries() const;
  // Removes every entry (and temporary) unused for at least `age`; returns
  // how many entries and bytes went.
  std::pair<int, std::uintmax_t> clean(std::chrono::seconds age);

 private:
  explicit ProgramCache(std::filesystem::path directory) : directory_(std::move(directory)) {}
  void removeAbandoned() const;
  std::optional<std::filesystem::path> compile(const std::string& code,
                                               const std::string& driveFile,
                                               const std::string& key, bool quiet, int& status);

  std::filesystem::path directory_;
};

}  // namespace beltc
