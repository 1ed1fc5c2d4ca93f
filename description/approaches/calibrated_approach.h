// calibrated="slack": the candidate model's slack lengths fitted to the candidate's own
// reference curve (model/calibration.h: least squares on Δθ at every load step, exact
// gradients, bounds of ±15 % about the start), starting from the nominal (base) model's
// slack lengths. Every approach sets only slack lengths on the candidate's geometry and
// materials, so the best fit bounds from below the error any of them can reach; how far
// the fitted slack lengths land from the candidate's true ones measures how much of the
// prestrain an angular-stiffness curve identifies. A fit costs far more than a sweep.
#pragma once

#include "description/approach_kind.h"

namespace ankle {

class CalibratedApproach final : public ApproachKind {
public:
    const KindSpec& spec() const override;
    std::vector<std::string> generators() const override { return {"slack"}; }
    bool solvesSlack() const override { return true; }
    void requests(const ApproachDescription& a, const ApproachInput& in, std::vector<SlackRequest>& out) const override;
};

}  // namespace ankle
