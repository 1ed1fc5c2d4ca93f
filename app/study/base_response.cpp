#include "app/study/base_response.h"

#include "app/study/variant_sweep.h"

namespace ankle {

Curve baseModelResponse(const StudyDescription& study) {
    AnkleSystem system(study.base);
    return solveVariant(system, study.base).curve;
}

std::vector<double> loadMoments_Nm(const StudyDescription& study) {
    std::vector<double> m;
    for (int k = 0; k < study.base.load.steps; ++k) m.push_back(study.base.load.momentAt(k));
    return m;
}

}  // namespace ankle
