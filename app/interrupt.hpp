// SIGINT and SIGTERM during a long command. The handler only records which signal came; the
// command polls interrupt_signal() between control ticks, stops, writes what it has (telemetry
// marked complete: false, with the reason) and exits with kExitInterrupted (130, the shell's
// 128 + SIGINT). A second signal while the outputs are being written ends the process at once
// (SA_RESETHAND): the atomic outputs then leave no partial file under a final name.
#pragma once

#include <string>

namespace divesim::app {

// Installs the handlers for SIGINT and SIGTERM; call before the first long step of a command.
void install_interrupt_handlers();
// The signal received since install_interrupt_handlers(), or 0.
int interrupt_signal();
// "SIGINT" / "SIGTERM".
std::string interrupt_name(int number);

}  // namespace divesim::app
