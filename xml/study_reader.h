// Reads a prestrain study description from its XML form (the format is documented in
// xml/README.md, "Study description").
#pragma once

#include <functional>
#include <string>

#include "description/study_description.h"

namespace ankle {

// The text of a base model and the name that stands for it in messages and in the
// description's source_file.
struct ModelText {
    std::string xml;
    std::string name;
};

// Supplies the base model named by <base_model file="...">, given that path resolved
// against the study's directory; throws InputError(resolved, 0, ...) if it cannot.
using ModelTextLoader = std::function<ModelText(const std::string& resolved_path)>;

// Reads and validates the study at `path` and its base model, whose file is resolved
// relative to the study file's directory. Throws InputError naming the file and line of
// the offending element, like readModelFile(); an error inside the base model names the
// base model's file and line, and a base model that cannot be read names the study's
// <base_model> line.
StudyDescription readStudyFile(const std::string& path);

// The same for a study held in memory; the base model is resolved relative to the
// directory of `name_for_messages` and read from disk, or supplied by `load_base`.
StudyDescription readStudyString(const std::string& xml, const std::string& name_for_messages);
StudyDescription readStudyString(const std::string& xml, const std::string& name_for_messages,
                                 const ModelTextLoader& load_base);

// The embedded default study (xml/study_table1.xml with the embedded planar_ankle.xml):
// runs with no files around.
StudyDescription readDefaultStudy();

}  // namespace ankle
