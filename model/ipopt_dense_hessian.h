// The sparsity structure Ipopt asks of a dense Hessian: the lower triangle, row by row.
// Shared by the statics' and the calibration's unconstrained problems.
#pragma once

#include <IpTypes.hpp>

namespace ankle {

inline void denseLowerTriangle(Ipopt::Index n, Ipopt::Index* iRow, Ipopt::Index* jCol) {
    Ipopt::Index k = 0;
    for (Ipopt::Index i = 0; i < n; ++i)
        for (Ipopt::Index j = 0; j <= i; ++j, ++k) {
            iRow[k] = i;
            jCol[k] = j;
        }
}

}  // namespace ankle
