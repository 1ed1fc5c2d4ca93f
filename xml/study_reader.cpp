#include "xml/study_reader.h"

#include <tinyxml2.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "description/approach_kinds.h"
#include "description/input_error.h"
#include "description/validate.h"
#include "xml/default_model.h"
#include "xml/default_study.h"
#include "xml/model_reader.h"
#include "xml/xml_values.h"

namespace ankle {
namespace {

using tinyxml2::XMLElement;

constexpr int kFormatVersion = 1;
constexpr std::uint64_t kMaxSeed = 1ULL << 53;
constexpr int kMaxRandomApproaches = 100;  // the old form's typo guard, as random's count has

// A relative base-model path is relative to the study file, so that a study and its
// model can be moved together.
std::string resolveAgainst(const std::string& study_name, const std::string& file) {
    const std::filesystem::path p(file);
    if (p.is_absolute()) return file;
    const std::filesystem::path dir = std::filesystem::path(study_name).parent_path();
    return dir.empty() ? file : (dir / p).lexically_normal().string();
}

ModelText loadFromDisk(const std::string& resolved_path) { return {xml::readInputFile(resolved_path), resolved_path}; }

class StudyReader {
public:
    StudyReader(std::string file, const ModelTextLoader& load_base) : file_(std::move(file)), load_base_(load_base) {}

    StudyDescription read(const XMLElement& root) const {
        xml::checkAttributes(file_, root, {"name", "version"});
        xml::checkChildren(file_, root, {"base_model", "perturb", "reference_prestrain", "approaches", "runs"});
        xml::checkFormatVersion(file_, root, kFormatVersion);
        StudyDescription s;
        s.name = xml::optionalString(file_, root, "name", "");
        s.source_file = file_;
        readBaseModel(xml::requiredChild(file_, root, "base_model"), s);
        if (const XMLElement* p = xml::optionalChild(file_, root, "perturb")) readPerturb(*p, s);
        if (const XMLElement* p = xml::optionalChild(file_, root, "reference_prestrain")) readReferencePrestrain(*p, s);
        if (const XMLElement* a = xml::optionalChild(file_, root, "approaches")) readApproaches(*a, s);
        validateApproaches(s);
        readRuns(xml::requiredChild(file_, root, "runs"), s);
        return s;
    }

private:
    void readBaseModel(const XMLElement& e, StudyDescription& s) const {
        xml::checkAttributes(file_, e, {"file"});
        xml::checkChildren(file_, e, {});
        s.base_model_file = xml::requiredString(file_, e, "file");
        const std::string resolved = resolveAgainst(file_, s.base_model_file);
        ModelText text;
        try {
            text = load_base_(resolved);
        } catch (const InputError& err) {
            // The file itself is unusable: say so at the study's line that names it.
            xml::fail(file_, e,
                      "cannot read the base model '" + s.base_model_file + "' (" + resolved + "): " + err.message());
        }
        // Errors inside the base model name its own file and line.
        s.base = readModelString(text.xml, text.name);
        s.base_model_xml = text.xml;
        if (s.base.ligaments.empty())
            xml::fail(file_, e, "the base model '" + s.base_model_file + "' has no ligaments: nothing to prestrain");
    }

    void readPerturb(const XMLElement& e, StudyDescription& s) const {
        xml::checkAttributes(file_, e, {"geometry", "materials", "radii"});
        xml::checkChildren(file_, e, {});
        s.perturb_geometry = xml::optionalBool(file_, e, "geometry", s.perturb_geometry);
        s.perturb_materials = xml::optionalBool(file_, e, "materials", s.perturb_materials);
        s.perturb_radii = xml::optionalBool(file_, e, "radii", s.perturb_radii);
    }

    // Driven by referencePrestrainSpec(): both ends required, each in range, in order.
    void readReferencePrestrain(const XMLElement& e, StudyDescription& s) const {
        const KindSpec& spec = referencePrestrainSpec();
        xml::checkAttributes(file_, e, {"rest_strain_min", "rest_strain_max"});
        xml::checkChildren(file_, e, {});
        double v[2];
        for (int k = 0; k < 2; ++k) {
            const ParameterSpec& p = spec.parameters[k];
            v[k] = xml::requiredDouble(file_, e, p.name.c_str());
            if (!p.inRange(v[k]))
                xml::fail(
                    file_, e,
                    "<reference_prestrain>: " + p.name + " must be " + p.rangeText() + " (got " + num(v[k]) + ")");
        }
        if (v[0] > v[1])
            xml::fail(file_, e,
                      "<reference_prestrain>: rest_strain_min (" + num(v[0]) + ") is above rest_strain_max (" +
                          num(v[1]) + ")");
        s.reference_prestrain.rest_strain = true;
        s.reference_prestrain.min = v[0];
        s.reference_prestrain.max = v[1];
        s.reference_prestrain.line = e.GetLineNum();
    }

