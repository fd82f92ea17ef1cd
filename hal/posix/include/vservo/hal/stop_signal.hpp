// SIGINT and SIGTERM as a request to stop, polled by a process's main loop (which then stops the
// arm and exits cleanly) instead of killing it mid-step.
#pragma once

namespace vservo::hal {

// Installs the handlers (without SA_RESTART, so a blocking poll() returns early).
void install_stop_handlers();
bool stop_requested();
// The signal that asked to stop (SIGINT or SIGTERM), 0 while none has.
int stop_signal();

}  // namespace vservo::hal
