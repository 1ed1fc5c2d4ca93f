#include "app/common/interrupt_guard.h"

#include <atomic>

namespace ankle {
namespace {

// Set by the handler, read by the run's workers.
std::atomic<int> g_interrupt{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void onInterrupt(int signal) { g_interrupt.store(signal); }

}  // namespace

InterruptGuard::InterruptGuard() {
    g_interrupt = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
}

int InterruptGuard::signal() { return g_interrupt.load(); }

}  // namespace ankle
