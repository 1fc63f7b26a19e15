#include "train/stop_signal.h"

#include <unistd.h>

#include <csignal>

namespace ppc {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void OnStopSignal(int sig) {
  g_stop_signal = sig;
  std::signal(sig, SIG_DFL);  // a second one ends the process
  constexpr char kMessage[] =
      "\nppc_train: stop requested; stopping after the epoch in progress (a second signal ends at once)\n";
  const ssize_t ignored = write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
  (void)ignored;
}

}  // namespace

void InstallStopSignals() {
  g_stop_signal = 0;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool StopRequested() { return g_stop_signal != 0; }

int StopSignal() { return g_stop_signal; }

}  // namespace ppc