    // The short form, <approaches random="N"/>, means the paper's approaches with N random ones.
    void readApproaches(const XMLElement& e, StudyDescription& s) const {
        const std::vector<const XMLElement*> declared = xml::children(e, "approach");
        if (xml::hasAttribute(e, "random")) {
            if (!declared.empty())
                xml::fail(file_, e,
                          "<approaches random=\"N\"> is the old form; declare the random approaches as "
                          "<approach name=\"random\" random=\"eq2\" count=\"N\"/> beside the others");
            xml::checkAttributes(file_, e, {"random"});
            xml::checkChildren(file_, e, {});
            const int n = xml::optionalInt(file_, e, "random", 3);
            if (n < 0 || n > kMaxRandomApproaches)
                xml::fail(file_, e,
                          "the number of random approaches must lie in [0, " + std::to_string(kMaxRandomApproaches) +
                              "] (got " + std::to_string(n) + ")");
            s.approaches = classicApproaches(n, e.GetLineNum());
            return;
        }
        xml::checkAttributes(file_, e, {});
        xml::checkChildren(file_, e, {"approach"});
        if (declared.empty())
            xml::fail(file_, e, "<approaches> declares no <approach> (xml/README.md lists the kinds)");
        s.approaches.clear();
        for (const XMLElement* a : declared) s.approaches.push_back(readApproach(*a, s.base));
    }

    // Driven by the kinds' specs: the kind is the one kind whose tag is an attribute.
    ApproachDescription readApproach(const XMLElement& e, const ModelDescription& base) const {
        ApproachDescription a;
        a.line = e.GetLineNum();
        a.name = xml::requiredString(file_, e, "name");
        const ApproachKind* kind = nullptr;
        std::string tags;
        for (const ApproachKind* k : approachKinds()) {
            const std::string& tag = k->spec().tag;
            tags += (tags.empty() ? "" : ", ") + tag;
            if (!xml::hasAttribute(e, tag.c_str())) continue;
            if (kind)
                xml::fail(file_, e,
                          "approach '" + a.name + "' has two kinds, " + kind->spec().tag + " and " + tag +
                              ": give exactly one");
            kind = k;
        }
        if (!kind) xml::fail(file_, e, "approach '" + a.name + "' has no kind: give one of " + tags);
        const KindSpec& spec = kind->spec();
        a.kind = spec.tag;
        checkApproachAttributes(e, *kind, a.name);
        if (!kind->generators().empty()) a.generator = xml::requiredString(file_, e, spec.tag.c_str());
        for (const ParameterSpec& p : spec.parameters)
            a.parameters.set(p.name, p.required() ? xml::requiredDouble(file_, e, p.name.c_str())
                                                  : xml::optionalDouble(file_, e, p.name.c_str(), p.default_value));
        const ParameterSpec* per = kind->ligamentValue();
        if (!per) {
            xml::checkChildren(file_, e, {});
            return a;
        }
        xml::checkChildren(file_, e, {per->name.c_str()});
        for (const XMLElement* c : xml::children(e, per->name.c_str())) {
            xml::checkAttributes(file_, *c, {"ligament", "value"});
            xml::checkChildren(file_, *c, {});
            LigamentValue v;
            v.line = c->GetLineNum();
            v.ligament = xml::requiredString(file_, *c, "ligament");
            for (size_t i = 0; i < base.ligaments.size(); ++i)
                if (base.ligaments[i].name == v.ligament) v.ligament_index = static_cast<int>(i);
            v.value = xml::requiredDouble(file_, *c, "value");
            a.ligament_values.push_back(v);
        }
        return a;
    }

    // name, the kind's tag and its parameters; another kind's parameter is named as such.
    void checkApproachAttributes(const XMLElement& e, const ApproachKind& kind, const std::string& name) const {
        const KindSpec& spec = kind.spec();
        for (const tinyxml2::XMLAttribute* at = e.FirstAttribute(); at; at = at->Next()) {
            const std::string n = at->Name();
            if (n == "name" || n == spec.tag || spec.find(n)) continue;
            for (const ApproachKind* other : approachKinds())
                if (other->spec().find(n))
                    xml::fail(file_, e,
                              "approach '" + name + "': " + n + " belongs to a " + other->spec().tag +
                                  " approach, not to a " + spec.tag + " one");
            std::string known = "name, " + spec.tag;
            for (const ParameterSpec& p : spec.parameters)
                if (p.name != spec.tag) known += ", " + p.name;
            xml::fail(file_, e,
                      "unknown attribute '" + n + "' on <approach> (known for " + spec.tag + ": " + known + ")");
        }
    }

