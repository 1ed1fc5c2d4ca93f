// The description of a prestrain study: plain data read from an XML file, like the
// model description it refers to. Units as in the file: mm, %.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "description/description.h"

namespace ankle {

// One run of Table 1: bounds of the perturbation and the heuristic m of Eq. (2).
struct StudyRun {
    std::string id;
    double geo_mod_mm = 0;   // ± bound on every attachment and sphere-centre coordinate
    double mat_mod_pct = 0;  // ± bound on every A, B and E, in percent
    double m = 5;            // Eq. (2): l_slack = l_rest (100 + m/2 − Rand·m)/100
    int candidates = 500;
    std::uint64_t seed = 1;
    int line = 0;
};

struct StudyDescription {
    std::string name;
    std::string source_file;
    std::string base_model_file;  // as written in the study file (resolved relative to it)
    ModelDescription base;
    std::vector<StudyRun> runs;
    int random_approaches = 3;
    bool perturb_geometry = true;
    bool perturb_materials = true;
    bool perturb_radii = false;

    // The texts the description was read from, kept so that a shard's manifest can rebuild
    // it anywhere (merge, resume) and so that a changed input is noticed.
    std::string study_xml;
    std::string base_model_xml;
};

}  // namespace ankle
