// A clean stop on SIGINT / SIGTERM: the first signal asks the training to stop after the epoch in
// progress (its checkpoint, logs and summary are written as with --stop-after-minutes, and
// --resume continues bit for bit); a second signal of the same kind ends the process at once.
#pragma once

namespace ppc {

// Installs the handlers (ppc_train's main). Idempotent; re-arms both signals after a request.
void InstallStopSignals();

// True once SIGINT or SIGTERM arrived since InstallStopSignals (async-signal-safe flag).
bool StopRequested();

// The signal that asked (SIGINT or SIGTERM), 0 when none did.
int StopSignal();

}  // namespace ppc
