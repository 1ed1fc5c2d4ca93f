// The reference planar ankle for tests: read from the shipped XML file.
#pragma once

#include "xml/model_reader.h"

namespace ankle::test {

inline ModelDescription referenceModel(const char* file = "planar_ankle.xml") {
    return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/" + file);
}

}  // namespace ankle::test
