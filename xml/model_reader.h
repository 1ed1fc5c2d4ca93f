// Reads a model description from its XML form (the format is documented in xml/README.md).
#pragma once

#include <string>

#include "description/description.h"

namespace ankle {

// Reads and validates the model in the file at `path`. Throws InputError naming the
// file and the line of the offending element for any problem: a path that is not a
// readable text file of at most 16 MiB, malformed XML, an element or attribute that
// does not belong to the format, a value that is not of its type, and anything
// validateModel() refuses.
ModelDescription readModelFile(const std::string& path);

// The same for a document held in memory; `name_for_messages` stands for the file
// in messages and in the description's source_file.
ModelDescription readModelString(const std::string& xml, const std::string& name_for_messages);

}  // namespace ankle
