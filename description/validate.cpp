#include "description/validate.h"

#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "description/input_error.h"
#include "description/joint_types.h"
#include "description/ligament_laws.h"
#include "description/slack_length.h"

namespace ankle {
namespace {

struct Checker {
    const ModelDescription& model;

    [[noreturn]] void fail(int line, const std::string& what) const { throw InputError(model.source_file, line, what); }
    void finite(double v, int line, const std::string& what) const {
        if (!std::isfinite(v)) fail(line, what + " must be a finite number");
    }
    void positive(double v, int line, const std::string& what) const {
        finite(v, line, what);
        if (!(v > 0)) fail(line, what + " must be > 0 (got " + formatValue(v) + ")");
    }
    // A value against its spec: "ligament 'ATT' A [N] must be > 0 (got 0)".
    void inRange(const ParameterSpec& spec, double v, int line, const std::string& who) const {
        const std::string what = who + " " + spec.nameWithUnit();
        finite(v, line, what);
        if (!spec.inRange(v)) fail(line, what + " must be " + spec.rangeText() + " (got " + formatValue(v) + ")");
    }
    // The law is known, every parameter is one of its own and in range, none is missing.
    void lawParameters(const Ligament& l, const std::string& who) const {
        const KindSpec* law = findLigamentLaw(l.law);
        if (!law) {
            std::string known;
            for (const KindSpec& k : ligamentLawSpecs()) known += (known.empty() ? "'" : ", '") + k.tag + "'";
            fail(l.line, who + " has unknown law '" + l.law + "' (known: " + known + ")");
        }
        std::set<std::string> seen;
        for (const ParameterValue& v : l.parameters.all()) {
            if (!seen.insert(v.name).second) fail(l.line, who + " gives " + v.name + " twice");
            const ParameterSpec* spec = law->find(v.name);
            if (!spec) {
                std::string owner;
                for (const KindSpec& k : ligamentLawSpecs())
                    if (k.find(v.name)) owner = k.tag;
                fail(l.line, who + ": " + v.name + " is a parameter of law '" + (owner.empty() ? "?" : owner) +
                                 "', not of '" + l.law + "' (" + l.law + " takes " + parameterNames(*law) + ")");
            }
            inRange(*spec, v.value, l.line, who);
        }
        for (const ParameterSpec& p : law->parameters)
            if (p.required() && !l.parameters.has(p.name))
                fail(l.line, who + " (law '" + l.law + "') needs " + p.nameWithUnit());
    }
    static std::string parameterNames(const KindSpec& k) {
        std::string s;
        for (const ParameterSpec& p : k.parameters) s += (s.empty() ? "" : ", ") + p.name;
        return s;
    }
    void finitePoint(const Eigen::Vector3d& p, int line, const std::string& what) const {
        if (!p.allFinite()) fail(line, what + " must have finite coordinates");
    }
    const Body& body(const std::string& name, int line, const std::string& who) const {
        for (const Body& b : model.bodies)
            if (b.name == name) return b;
        fail(line, who + " refers to unknown body '" + name + "'");
    }
    void material(const Sphere& s, const std::string& who) const {
        positive(s.radius_mm, s.line, who + " radius [mm]");
        modulus(s.E_MPa, s.nu, s.line, who);
    }
    void modulus(double E, double nu, int line, const std::string& who) const {
        positive(E, line, who + " E [MPa]");
        finite(nu, line, who + " nu");
        if (!(nu > -1 && nu < 0.5)) fail(line, who + " nu must lie in (-1, 0.5) (got " + formatValue(nu) + ")");
    }
    // One joint per moving body, none of the fixed one, each parent known, no cycle, and
    // no joint that needs a plane beside one that needs 3D.
    void jointTree() const {
        std::map<std::string, const Joint*> of_child;
        std::set<std::string> joint_names;
        const Joint* planar = nullptr;
        const Joint* spatial = nullptr;
        for (const Joint& j : model.joints) {
            const Body& parent = body(j.parent, j.line, "joint parent");
            const Body& child = body(j.child, j.line, "joint child");
            if (parent.name == child.name) fail(j.line, "joint '" + j.label() + "' has its child as its parent");
            if (child.fixed)
                fail(j.line, "joint child '" + j.child + "' is the fixed body (the fixed body has no joint)");
            if (!of_child.emplace(j.child, &j).second)
                fail(j.line, "body '" + j.child + "' has two joints (lines " + std::to_string(of_child[j.child]->line) +
                                 " and " + std::to_string(j.line) + ")");
            if (!joint_names.insert(j.label()).second) fail(j.line, "duplicate joint name '" + j.label() + "'");
            if (j.label().find('.') != std::string::npos)
                fail(j.line, "joint name '" + j.label() + "' must not contain '.'");
            finitePoint(j.centre_mm, j.line, "joint '" + j.label() + "' centre");
            const JointTypeSpec& spec = jointTypeSpec(j.type);
            if (spec.planar && !planar) planar = &j;
            if (spec.spatial && !spatial) spatial = &j;
        }
        for (const Body& b : model.bodies)
            if (!b.fixed && !of_child.count(b.name))
                fail(b.line, "moving body '" + b.name + "' has no joint (a <joint child=\"" + b.name + "\">)");
        for (const Joint& j : model.joints) {
            // Up the parents: the fixed body within as many steps as there are joints.
            std::string at = j.child;
            for (std::size_t step = 0; step <= model.joints.size(); ++step) {
                const auto it = of_child.find(at);
                if (it == of_child.end()) break;  // the fixed body
                at = it->second->parent;
                if (step == model.joints.size())
                    fail(j.line, "joint '" + j.label() + "' is part of a cycle (the joints must form a tree)");
            }
        }
        if (planar && spatial)
            fail(planar->line, "a " + jointTypeSpec(planar->type).name + " joint ('" + planar->label() +
                                   "') is planar, but joint '" + spatial->label() + "' (" +
                                   jointTypeSpec(spatial->type).name + ") needs 3D");
        bool moves = false;
        for (const Joint& j : model.joints) moves = moves || !jointTypeSpec(j.type).coordinates.empty();
        if (!moves && !model.joints.empty())
            fail(model.joints.front().line, "no joint has a coordinate: nothing moves");
    }
};

// A character of a message: itself, but a control character as \xHH.
std::string shown(unsigned char ch) {
    if ((ch >= 0x20 && ch < 0x7f) || ch >= 0x80) return std::string(1, static_cast<char>(ch));
    static const char* hex = "0123456789ABCDEF";
    return std::string("\\x") + hex[ch >> 4] + hex[ch & 15];
}

std::string shown(const std::string& name) {
    std::string out;
    for (unsigned char ch : name) out += shown(ch);
    return out;
}

bool nameCharacter(unsigned char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           (ch != 0 && std::strchr(kNamePunctuation, ch) != nullptr);
}

// The names of a model's elements: one namespace across bodies, joints, ligaments and
// contacts, so that a column, a record field or a Python key names one element.
class NameSpace {
public:
    explicit NameSpace(const Checker& c) : c_(c) {}
    // `kind` as in messages: "body", "ligament", "contact", "joint".
    void add(const std::string& kind, const std::string& name, int line) {
        if (name.empty()) c_.fail(line, kind + " name must not be empty");
        const std::string fault = nameFault(name);
        if (!fault.empty()) c_.fail(line, kind + " name '" + shown(name) + "' " + fault);
        const auto [it, added] = taken_.emplace(name, Taken{kind, line});
        if (added) return;
        if (it->second.kind == kind) c_.fail(line, "duplicate " + kind + " name '" + name + "'");
        c_.fail(line, kind + " name '" + name + "' is also the name of a " + it->second.kind + " (line " +
                          std::to_string(it->second.line) + "); a model's names are one namespace");
    }

private:
    struct Taken {
        std::string kind;
        int line;
    };
    const Checker& c_;
    std::map<std::string, Taken> taken_;
};

// The bodies: at least two, exactly one fixed, each name in the namespace.
void checkBodies(const Checker& c, NameSpace& names) {
    const ModelDescription& model = c.model;
    const int first_joint_line = model.joints.empty() ? 0 : model.joints.front().line;
    if (model.bodies.size() < 2)
        c.fail(model.bodies.empty() ? first_joint_line : model.bodies.front().line,
               "a model needs at least two bodies (got " + std::to_string(model.bodies.size()) + ")");
    int fixed = 0;
    for (const Body& b : model.bodies) {
        names.add("body", b.name, b.line);
        fixed += b.fixed;
    }
    if (fixed != 1)
        c.fail(model.bodies.front().line, "exactly one body must be fixed (got " + std::to_string(fixed) + ")");
}

void checkLigament(const Checker& c, NameSpace& names, const Ligament& l) {
    const ModelDescription& model = c.model;
    const std::string who = "ligament '" + l.name + "'";
    names.add("ligament", l.name, l.line);
    const Body& bo = c.body(l.origin.body, l.origin.line, who + " origin");
    const Body& bi = c.body(l.insertion.body, l.insertion.line, who + " insertion");
    if (bo.name == bi.name) c.fail(l.line, who + " must connect the two bodies (both ends on '" + bo.name + "')");
    c.finitePoint(l.origin.point_mm, l.origin.line, who + " origin");
    c.finitePoint(l.insertion.point_mm, l.insertion.line, who + " insertion");
    for (const Attachment& v : l.via) {
        c.body(v.body, v.line, who + " via point");
        c.finitePoint(v.point_mm, v.line, who + " via point");
    }
    c.lawParameters(l, who);
    if (!(referenceLength(model, l) > 1e-9)) c.fail(l.line, who + " has zero length at the reference pose");
    c.inRange(slackParameter(l.slack_kind), l.slack_value, l.line, who);
}

void checkSpherePlane(const Checker& c, const ContactPair& p, const std::string& who) {
    const Body& b1 = c.body(p.second.body, p.second.line, who + " sphere");
    const Body& b2 = c.body(p.plane.body, p.plane.line, who + " plane");
    if (b1.name == b2.name)
        c.fail(p.line, who + " must connect two bodies (sphere and plane both on '" + b1.name + "')");
    c.finitePoint(p.second.centre_mm, p.second.line, who + " sphere centre");
    c.finitePoint(p.plane.point_mm, p.plane.line, who + " plane point");
    c.finitePoint(p.plane.normal, p.plane.line, who + " plane normal");
    if (!(p.plane.normal.norm() > 0)) c.fail(p.plane.line, who + " plane normal must not be zero");
    c.material(p.second, who + " sphere");
    c.modulus(p.plane.E_MPa, p.plane.nu, p.plane.line, who + " plane");
}

void checkSpherePair(const Checker& c, const ContactPair& p, const std::string& who) {
    if (p.first.concave && p.second.concave) c.fail(p.line, who + " cannot have two concave spheres");
    const Body& b1 = c.body(p.first.body, p.first.line, who + " sphere");
    const Body& b2 = c.body(p.second.body, p.second.line, who + " sphere");
    if (b1.name == b2.name) c.fail(p.line, who + " must connect the two bodies (both spheres on '" + b1.name + "')");
    c.finitePoint(p.first.centre_mm, p.first.line, who + " sphere centre");
    c.finitePoint(p.second.centre_mm, p.second.line, who + " sphere centre");
    c.material(p.first, who + " sphere");
    c.material(p.second, who + " sphere");
    if (p.ballInSocket() && !(p.second.radius_mm < p.first.radius_mm))
        c.fail(p.second.line, who + ": the convex radius (" + formatValue(p.second.radius_mm) +
                                  " mm) must be smaller than the concave radius (" + formatValue(p.first.radius_mm) +
                                  " mm)");
}

// The sweep's range, steps and axis, and the axis a planar model takes.
void checkSweep(const Checker& c) {
    const ModelDescription& model = c.model;
    const Load& ld = model.load;
    c.finite(ld.moment_min_Nm, ld.line, "load moment_min [N·m]");
    c.finite(ld.moment_max_Nm, ld.line, "load moment_max [N·m]");
    if (ld.moment_min_Nm > ld.moment_max_Nm) c.fail(ld.line, "load moment_min must not exceed moment_max");
    c.finite(ld.force_min_N, ld.line, "load force_min [N]");
    c.finite(ld.force_max_N, ld.line, "load force_max [N]");
    if (ld.force_min_N > ld.force_max_N) c.fail(ld.line, "load force_min must not exceed force_max");
    c.finitePoint(ld.point_mm, ld.line, "load point");
    if (ld.steps < 2) c.fail(ld.line, "load steps must be at least 2 (got " + std::to_string(ld.steps) + ")");
    if (ld.steps > kMaxLoadSteps)
        c.fail(ld.line, "load steps must be at most " + std::to_string(kMaxLoadSteps) + " (got " +
                            std::to_string(ld.steps) + ")");
    c.finitePoint(ld.sweep_axis, ld.line, "load axis");
    if (!(ld.sweep_axis.norm() > 0)) c.fail(ld.line, "load axis must not be zero");
    c.finitePoint(ld.constant_moment_Nm, ld.line, "load constant moment");
    c.finitePoint(ld.constant_force_N, ld.line, "load constant force");
    if (planarModel(model)) {
        const Eigen::Vector3d a = ld.sweep_axis.normalized();
        if (!ld.force_sweep && (std::abs(a.x()) > 0 || std::abs(a.y()) > 0))
            c.fail(ld.line, "a planar joint takes a load axis along z only");
        if (ld.force_sweep && std::abs(a.z()) > 0)
            c.fail(ld.line, "a planar model takes a force axis in the x–y plane");
    }
}

// The loaded body, the moment axis a tree takes, and the held coordinates.
void checkLoadTargets(const Checker& c) {
    const ModelDescription& model = c.model;
    const Load& ld = model.load;
    if (!ld.body.empty()) {
        const Body& b = c.body(ld.body, ld.line, "load");
        if (b.fixed) c.fail(ld.line, "load on the fixed body '" + b.name + "' (load a moving body)");
    } else if (model.bodies.size() > 2) {
        c.fail(ld.line, "a model with several moving bodies needs the loaded body: <load body=\"...\">");
    }
    if (!fitsTwoBodyPath(model) && !ld.force_sweep) {
        const Eigen::Vector3d a = ld.sweep_axis;
        const int nonzero = (a.x() != 0) + (a.y() != 0) + (a.z() != 0);
        if (nonzero != 1) c.fail(ld.line, "a moment axis must be x, y or z (got a combination of them)");
    }
    std::set<std::pair<int, int>> held;
    for (const Hold& h : ld.holds) {
        const CoordinateRef ref = findCoordinate(model, h.coordinate);
        if (!ref.found())
            c.fail(h.line, "hold of unknown coordinate '" + h.coordinate + "'" +
                               (model.joints.size() > 1 ? " (name it JOINT.COORD)" : ""));
        if (!held.insert({ref.joint, ref.coordinate}).second)
            c.fail(h.line, "coordinate '" + h.coordinate + "' is held twice");
        c.finite(h.value, h.line, "hold value");
    }
}

void checkSolver(const Checker& c) {
    const SolverSettings& s = c.model.solver;
    c.positive(s.tolerance, s.line, "solver tolerance");
    if (s.max_newton_iterations < 1) c.fail(s.line, "solver newton_iterations must be at least 1");
    if (s.max_assembler_iterations < 1) c.fail(s.line, "solver assembler_iterations must be at least 1");
    if (s.max_ipopt_iterations < 1) c.fail(s.line, "solver ipopt_iterations must be at least 1");
    if (s.max_subdivisions < 0) c.fail(s.line, "solver subdivisions must not be negative");
}

}  // namespace

std::string nameFault(const std::string& name) {
    static const std::string rule = "names are ASCII letters, digits, '_', '-', '.' and inner spaces";
    if (name.empty()) return "is empty";
    for (unsigned char ch : name) {
        if (ch >= 0x80) return "holds a character outside ASCII; " + rule;
        if (!nameCharacter(ch)) return "holds the character '" + shown(ch) + "'; " + rule;
    }
    if (name.front() == ' ' || name.back() == ' ') return "begins or ends with a space; " + rule;
    return {};
}

Eigen::Vector3d projected(const ModelDescription& model, const Eigen::Vector3d& point_mm) {
    if (planarModel(model)) return {point_mm.x(), point_mm.y(), 0.0};
    return point_mm;
}

double referenceLength(const ModelDescription& model, const Ligament& ligament) {
    double length = 0;
    Eigen::Vector3d from = projected(model, ligament.origin.point_mm);
    for (const Attachment& v : ligament.via) {
        const Eigen::Vector3d to = projected(model, v.point_mm);
        length += (to - from).norm();
        from = to;
    }
    return length + (projected(model, ligament.insertion.point_mm) - from).norm();
}

double slackLength(const ModelDescription& model, const Ligament& ligament) {
    switch (ligament.slack_kind) {
        case SlackKind::Length: return ligament.slack_value;
        case SlackKind::ReferenceStrain: return referenceLength(model, ligament) / (1 + ligament.slack_value);
        // A start for the joint solve of model/rest_strain.h, exact when the rest is the reference pose.
        case SlackKind::RestStrain: return referenceLength(model, ligament) / (1 + ligament.slack_value);
        case SlackKind::Factor: break;
    }
    return ligament.slack_value * referenceLength(model, ligament);
}

void validateModel(const ModelDescription& model) {
    const Checker c{model};
    NameSpace names(c);
    checkBodies(c, names);
    c.jointTree();
    // A joint named by default after its child shares the child's name; one named otherwise joins the namespace.
    for (const Joint& j : model.joints)
        if (j.label() != j.child) names.add("joint", j.label(), j.line);
    for (const Ligament& l : model.ligaments) checkLigament(c, names, l);
    for (const ContactPair& p : model.contacts) {
        const std::string who = "contact '" + p.name + "'";
        names.add("contact", p.name, p.line);
        if (p.geometry == ContactGeometry::SpherePlane) checkSpherePlane(c, p, who);
        else checkSpherePair(c, p, who);
    }
    checkSweep(c);
    checkLoadTargets(c);
    checkSolver(c);
}

bool fitsTwoBodyPath(const ModelDescription& model) {
    if (model.bodies.size() != 2 || model.joints.size() != 1) return false;
    const Joint& j = model.joints.front();
    if (j.type != JointType::Planar && j.type != JointType::Free) return false;
    if (!j.centre_mm.isZero(0.0)) return false;
    for (const Ligament& l : model.ligaments)
        if (!l.via.empty()) return false;
    for (const ContactPair& p : model.contacts)
        if (p.geometry != ContactGeometry::SpherePair) return false;
    return !model.load.force_sweep && model.load.holds.empty();
}

}  // namespace ankle
