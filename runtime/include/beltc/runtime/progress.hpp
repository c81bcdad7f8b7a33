// The progress line of a run on a terminal (docs/results.md, "Progress"):
// operating points done of all, the simulated time of those running, an
// estimate of the time left, redrawn in place on stderr. Each worker thread
// publishes its point's simulated time through a thread-local slot, one
// relaxed store per integrator step (progress::at).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace beltc::rt {

namespace progress {
struct Slot {
  std::atomic<double> time{0}, start{0}, end{0};  // s, simulated
  std::atomic<int> task{-1};                      // the task it runs, -1: none
};
// The slot of the task this thread runs, or null (no progress line).
inline thread_local Slot* current = nullptr;
// The simulated time this thread's task has reached.
inline void at(double t) {
  if (current) current->time.store(t, std::memory_order_relaxed);
}
// The simulated span this thread's task runs over.
inline void span(double start, double end) {
  if (!current) return;
  current->start.store(start, std::memory_order_relaxed);
  current->time.store(start, std::memory_order_relaxed);
  current->end.store(end, std::memory_order_relaxed);
}
// This thread runs task `task` in `slot` (null: no progress line) while it
// lives: the slot starts afresh, and is let go however the task ends.
class Running {
 public:
  Running(Slot* slot, int task) : slot_(slot) {
    if (!slot_) return;
    slot_->start = 0;
    slot_->time = 0;
    slot_->end = 0;
    slot_->task = task;
    current = slot_;
  }
  ~Running() {
    current = nullptr;
    if (slot_) slot_->task = -1;
  }
  Running(const Running&) = delete;
  Running& operator=(const Running&) = delete;

 private:
  Slot* slot_;
};
}  // namespace progress

// Whether a run shows a progress line: stderr is a terminal and the run is
// not --quiet.
bool progressWanted(bool quiet);

// Draws the line every quarter second while it lives (when `noun`, what the
// tasks are, "operating points", is not null), over the tasks named
// `labels`, run by `workers` threads (each takes slot(worker) while it runs
// a task). Lines printed while it lives go through hold(), which clears the
// progress line first.
class ProgressLine {
 public:
  ProgressLine(const char* noun, std::vector<std::string> labels, int workers);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  progress::Slot* slot(int worker) {
    return shown_ ? &slots_[static_cast<std::size_t>(worker)] : nullptr;
  }
  // A task committed; a resumed one (taken from an earlier run) counts in
  // neither the done nor the total, so that the estimate is of this run.
  void taskDone(bool resumed) { ++(resumed ? skipped_ : done_); }
  // Runs `print` (which writes whole lines) with the progress line cleared.
  template <class F>
  void hold(const F& print) {
    const std::lock_guard<std::mutex> lock(mutex_);
    clear();
    print();
  }

 private:
  void clear();
  std::string line() const;
  bool shown_;
  std::string noun_;
  std::vector<std::string> labels_;
  std::vector<progress::Slot> slots_;
  std::atomic<std::size_t> done_{0}, skipped_{0};
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;  // the terminal
  std::condition_variable wake_;
  bool stopping_ = false;
  bool drawn_ = false;
  std::thread thread_;
};

}  // namespace beltc::rt
