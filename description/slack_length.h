// How a ligament's slack length is given: the attribute names and ranges of the four
// kinds, and the length they give.
#pragma once

#include "description/description.h"
#include "description/parameter_spec.h"

namespace ankle {

// The kinds as parameters, in SlackKind's order (one of them per ligament, or none).
const KindSpec& slackSpec();
const ParameterSpec& slackParameter(SlackKind kind);

}  // namespace ankle
