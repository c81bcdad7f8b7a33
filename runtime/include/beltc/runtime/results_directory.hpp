// The results directory of one run (docs/results.md, "The directory").
//
// A run owns its directory while it runs (a lock: a second run into it is
// refused) and records what it writes in DIR/manifest.txt: the program that
// wrote it (the drive's identity), the settings that shape the files, every
// file the run may write, and, as each task (an operating point, a rig
// condition) is committed, its summary row. The next run into the directory
// removes the files the manifest lists, so that no series of an earlier run
// is left beside a new summary, and refuses to overwrite a file no manifest
// lists. With --resume, the tasks the manifest records for the same program
// and settings keep their files and rows and are not run again.
//
// Manifest lines are tab-separated fields (tab, newline and backslash
// escaped as \t, \n, \\):
//   beltc results 1
//   program <identity>      settings <...>      file <name>
//   row <table> <key> <series file> <cell> ...  end complete|interrupted
#pragma once

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "beltc/runtime/output.hpp"
#include "beltc/runtime/program_info.hpp"

namespace beltc::rt {

class ResultsDirectory {
 public:
  ResultsDirectory() = default;
  ResultsDirectory(const ResultsDirectory&) = delete;
  ResultsDirectory& operator=(const ResultsDirectory&) = delete;
  ~ResultsDirectory();

  // Takes `directory` for a run of program `program` (its identity; it must
  // outlive the directory) with `settings` that
  // may write `files` (names in the directory): creates and locks it, and
  // removes what the previous run's manifest lists (with `resume`, all but
  // the files of the tasks it recorded, if its program and settings are
  // these). False, with `error`, if the directory cannot be used.
  bool open(const std::string& directory, const ProgramInfo& program,
            const std::string& settings, const std::vector<std::string>& files, bool resume,
            std::string& error);

  // DIR/name.
  std::string path(const std::string& name) const;
  // The program of the run (open's).
  const ProgramInfo& program() const { return program_; }
  // The row the resumed run recorded for task `key` of `table`, or null.
  const std::vector<std::string>* resumedRow(const std::string& table,
                                             const std::string& key) const;
  // Records that task `key` of `table` is complete, with its series file
  // (or none) and this row; written through at once, so that even a killed
  // run can be resumed.
  // `run` (may be empty) is what running it took, for summary.json: kept
  // in the manifest so that a resumed run has it (resumedRun).
  bool recordRow(const std::string& table, const std::string& key, const std::string& seriesFile,
                 const std::vector<std::string>& cells, const std::vector<std::string>& run,
                 std::string& error);
  const std::vector<std::string>* resumedRun(const std::string& table,
                                             const std::string& key) const;
  // Closes the manifest, saying whether every task ran.
  bool finish(bool interrupted, std::string& error);
  // A note for the user ("cannot resume: ..."), or empty.
  const std::string& note() const { return note_; }

 private:
  bool append(const std::vector<std::string>& fields, std::string& error);

  std::string directory_;
  ProgramInfo program_;
  int lock_ = -1;
  std::FILE* manifest_ = nullptr;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> resumed_, resumedRun_;
  std::string note_;
};

// What DIR/manifest.txt says of the run that wrote DIR (for a report).
struct ManifestInfo {
  bool exists = false;
  bool valid = false;  // its first line is this format's
  std::string program;  // the program's identity
  std::string end;      // "complete", "interrupted", or empty: the run did not finish
  // Of summary.csv's rows, by analysis and speed (the cells' text): what
  // running the point took (steps, rejected steps, events, seconds).
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> runs;
};
ManifestInfo readManifestInfo(const std::string& directory);

// One task of a table (summary.csv, rigs.csv): its key in the manifest, the
// series file it writes (empty for none) and its series header.
struct TableTask {
  std::string key;
  std::string seriesFile;
  std::vector<std::string> seriesHeader;
};

// What running a task gave.
struct TaskOutcome {
  bool interrupted = false;        // stopped or not started: nothing of it is kept
  bool resumed = false;            // taken from the manifest of the run resumed
  std::vector<std::string> cells;  // its row of the table
  std::string writeError;          // its series could not be written: the run stops
  std::string progress;            // what its progress line says
  // What running it took (steps, rejected steps, events, seconds), as text;
  // empty for none.
  std::vector<std::string> run;
};

// Runs the tasks on `workers` threads and writes `table` (with `header`) in
// the order of the tasks: resumed ones from the manifest, others by
// `run(k, worker, series)` (series open when the task writes one), each
// reported by `report(k, outcome)` as it is committed (progress or error
// lines), interrupted ones with the row `notRun(k)`. Returns 0, or 1 when a
// file cannot be written, or 128 + the signal when the run was asked to
// stop; `interrupted` lists the keys of the tasks not run. With `outcomes`,
// each task's outcome as committed (a task not run: `interrupted` set, the
// row notRun's). With `progressOf` ("operating points"), a progress line
// on stderr (progress.hpp) while they run, cleared for each report.
int runTable(ResultsDirectory& directory, const std::string& table,
             const std::vector<std::string>& header, const std::vector<TableTask>& tasks,
             int workers, const std::function<TaskOutcome(std::size_t, int, CsvWriter*)>& run,
             const std::function<void(std::size_t, const TaskOutcome&)>& report,
             const std::function<std::vector<std::string>(std::size_t)>& notRun,
             std::vector<std::size_t>& interrupted,
             std::vector<TaskOutcome>* outcomes = nullptr, const char* progressOf = nullptr);

}  // namespace beltc::rt
