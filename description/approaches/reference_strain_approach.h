// reference_strain="e", with optional <strain ligament="ATF" value="e_i"/> children:
// l_slack = l0 / (1 + e_i), l0 the ligament's length at the candidate's rest location and
// e_i its own strain where a child gives one, else e (OpenSim's slack length from a
// reference strain, with the candidate's rest as the reference pose).
#pragma once

#include "description/approach_kind.h"

namespace ankle {

class ReferenceStrainApproach final : public GivenSlackApproach {
public:
    const KindSpec& spec() const override;
    const ParameterSpec* ligamentValue() const override;
    void slackLengths(const ApproachDescription& a, const ApproachInput& in,
                      std::vector<std::vector<double>>& out) const override;
};

}  // namespace ankle
