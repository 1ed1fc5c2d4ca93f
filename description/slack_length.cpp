#include "description/slack_length.h"

namespace ankle {

const KindSpec& slackSpec() {
    static const KindSpec s{
        "slack",
        "the ligament's slack length l_slack; give at most one, none means slack_factor=\"1\"",
        {
            {"slack_factor", "-", 1.0, 0, kUnbounded, true, false, false,
             "l_slack = factor × l_ref, the length at the reference pose; 1: just taut there"},
            {"slack_length", "mm", kRequired, 0, kUnbounded, true, false, false, "l_slack itself"},
            {"reference_strain", "-", kRequired, -1, kUnbounded, true, false, false,
             "the strain at the reference pose: l_slack = l_ref / (1 + reference_strain)"},
            {"rest_strain", "-", kRequired, -1, kUnbounded, true, false, false,
             "the strain at the model's own equilibrium rest, solved jointly with the rest (model/rest_strain.h)"},
        }};
    return s;
}

const ParameterSpec& slackParameter(SlackKind kind) { return slackSpec().parameters.at(static_cast<int>(kind)); }

}  // namespace ankle
