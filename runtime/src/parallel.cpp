#include "beltc/runtime/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stop_token>
#include <system_error>
#include <thread>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

namespace beltc::rt {

namespace {
long processorCount() {
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}
}  // namespace

int workerCount(int jobs, std::size_t tasks, int maxWorkers) {
  const long wanted = jobs > 0 ? jobs : processorCount();
  return static_cast<int>(
      std::max(1L, std::min({wanted, static_cast<long>(maxWorkers), static_cast<long>(tasks)})));
}

bool runInOrder(std::size_t count, int workers, const std::function<bool(std::size_t, int)>& task,
                const std::function<bool(std::size_t)>& commit) {
  const auto oneAfterAnother = [&] {
    for (std::size_t k = 0; k < count; ++k) {
      const bool goOn = task(k, 0);
      if (!commit(k)) return false;
      if (!goOn) return true;
    }
    return true;
  };
  if (workers <= 1 || count <= 1) return oneAfterAnother();

  std::mutex mutex;
  std::condition_variable finished;
  // Guarded by `mutex`: 0 not done, 1 done, 2 done and asked to stop.
  std::vector<char> done(count, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto work = [&](const std::stop_token& token, int worker) {
    for (std::size_t k; !token.stop_requested() && !stop && (k = next++) < count;) {
      const bool goOn = task(k, worker);
      if (!goOn) stop = true;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        done[k] = goOn ? 1 : 2;
      }
      finished.notify_one();
    }
  };
  // Declared after everything `work` uses: joined (after a stop request)
  // before those go, on every way out of this function.
  std::vector<std::jthread> threads;
  threads.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) {
    try {
      threads.emplace_back(work, w);
    } catch (const std::system_error&) {
      break;  // resources exhausted: the threads started take every task
    }
  }
  if (threads.empty()) return oneAfterAnother();
  for (std::size_t k = 0; k < count; ++k) {
    char state;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // A task not taken before a stop is never run.
      finished.wait(lock, [&] { return done[k] || (stop && k >= next); });
      state = done[k];
    }
    if (!state) return true;
    if (!commit(k)) {
      stop = true;
      return false;
    }
    if (state == 2) return true;  // the task asked to stop: later ones are not committed
  }
  return true;
}

std::string internalError() {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string("internal error: ") + e.what();
  } catch (...) {
    return "internal error";
  }
}

}  // namespace beltc::rt
