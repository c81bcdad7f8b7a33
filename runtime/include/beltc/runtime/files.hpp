// Files that are complete or absent: written under a temporary name next to
// the final one, every write and the close checked, and renamed into place
// only when complete. A reader never finds a file that looks whole but is not
// (a full disk, a killed process); a failure names the file and the reason.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace beltc::rt {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  ~AtomicFile();  // a temporary not committed is removed

  // Creates the temporary for `path` (any previous one of this object is
  // abandoned); false, with error(), if it cannot be created.
  bool open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  // Appends; false once any write has failed (the first failure is kept).
  bool write(std::string_view data);
  // The file will be executable (by whom it is readable).
  void makeExecutable() { executable_ = true; }
  // Flushes, closes and renames the temporary to the path; false, with
  // error(), if any write, the close or the rename failed (the temporary is
  // then removed).
  bool commit();
  // Removes the temporary; nothing appears at the path.
  void abandon();

  const std::string& path() const { return path_; }
  // "cannot write PATH: REASON" after a failure, else empty.
  const std::string& error() const { return error_; }

 private:
  void fail(const std::string& what, int why);
  std::string path_, temporary_, error_;
  std::FILE* file_ = nullptr;
  bool executable_ = false;
};

// `contents` to `path` through an AtomicFile; false with `error` on failure.
bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error);

// The name of the temporary of `path` written by this process:
// `path.partial-<pid>`. A file whose name has this form is unfinished.
std::string temporaryPath(const std::string& path);
// The process that writes temporary `name`, if `name` is one (else 0).
long temporaryOwner(std::string_view name);

}  // namespace beltc::rt
