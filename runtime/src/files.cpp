#include "beltc/runtime/files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <system_error>
#include <utility>

namespace beltc::rt {

namespace {
constexpr std::string_view kPartial = ".partial-";
}

std::string temporaryPath(const std::string& path) {
  return path + std::string(kPartial) + std::to_string(getpid());
}

long temporaryOwner(std::string_view name) {
  const std::size_t at = name.rfind(kPartial);
  if (at == std::string_view::npos) return 0;
  const std::string_view digits = name.substr(at + kPartial.size());
  long pid = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
  return error == std::errc() && end == digits.data() + digits.size() && pid > 0 ? pid : 0;
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)),
      temporary_(std::move(other.temporary_)),
      error_(std::move(other.error_)),
      file_(std::exchange(other.file_, nullptr)),
      executable_(other.executable_) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    abandon();
    path_ = std::move(other.path_);
    temporary_ = std::move(other.temporary_);
    error_ = std::move(other.error_);
    file_ = std::exchange(other.file_, nullptr);
    executable_ = other.executable_;
  }
  return *this;
}

AtomicFile::~AtomicFile() {
  abandon();
}

void AtomicFile::fail(const std::string& what, int why) {
  if (error_.empty()) error_ = what + " " + path_ + ": " + std::generic_category().message(why);
}

bool AtomicFile::open(const std::string& path) {
  abandon();
  path_ = path;
  error_.clear();
  temporary_ = temporaryPath(path);
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (!file_) {
    fail("cannot write", errno);
    temporary_.clear();
    return false;
  }
  return true;
}

bool AtomicFile::write(std::string_view data) {
  if (!file_ || !error_.empty()) return false;
  if (!data.empty() && std::fwrite(data.data(), 1, data.size(), file_) != data.size()) {
    fail("cannot write", errno);
    return false;
  }
  return true;
}

bool AtomicFile::commit() {
  if (!file_) return false;
  if (error_.empty() && std::fflush(file_) != 0) fail("cannot write", errno);
  if (error_.empty() && executable_) {
    // Executable by whoever may read it (the mode fopen gave, after the umask).
    struct stat info {};
    if (fstat(fileno(file_), &info) != 0 ||
        fchmod(fileno(file_), (info.st_mode & 0777) | ((info.st_mode & 0444) >> 2)) != 0)
      fail("cannot write", errno);
  }
  // The close reports what the disk refused last (NFS, quotas).
  if (std::fclose(std::exchange(file_, nullptr)) != 0) fail("cannot write", errno);
  if (error_.empty() && std::rename(temporary_.c_str(), path_.c_str()) != 0)
    fail("cannot write", errno);
  if (!error_.empty()) {
    std::remove(temporary_.c_str());
    temporary_.clear();
    return false;
  }
  temporary_.clear();
  return true;
}

void AtomicFile::abandon() {
  if (file_) std::fclose(std::exchange(file_, nullptr));
  if (!temporary_.empty()) std::remove(temporary_.c_str());
  temporary_.clear();
}

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error) {
  AtomicFile file;
  if (file.open(path) && file.write(contents) && file.commit()) return true;
  error = file.error();
  return false;
}

}  // namespace beltc::rt
