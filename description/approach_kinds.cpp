#include "description/approach_kinds.h"

#include <set>
#include <stdexcept>

#include "description/approaches/calibrated_approach.h"
#include "description/approaches/random_approach.h"
#include "description/approaches/reference_strain_approach.h"
#include "description/approaches/rest_strain_approach.h"
#include "description/approaches/slack_factor_approach.h"
#include "description/input_error.h"

namespace ankle {
namespace {

std::string listed(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The variant names the records already use for the candidate's other variants.
const std::set<std::string> kReservedNames = {"reference", "geometry"};

}  // namespace

const std::vector<const ApproachKind*>& approachKinds() {
    static const SlackFactorApproach slack_factor;
    static const ReferenceStrainApproach reference_strain;
    static const RandomApproach random;
    static const RestStrainApproach rest_strain;
    static const CalibratedApproach calibrated;
    static const std::vector<const ApproachKind*> kinds = {&slack_factor, &reference_strain, &random, &rest_strain,
                                                           &calibrated};
    return kinds;
}

const ApproachKind* findApproachKind(const std::string& tag) {
    for (const ApproachKind* k : approachKinds())
        if (k->spec().tag == tag) return k;
    return nullptr;
}

const ApproachKind& approachKind(const ApproachDescription& approach) {
    if (const ApproachKind* k = findApproachKind(approach.kind)) return *k;
    throw std::invalid_argument("approach '" + approach.name + "' has no known kind ('" + approach.kind + "')");
}

std::vector<std::string> approachVariantNames(const std::vector<ApproachDescription>& approaches) {
    std::vector<std::string> names;
    for (const ApproachDescription& a : approaches)
        for (std::string& n : approachKind(a).variantNames(a)) names.push_back(std::move(n));
    return names;
}

int randomApproachCount(const std::vector<ApproachDescription>& approaches) {
    int n = 0;
    for (const ApproachDescription& a : approaches)
        if (a.kind == "random") n += static_cast<int>(approachKind(a).variantNames(a).size());
    return n;
}

std::vector<ApproachDescription> classicApproaches(int random_count, int line) {
    std::vector<ApproachDescription> out;
    ApproachDescription a;
    a.line = line;
    a.kind = "slack_factor";
    a.name = "strain-free";
    a.parameters.set("slack_factor", 1.0);
    out.push_back(a);
    a.name = "2% shortening";
    a.parameters.set("slack_factor", 0.98);
    out.push_back(a);
    if (random_count > 0) {
        ApproachDescription r;
        r.line = line;
        r.kind = "random";
        r.name = "random";
        r.generator = "eq2";
        r.parameters.set("count", random_count);
        out.push_back(r);
    }
    return out;
}

void validateApproaches(const StudyDescription& study) {
    const auto fail = [&](int line, const std::string& what) { throw InputError(study.source_file, line, what); };
    if (study.approaches.empty()) fail(0, "the study declares no approach");
    std::set<std::string> names, variants;
    for (const ApproachDescription& a : study.approaches) {
        const std::string who = "approach '" + a.name + "': ";
        if (a.name.empty()) fail(a.line, "an approach needs a non-empty name");
        if (kReservedNames.count(a.name))
            fail(a.line, "the approach name '" + a.name + "' is reserved (it names another variant in the records)");
        if (!names.insert(a.name).second) fail(a.line, "duplicate approach name '" + a.name + "'");
        const ApproachKind* kind = findApproachKind(a.kind);
        if (!kind) fail(a.line, who + "unknown kind '" + a.kind + "'");
        const KindSpec& spec = kind->spec();
        const std::vector<std::string> generators = kind->generators();
        if (!generators.empty()) {
            bool known = false;
            for (const std::string& g : generators) known = known || g == a.generator;
            if (!known)
                fail(a.line, who + "unknown " + spec.tag + " generator '" + a.generator +
                                 "' (known: " + listed(generators) + ")");
        }
        for (const ParameterSpec& p : spec.parameters) {
            const double* v = a.parameters.find(p.name);
            if (!v) fail(a.line, who + "missing " + p.name);
            if (!p.inRange(*v))
                fail(a.line, who + p.name + " must be " + p.rangeText() + " (got " + formatValue(*v) + ")");
        }
        for (const ParameterValue& v : a.parameters.all())
            if (!spec.find(v.name)) fail(a.line, who + v.name + " is not a parameter of a " + spec.tag + " approach");
        if (const std::string why = kind->check(a); !why.empty()) fail(a.line, who + why);

        const ParameterSpec* per = kind->ligamentValue();
        std::set<int> given;
        for (const LigamentValue& v : a.ligament_values) {
            if (!per) fail(v.line, who + "a " + spec.tag + " approach takes no per-ligament values");
            const int n = static_cast<int>(study.base.ligaments.size());
            if (v.ligament_index < 0 || v.ligament_index >= n ||
                study.base.ligaments[v.ligament_index].name != v.ligament) {
                std::vector<std::string> known;
                for (const Ligament& l : study.base.ligaments) known.push_back(l.name);
                fail(v.line, who + "unknown ligament '" + v.ligament + "' (the base model has " + listed(known) + ")");
            }
            if (!given.insert(v.ligament_index).second)
                fail(v.line, who + "ligament '" + v.ligament + "' is given twice");
            if (!per->inRange(v.value))
                fail(v.line, who + per->name + " of '" + v.ligament + "' must be " + per->rangeText() + " (got " +
                                 formatValue(v.value) + ")");
        }
        for (const std::string& variant : kind->variantNames(a)) {
            if (kReservedNames.count(variant))
                fail(a.line,
                     who + "its variant name '" + variant + "' is reserved (it names another variant in the records)");
            if (!variants.insert(variant).second)
                fail(a.line, who + "its variant name '" + variant + "' is already taken by another approach");
        }
    }
}

std::string approachSummary(const ApproachDescription& a) {
    std::vector<std::string> parts;
    if (!a.generator.empty()) parts.push_back(a.kind + " = " + a.generator);
    for (const ParameterValue& v : a.parameters.all()) parts.push_back(v.name + " = " + formatValue(v.value));
    for (const LigamentValue& v : a.ligament_values) parts.push_back(v.ligament + " " + formatValue(v.value));
    return listed(parts);
}

std::string approachKindsMarkdown() {
    std::string md;
    for (const ApproachKind* k : approachKinds()) {
        const KindSpec& spec = k->spec();
        md += "#### `" + spec.tag + "`\n\n" + spec.doc + ".\n\n";
        md += "| attribute | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
        const std::vector<std::string> generators = k->generators();
        if (!generators.empty()) {
            std::string list;
            for (const std::string& g : generators) list += (list.empty() ? "`" : ", `") + g + "`";
            md += "| `" + spec.tag + "` | | *required* | " + list + " | the generator |\n";
        }
        for (const ParameterSpec& p : spec.parameters) md += markdownRow(p, "*required*", false);
        if (const ParameterSpec* per = k->ligamentValue())
            md += "| `<" + per->name + " ligament=\"...\" value=\"...\"/>` | " + per->unit + " | (the `" + spec.tag +
                  "` value) | " + per->rangeText() + " | " + per->doc + " |\n";
        md += "\n";
    }
    return md;
}

}  // namespace ankle
