// The study's progress line on stderr: candidates done / total, accepted, rate, time left.
// Redrawn in place at most four times a second on a terminal; elsewhere (a batch job's
// log) a line every ten seconds.
#pragma once

#include <chrono>
#include <cstdio>

namespace ankle {

class ProgressMeter {
public:
    // `already_done` candidates (resumed) count as done but not in the rate.
    ProgressMeter(int total, int already_done, bool enabled, std::FILE* out = stderr);

    void update(int done, int accepted);  // prints if enough time has passed
    // The final line, with the counts at the end (a resumed study's earlier records
    // included, which reach the file without an update).
    void finish(int done, int accepted);

private:
    void print(bool final);

    using Clock = std::chrono::steady_clock;
    int total_, already_done_, done_ = 0, accepted_ = 0;
    bool enabled_, terminal_;
    std::FILE* out_;
    Clock::time_point start_, last_print_;
};

}  // namespace ankle
