#include "app/study/study_types.h"

#include "description/approach_kinds.h"

namespace ankle {

std::vector<std::string> approachNames(const StudyDescription& study) { return approachVariantNames(study.approaches); }

}  // namespace ankle
