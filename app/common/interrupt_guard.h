// Stopping a long run cleanly on SIGINT or SIGTERM.
#pragma once

#include <csignal>

namespace ankle {

// Catches SIGINT and SIGTERM while it lives and restores the previous handlers. The handler
// resets itself (SA_RESETHAND), so a second signal kills the program as usual.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // The signal that interrupted the run since the newest guard was made (0: none).
    static int signal();

private:
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
};

}  // namespace ankle
