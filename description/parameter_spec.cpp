#include "description/parameter_spec.h"

#include <sstream>

namespace ankle {
namespace {

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

std::string ParameterSpec::rangeText() const {
    const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
    if (!has_min && !has_max) return "any";
    if (has_min && !has_max) return (min_open ? "> " : "≥ ") + number(min);
    if (!has_min) return (max_open ? "< " : "≤ ") + number(max);
    return std::string("in ") + (min_open ? "(" : "[") + number(min) + ", " + number(max) + (max_open ? ")" : "]");
}

std::string markdownTable(const KindSpec& kind, const std::string& no_default) {
    std::string t = "| attribute | unit | default | allowed | perturbed by mat_mod | meaning |\n";
    t += "|---|---|---|---|---|---|\n";
    for (const ParameterSpec& p : kind.parameters)
        t += "| `" + p.name + "` | " + p.unit + " | " + (p.required() ? no_default : number(p.default_value)) + " | " +
             p.rangeText() + " | " + (p.perturbed ? "yes" : "no") + " | " + p.doc + " |\n";
    return t;
}

}  // namespace ankle
