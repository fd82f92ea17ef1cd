#include "vservo/hal/stop_signal.hpp"

#include <csignal>

namespace vservo::hal {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): a signal handler's only channel

extern "C" void on_stop_signal(int number) { g_stop_signal = number; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() { return g_stop_signal != 0; }

int stop_signal() { return g_stop_signal; }

}  // namespace vservo::hal
