#include "app/study/base_response.h"

#include "app/study/variant_sweep.h"
#include "description/validate.h"
#include "model/rest_strain.h"
#include "model/tree_rest_strain.h"

namespace ankle {

Curve baseModelResponse(const StudyDescription& study) {
    if (!fitsTwoBodyPath(study.base)) {
        if (!hasRestStrains(study.base)) return solveTreeVariant(study.base).curve;
        // As on the two-body path below: the rest strains solved first, the sweep from that rest.
        MultibodySystem system(study.base);
        const TreeRestStrainSolution rs = solveTreeRestStrains(system);
        if (!rs.solved) return {};
        ModelDescription solved = study.base;
        for (std::size_t i = 0; i < solved.ligaments.size(); ++i) {
            solved.ligaments[i].slack_kind = SlackKind::Length;
            solved.ligaments[i].slack_value = rs.slack_mm[i];
        }
        return solveTreeVariant(solved, rs.q).curve;
    }
    AnkleSystem system(study.base);
    // Rest-strain slack lengths are solved with the rest, as `ankle solve` does (the
    // description's value is only a start), and the sweep leaves from that rest.
    Pose start;
    if (hasRestStrains(study.base)) {
        const RestStrainSolution rs = solveRestStrains(system, study.base);
        if (!rs.solved) return {};
        start = rs.rest;
    }
    return solveVariant(system, study.base, start).curve;
}

std::vector<double> baseSlackLengths_mm(const StudyDescription& study) {
    if (!fitsTwoBodyPath(study.base)) {
        // The general path solves no rest strains: the description's own slack lengths.
        std::vector<double> out;
        for (const Ligament& l : study.base.ligaments) out.push_back(slackLength(study.base, l));
        return out;
    }
    AnkleSystem system(study.base);
    if (hasRestStrains(study.base) && !solveRestStrains(system, study.base).solved) return {};
    std::vector<double> out;
    for (int i = 0; i < system.forces().ligamentCount(); ++i) out.push_back(system.forces().ligament(i).slack_mm);
    return out;
}

std::vector<double> loadMoments_Nm(const StudyDescription& study) {
    std::vector<double> m;
    for (int k = 0; k < study.base.load.steps; ++k) m.push_back(study.base.load.sweepAt(k));
    return m;
}

}  // namespace ankle
