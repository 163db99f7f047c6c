#include "driver/stop_request.hpp"

#include <unistd.h>

#include <csignal>

namespace virial::driver {
namespace {
// The one piece of static mutable state in virial: a POSIX signal handler
// can only communicate through an object of static storage duration.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (sig == SIGINT && g_stop_signal != 0) {
    // write(2) and _exit(2) are async-signal-safe; nothing else may be called here.
    static const char msg[] =
        "\nvirial: second SIGINT: ended at once, no checkpoint was written for this step "
        "(`virial restart` continues from the last one, if any)\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(kSecondInterruptStatus);
  }
  g_stop_signal = sig;
}
}  // namespace

void install_stop_handlers() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

bool stop_requested() {
  return g_stop_signal != 0;
}

int stop_signal() {
  return g_stop_signal;
}

}  // namespace virial::driver
