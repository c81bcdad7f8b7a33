#include "beltc/runtime/results_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <system_error>

#include "beltc/runtime/files.hpp"
#include "beltc/runtime/interrupt.hpp"
#include "beltc/runtime/parallel.hpp"
#include "beltc/runtime/progress.hpp"

namespace beltc::rt {
namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = "manifest.txt";
constexpr std::string_view kManifestHeader = "beltc results 1";

std::string escapeField(const std::string& field) {
  std::string out;
  for (const char c : field) {
    switch (c) {
      case '\\':
        out += "\\\\";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\t') {
      fields.emplace_back();
    } else if (c == '\\' && i + 1 < line.size()) {
      const char e = line[++i];
      fields.back() += e == 't' ? '\t' : e == 'n' ? '\n' : e == 'r' ? '\r' : e;
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::string manifestLine(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "\t" : "") + escapeField(fields[i]);
  return line + "\n";
}

// A previous run's manifest, as far as it is whole (a line cut by a killed
// run is not).
struct Manifest {
  bool valid = false;
  std::string program, settings, end;
  std::set<std::string> files;
  struct Row {
    std::string table, key, seriesFile;
    std::vector<std::string> cells;
    std::vector<std::string> run;  // the `run` line after it
  };
  std::vector<Row> rows;
};

Manifest readManifest(const fs::path& path) {
  Manifest m;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t start = 0;
  bool first = true;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = text.substr(start, end - start);
    if (first) {
      m.valid = line == kManifestHeader;
      if (!m.valid) return m;
      first = false;
      continue;
    }
    const std::vector<std::string> f = splitFields(line);
    if (f[0] == "program" && f.size() == 2) {
      m.program = f[1];
    } else if (f[0] == "settings" && f.size() == 2) {
      m.settings = f[1];
    } else if (f[0] == "file" && f.size() == 2) {
      m.files.insert(f[1]);
    } else if (f[0] == "end" && f.size() == 2) {
      m.end = f[1];
    } else if (f[0] == "row" && f.size() >= 4) {
      m.rows.push_back({f[1], f[2], f[3], {f.begin() + 4, f.end()}, {}});
    } else if (f[0] == "run" && f.size() >= 3 && !m.rows.empty() && m.rows.back().table == f[1] &&
               m.rows.back().key == f[2]) {
      m.rows.back().run.assign(f.begin() + 3, f.end());
    }
  }
  return m;
}

std::string reason(int why) {
  return std::generic_category().message(why);
}

}  // namespace

ManifestInfo readManifestInfo(const std::string& directory) {
  const fs::path path = fs::path(directory) / kManifest;
  ManifestInfo info;
  std::error_code e;
  info.exists = fs::is_regular_file(path, e);
  if (!info.exists) return info;
  const Manifest m = readManifest(path);
  info.valid = m.valid;
  info.program = m.program;
  info.end = m.end;
  for (const Manifest::Row& row : m.rows)
    if (row.table == "summary.csv" && row.cells.size() >= 2 && !row.run.empty())
      info.runs[{row.cells[0], row.cells[1]}] = row.run;
  return info;
}

ResultsDirectory::~ResultsDirectory() {
  if (manifest_) std::fclose(manifest_);
  if (lock_ >= 0) close(lock_);
}

std::string ResultsDirectory::path(const std::string& name) const {
  return (fs::path(directory_) / name).string();
}

bool ResultsDirectory::open(const std::string& directory, const ProgramInfo& program,
                            const std::string& settings, const std::vector<std::string>& files,
                            bool resume, std::string& error) {
  directory_ = directory;
  program_ = program;
  const std::string identity(program.identity);
  std::error_code e;
  fs::create_directories(directory, e);
  if (e) {
    error = "cannot create " + directory + ": " + e.message();
    return false;
  }
  // One run at a time: the lock goes with the process, however it ends.
  lock_ = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_ < 0) {
    error = "cannot use " + directory + ": " + reason(errno);
    return false;
  }
  if (flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    error = errno == EWOULDBLOCK
                ? directory + " is in use by another run (wait for it, or choose another --out)"
                : "cannot lock " + directory + ": " + reason(errno);
    return false;
  }
  // Temporaries of runs that were killed: with the lock held, no other run
  // writes here.
  for (fs::directory_iterator it(directory, e), end; it != end && !e; it.increment(e)) {
    const long owner = temporaryOwner(it->path().filename().string());
    if (owner > 0 && owner != getpid()) fs::remove(it->path(), e);
  }

