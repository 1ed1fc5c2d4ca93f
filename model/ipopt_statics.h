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

#include <string>

#include "model/generalized_loads.h"

namespace ankle {

struct IpoptOutcome {
    Pose pose;
    int iterations = 0;
    std::string status;
};

// Minimises the energy over displacements from `start`.
IpoptOutcome minimiseWithIpopt(const GeneralizedLoads& loads, const Pose& start, double sweep_moment_Nm,
                               int max_iterations, double tolerance);

// Over the process so far: Ipopt solves, and the seconds their threads spent inside and
// waiting for the lock that serialises MUMPS (what the lock costs a multi-threaded study).
struct IpoptLockTimes {
    long long solves = 0;
    double held_s = 0;
    double waited_s = 0;
};
IpoptLockTimes ipoptLockTimes();

}  // namespace ankle
