#include "run/stop_signal.hpp"

#include <csignal>

namespace crushbox {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) { received = signal; }

} // namespace

void install_stop_handlers()
{
    std::signal(SIGINT, record_signal);
    std::signal(SIGTERM, record_signal);
}

int stop_signal() { return received; }

} // namespace crushbox
