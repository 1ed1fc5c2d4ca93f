// What a scalar force law gives at one length: the tension along the line between its two
// points, its derivative and the stored energy, in mm and N.
#pragma once

namespace ankle {

struct LawValue {
    double tension_N = 0;       // T > 0 attracts the two points
    double stiffness_N_mm = 0;  // dT/dl
    double energy_Nmm = 0;      // stored elastic energy [N·mm]
};

}  // namespace ankle
