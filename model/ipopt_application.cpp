#include "model/ipopt_application.h"

namespace ankle {

std::mutex& ipoptLinearSolverMutex() {
    static std::mutex mumps;
    return mumps;
}

ThreadIpoptApplication::~ThreadIpoptApplication() {
    const std::lock_guard<std::mutex> lock(ipoptLinearSolverMutex());
    app = nullptr;  // the last reference: MUMPS's clean-up runs here, under the lock
}

}  // namespace ankle
