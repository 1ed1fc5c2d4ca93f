// Ipopt's path for ill-conditioned statics: the same energy minimisation as the
// Assembler's, through Ipopt's C++ TNLP interface (its C interface clashes with the copy
// of Ipopt inside Simbody's SimTKmath). For either joint type it minimises the energy of
// the load anchored at `start` (model/anchored_load.h; for a planar joint that is the
// total energy up to a constant) with its exact gradient and the symmetrised stiffness as
// Hessian (exact for a planar joint; a free joint's leaves out the curvature of the
// exponential map), kept within ±1 rad and ±10 mm of `start` per mobility by a penalty
// that is zero inside that box. Ipopt is called even when `start` already meets the
// tolerance; the caller finishes with Newton steps from the pose it returns.
#pragma once

#include <mutex>
#include <string>

#include "model/generalized_loads.h"

namespace ankle {

struct IpoptOutcome {
    Pose pose;
    int iterations = 0;
    std::string status;
};

// Debian's sequential MUMPS, Ipopt's linear solver, keeps Fortran module state: two
// threads inside it at once abort the program. Every Ipopt solve in the program holds
// this mutex (model/calibration.cpp releases it while its callbacks solve the statics).
std::mutex& ipoptLinearSolverMutex();

// Minimises the energy over displacements from `start`.
IpoptOutcome minimiseWithIpopt(const GeneralizedLoads& loads, const Pose& start, double sweep_moment_Nm,
                               int max_iterations, double tolerance);

}  // namespace ankle
