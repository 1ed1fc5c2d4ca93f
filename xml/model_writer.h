// Writes a model description in the XML form that readModelFile() reads.
#pragma once

#include <string>

#include "description/description.h"

namespace ankle {

// The description as an XML document. Reading it back gives the same description
// (every number is written with the fewest digits that read back to the same
// double), and the output depends only on the description, so two written models
// can be compared with diff. Every element is written, <units>, <load> and <solver>
// included; line numbers and source_file are not part of the format. The writer does
// not validate: a description that validateModel() refuses is written as it is.
std::string writeModelString(const ModelDescription& model);

// Writes writeModelString(model) to `path`; throws std::runtime_error if it cannot.
void writeModelFile(const ModelDescription& model, const std::string& path);

}  // namespace ankle
