// rest_strain="e", with optional <strain ligament="ATF" value="e_i"/> children: the slack
// lengths that give each ligament the strain e_i (else e) at the approach model's own
// equilibrium rest, solved jointly with that rest (model/rest_strain.h, model/tree_rest_strain.h). Unlike
// reference_strain, whose strain holds at the candidate's rest only until the new slack
// lengths move the rest, this one holds at the rest the variant itself comes to.
#pragma once

#include "description/approach_kind.h"

namespace ankle {

class RestStrainApproach final : public ApproachKind {
public:
    const KindSpec& spec() const override;
    const ParameterSpec* ligamentValue() const override;
    bool solvesSlack() const override { return true; }
    void requests(const ApproachDescription& a, const ApproachInput& in, std::vector<SlackRequest>& out) const override;
};

}  // namespace ankle
