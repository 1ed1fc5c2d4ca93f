// The reference model (xml/planar_ankle.xml), compiled into the program so that it
// runs without the source tree.
#pragma once

namespace ankle {

// The text of xml/planar_ankle.xml as it was when the program was built.
const char* defaultModelXml();

// The name that stands for the embedded model in messages: "planar_ankle.xml (embedded)".
const char* defaultModelName();

}  // namespace ankle
