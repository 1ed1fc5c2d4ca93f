#include "description/approaches/calibrated_approach.h"

namespace ankle {

const KindSpec& CalibratedApproach::spec() const {
    static const KindSpec spec{
        "calibrated",
        "The candidate model's slack lengths fitted to the candidate's reference curve (`slack`: "
        "every ligament's), from the nominal (base) model's slack lengths",
        {}};
    return spec;
}

void CalibratedApproach::requests(const ApproachDescription&, const ApproachInput&,
                                  std::vector<SlackRequest>& out) const {
    SlackRequest r;
    r.rule = SlackRule::Calibrated;
    out.push_back(std::move(r));
}

}  // namespace ankle
