// How this program keeps Ipopt's applications: one per thread and use, and one lock
// around everything that enters Debian's sequential MUMPS, Ipopt's linear solver.
#pragma once

#include <IpIpoptApplication.hpp>
#include <mutex>

namespace ankle {

// MUMPS keeps Fortran module state: two threads inside it at once abort the program, and
// two threads releasing their solvers at once free its workspace twice. Every Ipopt solve
// holds this mutex (model/calibration.cpp releases it while its callbacks solve the
// statics), and so does every release of an application.
std::mutex& ipoptLinearSolverMutex();

// A thread's own IpoptApplication: setting one up registers all of Ipopt's options, which
// costs more than a small solve, so a thread keeps it. It is released, when the thread
// ends, under ipoptLinearSolverMutex(); threads of a study end together.
class ThreadIpoptApplication {
public:
    ThreadIpoptApplication() = default;
    ThreadIpoptApplication(const ThreadIpoptApplication&) = delete;
    ThreadIpoptApplication& operator=(const ThreadIpoptApplication&) = delete;
    ~ThreadIpoptApplication();

    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

}  // namespace ankle
