// Stopping a run cleanly: SIGINT, SIGTERM or SIGHUP ask the run to stop.
// Operating points that are running end at their next integrator step,
// those not started are not run, and what has finished is written (the
// summary says which points were not run); the program then exits with
// 128 + the signal. SIGXFSZ is ignored, so that a file-size limit shows as a
// failed write (named, with its reason) rather than killing the program.
#pragma once

#include <csignal>

namespace beltc::rt {

namespace interrupt_detail {
// The signal that asked the run to stop, or 0 (set by the handler only).
extern volatile std::sig_atomic_t stopSignal;
}  // namespace interrupt_detail

// Installs the handlers (once per process; a signal the process was started
// with ignored stays ignored).
void installStopHandlers();

// Makes `handler` the handler of SIGINT, SIGTERM and SIGHUP, but of those
// the process was started with ignored (nohup): the one way both a program
// and beltc (which passes them on to its child) take the stop signals.
void handleStopSignals(void (*handler)(int));

// The signal that asked the run to stop, or 0: a read of one variable,
// cheap enough for every integrator step.
inline int stopSignal() {
  return interrupt_detail::stopSignal;
}

// "SIGINT", "SIGTERM", ...
const char* signalName(int signal);

}  // namespace beltc::rt
