// The default study (xml/study_table1.xml), compiled into the program so that
// `ankle study` runs without the source tree; its base model is the embedded
// planar_ankle.xml (xml/default_model.h).
#pragma once

namespace ankle {

// The text of xml/study_table1.xml as it was when the program was built.
const char* defaultStudyXml();

// The name that stands for the embedded study in messages: "study_table1.xml (embedded)".
const char* defaultStudyName();

}  // namespace ankle
