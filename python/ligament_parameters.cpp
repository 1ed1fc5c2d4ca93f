#include "python/ligament_parameters.h"

#include <stdexcept>

#include "description/validate.h"

namespace ankle::python {
namespace {

[[noreturn]] void unknown(const Ligament& ligament, const std::string& name) {
    throw std::out_of_range("ligament '" + ligament.name + "' has no parameter '" + name + "'");
}

}  // namespace

std::vector<std::string> ligamentParameterNames(const ModelDescription&, const Ligament&) {
    return {"A", "B", "slack_length", "slack_factor"};
}

double ligamentParameter(const ModelDescription& model, const Ligament& ligament, const std::string& name) {
    if (name == "A") return ligament.A_N;
    if (name == "B") return ligament.B;
    if (name == "slack_length") return slackLength(model, ligament);
    if (name == "slack_factor")
        return ligament.slack_kind == SlackKind::Factor ? ligament.slack_value
                                                        : ligament.slack_value / referenceLength(model, ligament);
    unknown(ligament, name);
}

void setLigamentParameter(Ligament& ligament, const std::string& name, double value) {
    if (name == "A") {
        ligament.A_N = value;
    } else if (name == "B") {
        ligament.B = value;
    } else if (name == "slack_length") {
        ligament.slack_kind = SlackKind::Length;
        ligament.slack_value = value;
    } else if (name == "slack_factor") {
        ligament.slack_kind = SlackKind::Factor;
        ligament.slack_value = value;
    } else {
        unknown(ligament, name);
    }
}

std::string slackKindName(const Ligament& ligament) {
    return ligament.slack_kind == SlackKind::Length ? "slack_length" : "slack_factor";
}

}  // namespace ankle::python
