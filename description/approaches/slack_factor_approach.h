// slack_factor="f": l_slack = f · l0, l0 the ligament's length at the candidate's rest
// location (1: strain-free; 0.98: the common 2 % shortening).
#pragma once

#include "description/approach_kind.h"

namespace ankle {

class SlackFactorApproach final : public GivenSlackApproach {
public:
    const KindSpec& spec() const override;
    void slackLengths(const ApproachDescription& a, const ApproachInput& in,
                      std::vector<std::vector<double>>& out) const override;
};

}  // namespace ankle
