// Loads the model a command names, or the embedded default when none is named.
#pragma once

#include <string>

#include "description/description.h"

namespace ankle {

ModelDescription loadModel(const std::string& path_or_empty);

}  // namespace ankle
