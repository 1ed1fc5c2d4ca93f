// Ipopt's path for ill-conditioned statics: the same energy minimisation as the
// Assembler's, through Ipopt's C++ TNLP interface (its C interface clashes with the copy
// of Ipopt inside Simbody's SimTKmath). Planar joint: the total energy, with exact
// gradient and Hessian, unbounded. Free joint: the energy of the load anchored at
// `start` (model/anchored_load.h) with its exact gradient, kept within ±1 rad and ±10 mm
// of `start` per mobility by a penalty that is zero inside that box; a start whose
// gradient already meets the tolerance is returned without calling Ipopt.
#pragma once

#include "model/generalized_loads.h"

namespace ankle {

struct IpoptOutcome {
    bool converged = false;
    Pose pose;
    int iterations = 0;
    std::string status;
};

// Minimises the energy over displacements from `start`.
IpoptOutcome minimiseWithIpopt(const GeneralizedLoads& loads, const Pose& start, double sweep_moment_Nm,
                               int max_iterations, double tolerance);

}  // namespace ankle
