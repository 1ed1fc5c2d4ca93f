#include "app/study/study_types.h"

namespace ankle {

std::vector<std::string> approachNames(int random_approaches) {
    std::vector<std::string> names = {"strain-free", "2% shortening"};
    for (int k = 0; k < random_approaches; ++k) names.push_back("random #" + std::to_string(k));
    return names;
}

}  // namespace ankle