  const fs::path manifestPath = fs::path(directory) / kManifest;
  const bool hadManifest = fs::exists(manifestPath, e);
  const Manifest previous = hadManifest ? readManifest(manifestPath) : Manifest{};
  if (hadManifest && !previous.valid) {
    error = manifestPath.string() + " is not a beltc results manifest; remove it, or choose " +
            "another --out";
    return false;
  }
  for (const std::string& f : files) {
    if (previous.files.count(f) || !fs::exists(fs::path(directory) / f, e)) continue;
    error = (fs::path(directory) / f).string() +
            " was not written by a beltc run (no manifest lists it); remove it, or choose "
            "another --out";
    return false;
  }
  const bool sameRun = previous.program == identity && previous.settings == settings;
  std::set<std::string> keep;
  if (resume && previous.valid && !sameRun) {
    note_ = "cannot resume: " + directory + " holds the results of " +
            (previous.program != identity ? "another drive (or beltc version)" : "other options") +
            "; every operating point runs";
  } else if (resume && previous.valid) {
    for (const Manifest::Row& row : previous.rows) {
      if (!row.seriesFile.empty() && !fs::exists(fs::path(directory) / row.seriesFile, e))
        continue;  // its series went missing: it runs again
      resumed_[{row.table, row.key}] = row.cells;
      resumedRun_[{row.table, row.key}] = row.run;
      if (!row.seriesFile.empty()) keep.insert(row.seriesFile);
    }
  }
  // The previous run's files go; those this run does not write again are
  // said to have gone (they were stale series beside a new summary).
  const std::set<std::string> written(files.begin(), files.end());
  int stale = 0;
  for (const std::string& f : previous.files) {
    if (keep.count(f)) continue;
    const bool existed = fs::remove(fs::path(directory) / f, e);
    if (e) {
      error = "cannot remove " + path(f) + " of the previous run: " + e.message();
      return false;
    }
    stale += existed && !written.count(f);
  }
  if (stale > 0 && note_.empty())
    note_ = "removed " + std::to_string(stale) + (stale == 1 ? " file" : " files") +
            " of the previous run in " + directory + " that this run does not write";

  std::string header = std::string(kManifestHeader) + "\n" +
                       manifestLine({"program", identity}) + manifestLine({"settings", settings});
  for (const std::string& f : files) header += manifestLine({"file", f});
  if (!writeFileAtomically(manifestPath.string(), header, error)) return false;
  manifest_ = std::fopen(manifestPath.c_str(), "ab");
  if (!manifest_) {
    error = "cannot write " + manifestPath.string() + ": " + reason(errno);
    return false;
  }
  return true;
}

const std::vector<std::string>* ResultsDirectory::resumedRow(const std::string& table,
                                                             const std::string& key) const {
  const auto it = resumed_.find({table, key});
  return it == resumed_.end() ? nullptr : &it->second;
}

bool ResultsDirectory::append(const std::vector<std::string>& fields, std::string& error) {
  const std::string line = manifestLine(fields);
  if (!manifest_ || std::fwrite(line.data(), 1, line.size(), manifest_) != line.size() ||
      std::fflush(manifest_) != 0) {
    error = "cannot write " + path(kManifest) + ": " + reason(errno);
    return false;
  }
  return true;
}

const std::vector<std::string>* ResultsDirectory::resumedRun(const std::string& table,
                                                             const std::string& key) const {
  const auto it = resumedRun_.find({table, key});
  return it == resumedRun_.end() ? nullptr : &it->second;
}

