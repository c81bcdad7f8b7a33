#include "tools/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "beltc/runtime/interrupt.hpp"

namespace beltc {

namespace {

volatile std::sig_atomic_t g_signal = 0;  // what beltc was told
volatile pid_t g_child = 0;               // the child running, if any

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void passOn(int signal) {
  g_signal = signal;
  if (const pid_t child = g_child; child > 0) kill(child, signal);
}

// Installed once, at the first child: before it, beltc has nothing to clean up
// and a signal may end it as usual. A signal beltc was started with ignored
// (nohup) stays ignored.
void installPassOn() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  rt::handleStopSignals(passOn);
}

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kStopSignals) sigaddset(&set, s);
  return set;
}

// The child's side of the fork: only async-signal-safe calls.
[[noreturn]] void becomeChild(char* const* argv, int logFile, int reportFile, pid_t parent,
                              const sigset_t& previousMask) {
  // SIGTERM when beltc dies, and at once if it died before this line.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(128 + SIGTERM);
  if (logFile >= 0) {
    dup2(logFile, STDOUT_FILENO);
    dup2(logFile, STDERR_FILENO);
  }
  sigprocmask(SIG_SETMASK, &previousMask, nullptr);
  execvp(argv[0], argv);
  const int why = errno;
  [[maybe_unused]] const ssize_t written = write(reportFile, &why, sizeof why);
  _exit(127);
}

}  // namespace

int interruptedBy() {
  return g_signal;
}

ProcessResult runProcess(const std::vector<std::string>& argv, bool capture) {
  ProcessResult result;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // The captured output goes to a file that has no name once opened, so that
  // nothing is left behind whatever happens to beltc.
  int logFile = -1;
  if (capture) {
    std::error_code error;
    std::string path = (std::filesystem::temp_directory_path(error) / "beltc-output-XXXXXX").string();
    logFile = mkstemp(path.data());
    if (logFile >= 0) unlink(path.c_str());
  }
  // exec's errno comes back through this pipe, which closes on a successful exec.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    result.startError = std::generic_category().message(errno);
    if (logFile >= 0) close(logFile);
    return result;
  }

  installPassOn();
  const sigset_t blocked = stopSignals();
  sigset_t previous;
  // Blocked from before the fork until the child's pid is known: a signal in
  // between is passed on, not lost.
  sigprocmask(SIG_BLOCK, &blocked, &previous);
  const pid_t parent = getpid();
  const pid_t pid = g_signal ? -1 : fork();
  if (pid == 0) becomeChild(args.data(), logFile, report[1], parent, previous);
  const int forkError = errno;
  close(report[1]);
  if (pid > 0) g_child = pid;
  sigprocmask(SIG_SETMASK, &previous, nullptr);

  if (pid < 0) {
    result.startError =
        g_signal ? "beltc was interrupted" : std::generic_category().message(forkError);
  } else {
    int execError = 0;
    ssize_t got;
    while ((got = read(report[0], &execError, sizeof execError)) < 0 && errno == EINTR) {
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    g_child = 0;
    if (got == static_cast<ssize_t>(sizeof execError)) {
      result.startError = std::generic_category().message(execError);
    } else {
      result.started = true;
      result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
  }
  close(report[0]);
  if (logFile >= 0) {
    if (lseek(logFile, 0, SEEK_SET) == 0) {
      char buffer[65536];
      ssize_t n;
      while ((n = read(logFile, buffer, sizeof buffer)) > 0 ||
             (n < 0 && errno == EINTR))
        if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
    }
    close(logFile);
  }
  return result;
}

}  // namespace beltc
