// random="eq2" count="n": n random approaches, named "NAME #0" to "NAME #n-1", each
// l_slack = l0 · Eq. (2) with the run's m and fresh numbers from the candidate's approach
// stream (approach by approach, ligament by ligament), l0 the ligament's length at the
// candidate's rest location. The paper's three random approaches are count="3".
#pragma once

#include "description/approach_kind.h"

namespace ankle {

class RandomApproach final : public GivenSlackApproach {
public:
    const KindSpec& spec() const override;
    std::vector<std::string> generators() const override { return {"eq2"}; }
    std::string check(const ApproachDescription& a) const override;
    std::vector<std::string> variantNames(const ApproachDescription& a) const override;
    void slackLengths(const ApproachDescription& a, const ApproachInput& in,
                      std::vector<std::vector<double>>& out) const override;
};

}  // namespace ankle
