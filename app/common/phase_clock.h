// Wall and CPU time of a program's phases, for `ankle bench-study` and the study's timing
// line. CPU time counts this process and its waited-for children (gnuplot), so that it
// stays meaningful on a machine shared with other work, where wall time is not.
#pragma once

namespace ankle {

struct PhaseTime {
    double wall_s = 0;
    double cpu_s = 0;  // user + system, this process and its reaped children
};

class PhaseClock {
public:
    PhaseClock();  // starts now
    PhaseTime elapsed() const;

private:
    double wall0_ = 0, cpu0_ = 0;
};

// The time since the process started (the kernel's start time of this process), so that
// "command start to report written" includes loading the program and its libraries.
PhaseTime sinceProcessStart();

}  // namespace ankle
