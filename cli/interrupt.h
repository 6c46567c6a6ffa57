#pragma once
// Interrupts: SIGINT (Ctrl-C), SIGTERM (what Slurm, CI runners and `timeout` send) and SIGHUP (a
// closed terminal) are handled alike. The first sets a flag that the running simulations poll
// (their progress callback returns false, outputs are written and marked incomplete, a sweep
// keeps its shard file), and the process exits with 128 + the signal's number (130, 143, 129).
// A second signal of any of the three kills the process the default way.

namespace ukemi {

/// Installs the handlers (idempotent).
void InstallInterruptHandler();

/// Whether one of the three signals was received since InstallInterruptHandler().
bool InterruptRequested();

/// The first signal received (SIGINT, SIGTERM or SIGHUP); 0 if none.
int InterruptSignal();

}  // namespace ukemi
