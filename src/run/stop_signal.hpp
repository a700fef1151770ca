#pragma once
// SIGINT and SIGTERM stop a run cleanly (docs/command-line.md: exit status 130 / 143): the handler only
// records the signal; the run looks at it after every step, writes its last checkpoint and throws Stopped.
#include <stdexcept>
#include <string>

namespace crushbox {

class Stopped : public std::runtime_error {
public:
    Stopped(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
    int signal() const { return signal_; }
    int exit_status() const { return 128 + signal_; }

private:
    int signal_;
};

// Installs the handlers of SIGINT and SIGTERM (the program does, once).
void install_stop_handlers();
// The signal received since, or 0.
int stop_signal();

} // namespace crushbox
