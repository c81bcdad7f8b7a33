// Child processes of beltc (the C++ compiler, a generated program): started
// directly (no shell), tied to beltc's life, and told when beltc is told to
// stop.
//
// A child gets SIGTERM when beltc dies, however it dies (SIGKILL included:
// the kernel's parent-death signal), so that no program goes on running
// and writing under PID 1. A SIGINT, SIGTERM or SIGHUP that beltc receives
// while a child runs is passed on to the child; beltc waits for it to stop
// (a generated program stops cleanly and writes what it has, see
// runtime/interrupt.hpp) and then reports the signal (interruptedBy()).
#pragma once

#include <string>
#include <vector>

namespace beltc {

struct ProcessResult {
  bool started = false;
  std::string startError;  // why it could not be started (errno text), when not started
  int exitCode = -1;       // the exit status, or 128 + the signal that ended it
  std::string output;      // stdout and stderr, when captured
};

// Runs argv[0] (looked up in PATH when it has no slash) and waits. With
// `capture`, its stdout and stderr go to `output` instead of beltc's.
ProcessResult runProcess(const std::vector<std::string>& argv, bool capture);

// The signal (SIGINT, SIGTERM, SIGHUP) beltc received while a child ran, or 0.
int interruptedBy();

}  // namespace beltc
