#include "beltc/runtime/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>

namespace beltc::rt {

bool progressWanted(bool quiet) {
  return !quiet && isatty(STDERR_FILENO) == 1;
}

ProgressLine::ProgressLine(const char* noun, std::vector<std::string> labels, int workers)
    : shown_(noun && !labels.empty()),
      noun_(noun ? noun : ""),
      labels_(std::move(labels)),
      slots_(static_cast<std::size_t>(std::max(workers, 1))),
      started_(std::chrono::steady_clock::now()) {
  if (!shown_) return;
  thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; })) {
      std::fputs(("\r\033[K" + line()).c_str(), stderr);
      std::fflush(stderr);
      drawn_ = true;
    }
  });
}

ProgressLine::~ProgressLine() {
  if (!shown_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    clear();
  }
  wake_.notify_one();
  thread_.join();
}

void ProgressLine::clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

std::string ProgressLine::line() const {
  const std::size_t total = labels_.size() - skipped_.load(), done = done_.load();
  double fraction = static_cast<double>(done);
  std::string running;
  for (const progress::Slot& s : slots_) {
    const int task = s.task.load(std::memory_order_relaxed);
    if (task < 0) continue;
    const double start = s.start.load(std::memory_order_relaxed);
    const double end = s.end.load(std::memory_order_relaxed);
    const double t = s.time.load(std::memory_order_relaxed);
    char text[64];
    std::snprintf(text, sizeof text, ": %.3g/%.3g s", t, end);
    running += (running.empty() ? "; running " : ", ") + labels_[static_cast<std::size_t>(task)] +
               (end > 0 ? text : "");
    if (end > start) fraction += std::min(1.0, std::max(0.0, (t - start) / (end - start)));
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  char head[160];
  std::snprintf(head, sizeof head, "%zu of %zu %s done", done, total, noun_.c_str());
  std::string text = head;
  // The time left, first (a narrow terminal cuts the end of the line).
  if (fraction > 0.02 * static_cast<double>(total) || done > 0) {
    const double left = elapsed * (static_cast<double>(total) - fraction) / fraction;
    char tail[64];
    std::snprintf(tail, sizeof tail, ", about %.0f s left", left);
    text += tail;
  }
  text += running;
  // One terminal line: what does not fit is cut (a line that wrapped would
  // not be cleared whole).
  winsize size{};
  const std::size_t width =
      ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 8 ? size.ws_col - 1 : 79;
  if (text.size() > width) text = text.substr(0, width - 3) + "...";
  return text;
}

}  // namespace beltc::rt
