#include "app/response_table.h"

#include <limits>

#include "app/common/json_writer.h"
#include "description/joint_types.h"
#include "model/pose_angles.h"

namespace ankle {
// An element's columns: a ligament's length, strain and force; a contact's penetration and force.
void appendElementColumns(std::vector<std::string>& columns, const std::string& name, ElementKind kind) {
    if (kind == ElementKind::Ligament) {
        columns.push_back(name + "_length_mm");
        columns.push_back(name + "_strain");
        columns.push_back(name + "_force_N");
    } else {
        columns.push_back(name + "_penetration_mm");
        columns.push_back(name + "_force_N");
    }
}

void appendElementCells(std::vector<Cell>& row, const ElementReport& rep, ElementKind kind, bool solved) {
    const auto num = [solved](double v) { return Cell::of(solved ? v : std::numeric_limits<double>::quiet_NaN()); };
    if (kind == ElementKind::Ligament) {
        row.push_back(num(rep.length_mm));
        row.push_back(num(rep.strain));
        row.push_back(num(rep.force_N));
    } else {
        row.push_back(num(rep.penetration_mm));
        row.push_back(num(rep.force_N));
    }
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A joint type's reported coordinate beyond theta, x and y (description/joint_types.h).
double reported(const std::string& name, const JointAngles& a, const Pose& pose) {
    if (name == "inversion_deg") return a.inversion_deg;
    if (name == "internal_rotation_deg") return a.internal_rotation_deg;
    if (name == "z_mm") return pose.p_mm.z();
    return kNaN;
}

std::vector<std::string> columnsFor(const AnkleSystem& system) {
    std::vector<std::string> c = {"moment_Nm", "theta_deg", "x_mm", "y_mm", "dtheta_deg", "residual", "solver"};
    const JointTypeSpec& joint = jointTypeSpec(system.jointType());
    for (const std::string& extra : joint.extra_reported) c.push_back(extra);
    // A planar joint's residual components are its three mobilities: the residual says enough.
    if (!joint.planar)
        for (const char* extra : {"residual_Mx_Nmm", "residual_My_Nmm", "residual_Mz_Nmm", "residual_Fx_N",
                                  "residual_Fy_N", "residual_Fz_N"})
            c.push_back(extra);
    for (const char* extra : {"iterations", "min_eigenvalue", "subdivisions", "reason", "last_path"})
        c.push_back(extra);
    for (const CentralElement& e : system.forces().elements()) {
        appendElementColumns(c, e.name, e.kind);
    }
    return c;
}

std::vector<Cell> rowFor(AnkleSystem& system, double moment_Nm, const Equilibrium& e, int subdivisions,
                         double rest_theta_deg) {
    const bool ok = e.solved;
    const auto num = [ok](double v) { return Cell::of(ok ? v : kNaN); };
    const JointAngles a = jointAngles(e.pose);
    std::vector<Cell> r = {Cell::of(moment_Nm),
                           num(a.flexion_deg),
                           num(e.pose.p_mm.x()),
                           num(e.pose.p_mm.y()),
                           num(a.flexion_deg - rest_theta_deg),
                           Cell::of(e.residual),
                           Cell::of(ok ? pathName(e.path) : "failed")};
    const JointTypeSpec& joint = jointTypeSpec(system.jointType());
    for (const std::string& extra : joint.extra_reported) r.push_back(num(reported(extra, a, e.pose)));
    if (!joint.planar)
        for (int i = 0; i < 6; ++i) r.push_back(Cell::of(i < e.Q.size() ? e.Q[i] : kNaN));
    r.push_back(Cell::of(static_cast<double>(e.iterations)));
    r.push_back(Cell::of(e.min_eigenvalue));
    r.push_back(Cell::of(static_cast<double>(subdivisions)));
    r.push_back(Cell::of(ok ? std::string() : std::string(reasonName(e.reason))));
    r.push_back(Cell::of(ok ? std::string() : std::string(pathName(e.path))));  // the last path that tried it
    system.setPose(e.pose);
    const std::vector<ElementReport> reports = system.reports();
    const auto& elements = system.forces().elements();
    for (size_t i = 0; i < elements.size(); ++i) appendElementCells(r, reports[i], elements[i].kind, ok);
    return r;
}

void writeCsvRow(std::string& out, const std::vector<Cell>& row) {
    for (size_t i = 0; i < row.size(); ++i) {
        if (i) out += ',';
        out += row[i].is_text ? csvField(row[i].text) : formatNumber(row[i].number);
    }
    out += '\n';
}

}  // namespace

void writeJsonRow(JsonWriter& w, const std::vector<std::string>& columns, const std::vector<Cell>& row) {
    w.beginObject();
    for (size_t i = 0; i < row.size(); ++i) {
        w.key(columns[i]);
        if (row[i].is_text) w.value(row[i].text);
        else w.value(row[i].number);
    }
    w.endObject();
}

void writeJsonUnits(JsonWriter& w) {
    w.key("units")
        .beginObject()
        .field("length", "mm")
        .field("force", "N")
        .field("moment", "N*m")
        .field("residual", "N + N*mm")
        .field("angle", "deg")
        .endObject();
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

ResponseTable responseTable(AnkleSystem& system, const SweepResult& sweep) {
    ResponseTable t;
    t.columns = columnsFor(system);
    const double rest_theta = jointAngles(sweep.rest.pose).flexion_deg;
    t.rest = rowFor(system, 0.0, sweep.rest, 0, rest_theta);
    for (const SweepPoint& p : sweep.points)
        t.points.push_back(rowFor(system, p.moment_Nm, p.equilibrium, p.subdivisions, rest_theta));
    t.neutral_zone = sweep.zone.ranges;
    t.neutral_zone_bounded = sweep.zone.bounded;
    return t;
}

std::string responseCsv(const ResponseTable& t) {
    std::string out;
    for (size_t i = 0; i < t.columns.size(); ++i) out += (i ? "," : "") + csvField(t.columns[i]);
    out += '\n';
    for (const auto& row : t.points) writeCsvRow(out, row);
    return out;
}

void writeJsonNeutralZone(JsonWriter& w, const ResponseTable& t) {
    // The no-load equilibria about the rest: both ends equal when the rest is unique.
    w.key("neutral_zone").beginObject();
    for (const ZoneRange& r : t.neutral_zone) {
        w.key(r.name);
        if (t.neutral_zone_bounded) w.beginArray().value(r.lo).value(r.hi).endArray();
        else w.null();  // unbounded: nothing holds the segment at zero load
    }
    w.endObject();
}

std::string responseJson(const ResponseTable& t, const ModelDescription& model,
                         const std::vector<PlausibilityWarning>& warnings) {
    JsonWriter w;
    w.beginObject();
    w.field("model", model.name);
    w.field("source", model.source_file);
    w.field("joint", jointTypeSpec(model.joints.front().type).name);
    w.field("tolerance", model.solver.tolerance);
    writeJsonUnits(w);
    if (!warnings.empty()) {
        w.key("warnings").beginArray();
        for (const PlausibilityWarning& p : warnings) {
            w.beginObject().field("check", p.check).field("subject", p.subject).field("value", p.value);
            w.field("limit", p.limit);
            w.key("moment_Nm");  // where the value is; null: at the rest
            if (p.at_rest) w.null();
            else w.value(p.moment_Nm);
            w.field("points", p.points).field("of", p.of).field("message", p.message).endObject();
        }
        w.endArray();
    }
    w.key("rest");
    writeJsonRow(w, t.columns, t.rest);
    writeJsonNeutralZone(w, t);
    w.key("points").beginArray();
    for (const auto& row : t.points) writeJsonRow(w, t.columns, row);
    w.endArray();
    w.endObject();
    return w.str() + "\n";
}

}  // namespace ankle
