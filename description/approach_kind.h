// What a prestrain approach kind is: its KindSpec (the attribute that declares it and its
// parameters) and how it sets a candidate's slack lengths from the ligament lengths at the
// candidate's rest. The kinds are registered in description/approach_kinds.cpp; each lives
// in its own file in description/approaches/.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "description/parameter_spec.h"
#include "description/study_description.h"

namespace ankle {

// For the kinds' spec tables: a required parameter has no default, a half-open range no end.
constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoBound = std::numeric_limits<double>::infinity();

// What an approach sees of one candidate.
struct ApproachInput {
    const std::vector<double>& rest_length_mm;  // per ligament, at the candidate's rest location
    double m = 0;                               // the run's Eq. (2) parameter
    // The candidate's stream of uniform numbers in [0, 1) for the approaches: every approach
    // that draws takes its numbers from it, in declaration order.
    const std::function<double()>& uniform01;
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
    // Appends one slack-length vector [mm] per variant, each with one entry per ligament.
    virtual void slackLengths(const ApproachDescription& a, const ApproachInput& in,
                              std::vector<std::vector<double>>& out) const = 0;
};

}  // namespace ankle
