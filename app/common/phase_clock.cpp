#include "app/common/phase_clock.h"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace ankle {
namespace {

double wallNow() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

double cpuNow() {
    rusage self{}, children{};
    ::getrusage(RUSAGE_SELF, &self);
    ::getrusage(RUSAGE_CHILDREN, &children);
    return seconds(self.ru_utime) + seconds(self.ru_stime) + seconds(children.ru_utime) + seconds(children.ru_stime);
}

}  // namespace

PhaseClock::PhaseClock() : wall0_(wallNow()), cpu0_(cpuNow()) {}

PhaseTime PhaseClock::elapsed() const { return {wallNow() - wall0_, cpuNow() - cpu0_}; }

PhaseTime sinceProcessStart() {
    PhaseTime t;
    t.cpu_s = cpuNow();
    // Field 22 of /proc/self/stat: the start time in clock ticks since boot, on the same
    // clock as CLOCK_BOOTTIME.
    std::ifstream in("/proc/self/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t close = stat.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) return t;
    std::istringstream fields(stat.substr(close + 2));
    std::string f;
    for (int i = 3; i <= 22 && fields >> f; ++i) {
        if (i != 22) continue;
        timespec boot{};
        ::clock_gettime(CLOCK_BOOTTIME, &boot);
        const double now = static_cast<double>(boot.tv_sec) + 1e-9 * static_cast<double>(boot.tv_nsec);
        t.wall_s = now - std::stod(f) / static_cast<double>(::sysconf(_SC_CLK_TCK));
    }
    return t;
}

}  // namespace ankle
