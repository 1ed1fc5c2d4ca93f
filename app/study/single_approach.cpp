#include "app/study/single_approach.h"

#include <vector>

#include "app/study/study_types.h"

namespace ankle {

std::string singleApproachMessage(const StudyDescription& study, const std::string& out) {
    const std::vector<std::string> names = approachNames(study);
    if (names.size() >= 2) return {};
    const int line = study.approaches.empty() ? 0 : study.approaches.front().line;
    const std::string where = study.source_file + (line > 0 ? ":" + std::to_string(line) : "");
    return where + ": the study has a single approach" + (names.empty() ? "" : " ('" + names.front() + "')") +
           ": nothing to compare, so summary.json has no comparisons; the rest was written to " + out;
}

}  // namespace ankle
