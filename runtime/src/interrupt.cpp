#include "beltc/runtime/interrupt.hpp"

#include <signal.h>

#include <initializer_list>

namespace beltc::rt {

namespace interrupt_detail {
volatile std::sig_atomic_t stopSignal = 0;
}

namespace {
extern "C" void askToStop(int signal) {
  interrupt_detail::stopSignal = signal;
}
}  // namespace

void handleStopSignals(void (*handler)(int)) {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(s, &action, nullptr);
  }
}

void installStopHandlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  handleStopSignals(askToStop);
  std::signal(SIGXFSZ, SIG_IGN);
}

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "a signal";
  }
}

}  // namespace beltc::rt
