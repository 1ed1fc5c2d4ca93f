// The description of a prestrain study: plain data read from an XML file, like the
// model description it refers to. Units as in the file: mm, %.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "description/description.h"
#include "description/parameter_values.h"
#include "description/reference_prestrain.h"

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

// A per-ligament value of an approach: <strain ligament="ATF" value="0.03"/>.
struct LigamentValue {
    std::string ligament;
    int ligament_index = -1;  // into the base model's ligaments; -1: no such ligament
    double value = 0;
    int line = 0;
};

// One <approach> of the study; description/approach_kinds.h has the kinds.
struct ApproachDescription {
    std::string name;
    std::string kind;            // its kind's tag: slack_factor, reference_strain, random, rest_strain
    std::string generator;       // the tag's value for a kind whose tag names a generator (random="eq2")
    ParameterValues parameters;  // every parameter of the kind, defaults filled in
    std::vector<LigamentValue> ligament_values;
    int line = 0;
};

// The paper's approaches, what a study without <approaches> and the old form
// <approaches random="N"/> mean: strain-free (slack_factor 1), 2% shortening (slack_factor
// 0.98) and, when N > 0, "random" (eq2, count N: "random #0" ...). `line` is where they
// were declared (0: nowhere). Defined with the kinds, in description/approach_kinds.cpp.
std::vector<ApproachDescription> classicApproaches(int random_count, int line);

struct StudyDescription {
    std::string name;
    std::string source_file;
    std::string base_model_file;  // as written in the study file (resolved relative to it)
    ModelDescription base;
    std::vector<StudyRun> runs;
    // In the order they are solved and reported; read from <approaches>, or the paper's five
    // (strain-free, 2% shortening, random #0..2) when the study has none.
    std::vector<ApproachDescription> approaches = classicApproaches(3, 0);
    bool perturb_geometry = true;
    bool perturb_materials = true;
    bool perturb_radii = false;
    // How the candidates' reference slack lengths are set: Eq. (2), or target rest strains.
    ReferencePrestrain reference_prestrain;

    // The texts the description was read from, kept so that a shard's manifest can rebuild
    // it anywhere (merge, resume) and so that a changed input is noticed.
    std::string study_xml;
    std::string base_model_xml;
};

}  // namespace ankle
