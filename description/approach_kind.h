// What a prestrain approach kind is: its KindSpec (the attribute that declares it and its
// parameters) and what it asks of the study to set a candidate's slack lengths: lengths it
// computes itself from the ligament lengths at the candidate's rest, or a solve the study
// does (the slack lengths that hold target strains at the variant's own rest, or those
// fitted to the candidate's reference curve). The description says what; app/study solves.
// The kinds are registered in description/approach_kinds.cpp; each lives in its own file
// in description/approaches/.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "description/parameter_spec.h"
#include "description/study_description.h"

namespace ankle {

// What an approach sees of one candidate.
struct ApproachInput {
    const std::vector<double>& rest_length_mm;  // per ligament, at the candidate's rest location
    double m = 0;                               // the run's Eq. (2) parameter
    // The candidate's stream of uniform numbers in [0, 1) for the approaches: every approach
    // that draws takes its numbers from it, in declaration order.
    const std::function<double()>& uniform01;
};

// How the study finds one variant's slack lengths.
enum class SlackRule {
    Given,       // `slack_mm` as the kind computed them
    RestStrain,  // those that give each ligament `rest_strain` at the variant's own equilibrium rest
    Calibrated,  // the candidate model's slack lengths fitted to the candidate's reference curve
};

struct SlackRequest {
    SlackRule rule = SlackRule::Given;
    std::vector<double> slack_mm;     // Given: per ligament [mm]; empty for the others
    std::vector<double> rest_strain;  // RestStrain: the target strain per ligament; empty for the others
};

class ApproachKind {
public:
    virtual ~ApproachKind() = default;

    // tag: the attribute of <approach> that declares this kind. parameters: its attributes,
    // the tag's own value first when the tag is a number.
    virtual const KindSpec& spec() const = 0;
    // Non-empty when the tag's value names a generator (random="eq2") instead of being a
    // number: the names it may take.
    virtual std::vector<std::string> generators() const { return {}; }
    // The per-ligament child element the kind takes, `<NAME ligament="ATF" value="..."/>`:
    // its name, unit and the value's range; nullptr when it takes none.
    virtual const ParameterSpec* ligamentValue() const { return nullptr; }
    // A check that a parameter's range cannot say (a whole count): the message, or empty.
    virtual std::string check(const ApproachDescription&) const { return {}; }
    // The variants the declaration stands for, in order: its own name, or one per draw.
    virtual std::vector<std::string> variantNames(const ApproachDescription& a) const { return {a.name}; }
    // Whether the study solves for the variants' slack lengths (rest strains, calibration)
    // rather than the kind computing them: then they cannot be recomputed from a record,
    // so even compact records keep them.
    virtual bool solvesSlack() const { return false; }
    // Whether the study solves them on tree models too (the general statics), where it
    // solves them at all.
    virtual bool solvesSlackOnTrees() const { return false; }
    // Appends one request per variant.
    virtual void requests(const ApproachDescription& a, const ApproachInput& in,
                          std::vector<SlackRequest>& out) const = 0;
};

// A kind whose slack lengths follow from the lengths at the candidate's rest alone.
class GivenSlackApproach : public ApproachKind {
public:
    // Appends one slack-length vector [mm] per variant, each with one entry per ligament.
    virtual void slackLengths(const ApproachDescription& a, const ApproachInput& in,
                              std::vector<std::vector<double>>& out) const = 0;
    void requests(const ApproachDescription& a, const ApproachInput& in, std::vector<SlackRequest>& out) const final {
        std::vector<std::vector<double>> lengths;
        slackLengths(a, in, lengths);
        for (std::vector<double>& s : lengths) out.push_back({SlackRule::Given, std::move(s), {}});
    }
};

}  // namespace ankle
