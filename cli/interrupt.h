#pragma once
// SIGINT handling: the first Ctrl-C sets a flag that the running simulations poll (their
// progress callback returns false, outputs are written and marked incomplete, exit 130); a
// second Ctrl-C kills the process the default way.

namespace ukemi {

/// Installs the SIGINT handler (idempotent).
void InstallInterruptHandler();

/// Whether SIGINT was received since InstallInterruptHandler().
bool InterruptRequested();

}  // namespace ukemi
