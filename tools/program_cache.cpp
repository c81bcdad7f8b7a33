#include "tools/program_cache.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "compiler/hash.hpp"
#include "tools/build_program.hpp"
#include "tools/files.hpp"
#include "tools/process.hpp"

namespace beltc {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kRecordHeader = "beltc program cache entry 1";
constexpr std::string_view kTemporaryPrefix = "tmp-";

std::string fromEnvironment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

std::string octalMode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

// The recorded size and hash of an entry's program.
struct Record {
  std::uintmax_t size = 0;
  std::string hash;
  std::string driveFile;
};

std::optional<Record> readRecord(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header, line;
  if (!std::getline(in, header) || header != kRecordHeader) return std::nullopt;
  Record record;
  bool sized = false;
  while (std::getline(in, line)) {
    if (line.starts_with("size ")) {
      record.size = std::strtoull(line.c_str() + 5, nullptr, 10);
      sized = true;
    } else if (line.starts_with("hash ")) {
      record.hash = line.substr(5);
    } else if (line.starts_with("drive ")) {
      record.driveFile = line.substr(6);
    }
  }
  if (!sized || record.hash.size() != 16) return std::nullopt;
  return record;
}

// Why the entry's program cannot be trusted, or empty if it is intact.
std::string damage(const fs::path& entry) {
  const std::optional<Record> record = readRecord(entry / "entry");
  if (!record) return "no valid record of its program";
  std::string contents, error;
  if (!readWholeFile(entry / "drive", contents, error)) return error;
  if (contents.size() != record->size)
    return "the program has " + std::to_string(contents.size()) + " bytes, " +
           std::to_string(record->size) + " were recorded";
  if (hashHex(contents) != record->hash) return "the program's content hash does not match";
  return {};
}

// A name for the cache's record: one printable line.
std::string printable(const std::string& text) {
  std::string line;
  for (const char c : text) line += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  return line;
}

// An exclusive lock on a file, held while the object lives (and released by
// the kernel when the process dies). Without it (the file cannot be opened),
// concurrent compiles are still safe, only wasteful.
class CompileLock {
 public:
  explicit CompileLock(const fs::path& file)
      : fd_(::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600)) {
    while (fd_ >= 0 && flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  CompileLock(const CompileLock&) = delete;
  CompileLock& operator=(const CompileLock&) = delete;
  ~CompileLock() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_;
};

bool processGone(pid_t pid) {
  return pid > 0 && kill(pid, 0) != 0 && errno == ESRCH;
}

}  // namespace

fs::path cacheLocation() {
  if (const std::string dir = fromEnvironment("BELTC_CACHE_DIR"); !dir.empty()) return dir;
  if (const std::string xdg = fromEnvironment("XDG_CACHE_HOME"); !xdg.empty())
    return fs::path(xdg) / "beltc";
  if (const std::string home = fromEnvironment("HOME"); !home.empty())
    return fs::path(home) / ".cache" / "beltc";
  if (const std::string runtime = fromEnvironment("XDG_RUNTIME_DIR"); !runtime.empty())
    return fs::path(runtime) / "beltc";
  return fs::path("/tmp") / ("beltc-cache-" + std::to_string(geteuid()));
}

std::optional<ProgramCache> ProgramCache::open(std::string& error) {
  const fs::path path = cacheLocation();
  std::error_code ignored;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ignored);
  if (mkdir(path.c_str(), 0700) != 0 && errno != EEXIST) {
    error = "cannot create the program cache " + path.string() + ": " +
            std::generic_category().message(errno);
    return std::nullopt;
  }
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    error = "cannot use the program cache " + path.string() + ": " +
            std::generic_category().message(errno);
    return std::nullopt;
  }
  const std::string refuse = "; beltc does not run programs from it (remove it, or set "
                             "BELTC_CACHE_DIR to a directory of your own)";
  if (!S_ISDIR(info.st_mode)) {
    error = "the program cache " + path.string() + " is not a directory" + refuse;
    return std::nullopt;
  }
  if (info.st_uid != geteuid()) {
    error = "the program cache " + path.string() + " belongs to uid " +
            std::to_string(info.st_uid) + ", not to you (uid " + std::to_string(geteuid()) + ")" +
            refuse;
    return std::nullopt;
  }
  if (info.st_mode & (S_IWGRP | S_IWOTH)) {
    error = "others can write to the program cache " + path.string() + " (mode " +
            octalMode(info.st_mode) + ")" + refuse + ", or `chmod go-w` it";
    return std::nullopt;
  }
  return ProgramCache(path);
}

// Temporaries whose process is gone (a compile killed midway), or older than
// a day (their pid may have been reused), are removed.
void ProgramCache::removeAbandoned() const {
  std::error_code error;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(directory_, error), end; it != end && !error;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(kTemporaryPrefix)) continue;
    const pid_t pid =
        static_cast<pid_t>(std::strtol(name.c_str() + kTemporaryPrefix.size(), nullptr, 10));
    std::error_code timeError;
    const auto modified = fs::last_write_time(it->path(), timeError);
    const bool old = !timeError && now - modified > std::chrono::hours(24);
    if (pid != getpid() && (processGone(pid) || old)) {
      std::error_code removeError;
      fs::remove_all(it->path(), removeError);
    }
  }
}