bool ResultsDirectory::recordRow(const std::string& table, const std::string& key,
                                 const std::string& seriesFile,
                                 const std::vector<std::string>& cells,
                                 const std::vector<std::string>& run, std::string& error) {
  std::vector<std::string> fields = {"row", table, key, seriesFile};
  fields.insert(fields.end(), cells.begin(), cells.end());
  if (!append(fields, error)) return false;
  if (run.empty()) return true;
  fields = {"run", table, key};
  fields.insert(fields.end(), run.begin(), run.end());
  return append(fields, error);
}

bool ResultsDirectory::finish(bool interrupted, std::string& error) {
  if (!append({"end", interrupted ? "interrupted" : "complete"}, error)) return false;
  const int closed = std::fclose(manifest_);
  manifest_ = nullptr;
  if (closed != 0) {
    error = "cannot write " + path(kManifest) + ": " + reason(errno);
    return false;
  }
  return true;
}

int runTable(ResultsDirectory& directory, const std::string& table,
             const std::vector<std::string>& header, const std::vector<TableTask>& tasks,
             int workers, const std::function<TaskOutcome(std::size_t, int, CsvWriter*)>& run,
             const std::function<void(std::size_t, const TaskOutcome&)>& report,
             const std::function<std::vector<std::string>(std::size_t)>& notRun,
             std::vector<std::size_t>& interrupted, std::vector<TaskOutcome>* committed,
             const char* progressOf) {
  std::vector<std::string> labels;
  for (const TableTask& t : tasks) labels.push_back(t.key);
  ProgressLine progressLine(progressOf, labels, workers);
  CsvWriter writer;
  if (!writer.open(directory.path(table), header)) {
    std::cerr << "error: " << writer.error() << "\n";
    return 1;
  }
  std::vector<TaskOutcome> outcomes(tasks.size());
  if (committed) committed->assign(tasks.size(), {});
  // On a worker: the task's files are complete (committed) or not there.
  const auto perform = [&](std::size_t k, int worker) noexcept {
    const TableTask& task = tasks[k];
    TaskOutcome& o = outcomes[k];
    try {
      if (const std::vector<std::string>* row = directory.resumedRow(table, task.key)) {
        o.cells = *row;
        if (const std::vector<std::string>* run = directory.resumedRun(table, task.key))
          o.run = *run;
        o.resumed = true;
        return true;
      }
      if (stopSignal()) {
        o.interrupted = true;
        return true;
      }
      CsvWriter series;
      if (!task.seriesFile.empty() &&
          !series.open(directory.path(task.seriesFile), task.seriesHeader)) {
        o.writeError = series.error();
        return false;
      }
      {
        const progress::Running running(progressLine.slot(worker), static_cast<int>(k));
        o = run(k, worker, series.isOpen() ? &series : nullptr);
      }
      if (o.interrupted) return true;  // its series is dropped with `series`
      if (series.isOpen() && !series.commit()) {
        o.writeError = series.error();
        return false;
      }
    } catch (...) {
      o.writeError = internalError();
      return false;
    }
    return true;
  };
  bool writeFailed = false;
  const auto commit = [&](std::size_t k) {
    const TaskOutcome& o = outcomes[k];
    std::string error = o.writeError;
    if (error.empty() && o.interrupted) {
      interrupted.push_back(k);
      writer.rawRow(notRun(k));
      if (committed) {
        TaskOutcome& c = (*committed)[k];
        c.interrupted = true;
        c.cells = notRun(k);
      }
      return true;
    }
    if (error.empty()) {
      writer.rawRow(o.cells);
      directory.recordRow(table, tasks[k].key, tasks[k].seriesFile, o.cells, o.run, error);
      if (committed) (*committed)[k] = o;
    }
    if (!error.empty()) {
      progressLine.hold([&] { std::cerr << "error: " << error << "\n"; });
      writeFailed = true;
      return false;
    }
    progressLine.taskDone(o.resumed);
    progressLine.hold([&] { report(k, o); });
    return true;
  };
  runInOrder(tasks.size(), workers, perform, commit);
  if (writeFailed) return 1;
  if (!writer.commit()) {
    progressLine.hold([&] { std::cerr << "error: " << writer.error() << "\n"; });
    return 1;
  }
  return interrupted.empty() ? 0 : 128 + stopSignal();
}

}  // namespace beltc::rt