    void readRuns(const XMLElement& e, StudyDescription& s) const {
        xml::checkAttributes(file_, e, {});
        xml::checkChildren(file_, e, {"run"});
        std::set<std::string> ids;
        long long total = 0;
        for (const XMLElement* r : xml::children(e, "run")) {
            StudyRun run = readRun(*r);
            if (!ids.insert(run.id).second) xml::fail(file_, *r, "duplicate run id '" + run.id + "'");
            total += run.candidates;
            // Candidates are numbered across the runs (for --shard) with an int.
            if (total > INT_MAX)
                xml::fail(file_, *r, "the study has more than " + std::to_string(INT_MAX) + " candidates");
            s.runs.push_back(run);
        }
        if (s.runs.empty()) xml::fail(file_, e, "a study needs at least one <run>");
    }

    StudyRun readRun(const XMLElement& e) const {
        xml::checkAttributes(file_, e, {"id", "geo_mod", "mat_mod", "m", "candidates", "seed"});
        xml::checkChildren(file_, e, {});
        StudyRun r;
        r.id = xml::requiredString(file_, e, "id");
        r.line = e.GetLineNum();
        const std::string who = "run '" + r.id + "': ";
        r.geo_mod_mm = xml::requiredDouble(file_, e, "geo_mod");
        if (r.geo_mod_mm < 0) xml::fail(file_, e, who + "geo_mod [mm] must be >= 0 (got " + num(r.geo_mod_mm) + ")");
        r.mat_mod_pct = xml::requiredDouble(file_, e, "mat_mod");
        // At 100 % a material parameter could reach zero, which no force law accepts.
        if (r.mat_mod_pct < 0 || r.mat_mod_pct >= 100)
            xml::fail(file_, e, who + "mat_mod [%] must lie in [0, 100) (got " + num(r.mat_mod_pct) + ")");
        r.m = xml::requiredDouble(file_, e, "m");
        // Eq. (2)'s factor 1 + m/200 − rand·m/100 must stay positive.
        if (!(r.m > 0) || r.m >= 200) xml::fail(file_, e, who + "m must lie in (0, 200) (got " + num(r.m) + ")");
        r.candidates = xml::requiredInt(file_, e, "candidates");
        if (r.candidates < 1)
            xml::fail(file_, e, who + "candidates must be at least 1 (got " + std::to_string(r.candidates) + ")");
        r.seed = readSeed(e);
        return r;
    }

    // A seed is a non-negative integer up to 2^53, more than xml::requiredInt takes but
    // still exact wherever summary.json is read (a JSON number is often a double).
    std::uint64_t readSeed(const XMLElement& e) const {
        const std::string v = xml::requiredString(file_, e, "seed");
        std::uint64_t seed = 0;
        const bool digits = v.find_first_not_of("0123456789") == std::string::npos;
        const auto r = std::from_chars(v.data(), v.data() + v.size(), seed);
        if (!digits || r.ec == std::errc::invalid_argument || r.ptr != v.data() + v.size())
            xml::fail(file_, e, "attribute 'seed' of <run> is not a non-negative integer: '" + v + "'");
        if (r.ec == std::errc::result_out_of_range || seed > kMaxSeed)
            xml::fail(file_, e, "attribute 'seed' of <run> is out of range (0 to 2^53): '" + v + "'");
        return seed;
    }

    static std::string num(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }

    std::string file_;
    const ModelTextLoader& load_base_;
};

}  // namespace

StudyDescription readStudyString(const std::string& xml, const std::string& name, const ModelTextLoader& load_base) {
    tinyxml2::XMLDocument doc;
    const XMLElement& root = xml::parseDocument(doc, xml, name, "ankle_study");
    StudyDescription s = StudyReader(name, load_base).read(root);
    s.study_xml = xml;
    return s;
}

StudyDescription readStudyString(const std::string& xml, const std::string& name) {
    return readStudyString(xml, name, loadFromDisk);
}

StudyDescription readStudyFile(const std::string& path) { return readStudyString(xml::readInputFile(path), path); }

StudyDescription readDefaultStudy() {
    // The embedded study names planar_ankle.xml, which is embedded too.
    const ModelTextLoader embedded = [](const std::string& resolved) -> ModelText {
        if (resolved != "planar_ankle.xml")
            throw InputError(resolved, 0, "the embedded study can only use the embedded planar_ankle.xml");
        return {defaultModelXml(), defaultModelName()};
    };
    return readStudyString(defaultStudyXml(), defaultStudyName(), embedded);
}

}  // namespace ankle