// Moves an entry out of the way (one rename, so that no run sees it half
// removed) and removes it.
static void discard(const fs::path& directory, const fs::path& entry) {
  static int count = 0;
  const fs::path gone = directory / (std::string(kTemporaryPrefix) + std::to_string(getpid()) +
                                     "-discarded-" + std::to_string(count++));
  std::error_code error;
  fs::rename(entry, gone, error);
  if (!error) fs::remove_all(gone, error);
}

std::optional<fs::path> ProgramCache::program(const std::string& code, const std::string& driveFile,
                                              bool quiet, int& status) {
  removeAbandoned();
  const std::string key = hashHex(code + '\0' + runtimeFingerprint());
  const fs::path entry = directory_ / key;
  // One compile of a program at a time: concurrent runs of a drive wait for
  // the first one's instead of compiling it each.
  const CompileLock lock(directory_ / (key + ".lock"));
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::error_code error;
    if (!fs::exists(entry, error)) {
      if (!compile(code, driveFile, key, quiet, status)) return std::nullopt;
      continue;  // ours, or another run's published first: verified like any entry
    }
    const std::string why = damage(entry);
    if (why.empty()) {
      touch(entry / "entry");  // its last use, for `beltc cache clean --older-than`
      return entry / "drive";
    }
    std::cerr << "note: the cached program " << entry.string() << " is damaged (" << why
              << "); compiling it again\n";
    discard(directory_, entry);
  }
  std::cerr << "error: the program cache " << directory_.string()
            << " keeps losing the program for " << driveFile << "\n";
  status = 1;
  return std::nullopt;
}

std::optional<fs::path> ProgramCache::compile(const std::string& code, const std::string& driveFile,
                                              const std::string& key, bool quiet, int& status) {
  status = 1;
  std::string pattern =
      (directory_ / (std::string(kTemporaryPrefix) + std::to_string(getpid()) + "-XXXXXX"))
          .string();
  if (!mkdtemp(pattern.data())) {
    std::cerr << "error: cannot compile into the program cache " << directory_.string() << ": "
              << std::generic_category().message(errno) << "\n";
    return std::nullopt;
  }
  const fs::path work = pattern;
  const auto fail = [&](const std::string& message) -> std::optional<fs::path> {
    if (!message.empty()) std::cerr << message;
    std::error_code ignored;
    fs::remove_all(work, ignored);
    return std::nullopt;
  };
  std::string error;
  if (!writeFileAtomically(work / "drive.cpp", code, error)) return fail("error: " + error + "\n");
  if (!quiet)
    std::cout << "compiling " << driveFile << " (cached in " << (directory_ / key).string() << ")\n"
              << std::flush;
  const CompileResult compiled = compileProgram((work / "drive.cpp").string(),
                                                (work / "drive").string());
  switch (compiled.outcome) {
    case CompileOutcome::Compiled:
      break;
    case CompileOutcome::CompilerMissing:
      return fail("error: " + compiled.message + "\n");
    case CompileOutcome::Interrupted:
      status = 128 + interruptedBy();
      return fail("beltc: interrupted while compiling " + driveFile + "\n");
    case CompileOutcome::Failed:
      return fail("error: compiling the generated program failed; this is a bug in beltc, please "
                  "report it with the drive file.\n" +
                  firstLines(compiled.message, 40));
  }
  std::string program;
  if (!readWholeFile(work / "drive", program, error)) return fail("error: " + error + "\n");
  const std::string record = std::string(kRecordHeader) + "\nsize " +
                             std::to_string(program.size()) + "\nhash " + hashHex(program) +
                             "\ndrive " + printable(driveFile) + "\n";
  if (!writeFileAtomically(work / "entry", record, error)) return fail("error: " + error + "\n");
  std::error_code renameError;
  fs::rename(work, directory_ / key, renameError);
  if (renameError) fail("");  // another run published it first: theirs is used
  status = 0;
  return directory_ / key / "drive";
}

std::vector<ProgramCache::Entry> ProgramCache::entries() const {
  std::vector<Entry> list;
  std::error_code error;
  for (fs::directory_iterator it(directory_, error), end; it != end && !error;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.starts_with(kTemporaryPrefix) || !it->is_directory()) continue;
    Entry e;
    e.key = name;
    if (const auto record = readRecord(it->path() / "entry")) e.driveFile = record->driveFile;
    std::error_code fileError;
    for (fs::recursive_directory_iterator f(it->path(), fileError), fend; f != fend && !fileError;
         f.increment(fileError))
      if (f->is_regular_file()) e.bytes += f->file_size();
    std::error_code timeError;
    e.lastUsed = fs::exists(it->path() / "entry", timeError)
                     ? fs::last_write_time(it->path() / "entry", timeError)
                     : fs::last_write_time(it->path(), timeError);
    e.intact = damage(it->path()).empty();
    list.push_back(std::move(e));
  }
  std::sort(list.begin(), list.end(),
            [](const Entry& a, const Entry& b) { return a.lastUsed < b.lastUsed; });
  return list;
}

std::pair<int, std::uintmax_t> ProgramCache::clean(std::chrono::seconds age) {
  removeAbandoned();
  const auto now = fs::file_time_type::clock::now();
  int count = 0;
  std::uintmax_t bytes = 0;
  for (const Entry& e : entries()) {
    if (now - e.lastUsed < age) continue;
    discard(directory_, directory_ / e.key);
    std::error_code ignored;
    fs::remove(directory_ / (e.key + ".lock"), ignored);
    ++count;
    bytes += e.bytes;
  }
  return {count, bytes};
}

}  // namespace beltc
