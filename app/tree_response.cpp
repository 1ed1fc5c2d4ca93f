#include "app/tree_response.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "app/common/json_writer.h"
#include "description/joint_types.h"

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> columnsFor(const MultibodySystem& system) {
    std::vector<std::string> c = {system.sweepColumn(), system.responseColumn()};
    for (const std::string& name : system.coordinateColumns()) c.push_back(name);
    for (const char* extra : {"residual", "solver", "iterations", "min_eigenvalue", "subdivisions", "reason"})
        c.push_back(extra);
    for (const MultibodyElement& e : system.forces().elements()) {
        appendElementColumns(c, e.name, e.kind);
    }
    return c;
}

std::vector<Cell> rowFor(const MultibodySystem& system, double sweep, const TreeEquilibrium& e, int subdivisions,
                         double rest_response) {
    const bool ok = e.solved;
    const auto num = [ok](double v) { return Cell::of(ok ? v : kNaN); };
    Configuration c;
    system.configure(e.q, c);
    std::vector<Cell> r = {Cell::of(sweep), num(system.response(c) - rest_response)};
    for (int i = 0; i < system.kinematics().coordinateCount(); ++i) r.push_back(num(system.coordinateValue(e.q, i)));
    r.push_back(Cell::of(e.residual));
    r.push_back(Cell::of(!ok ? "failed" : e.minimised ? "energy" : "newton"));
    r.push_back(Cell::of(static_cast<double>(e.iterations)));
    r.push_back(Cell::of(e.min_eigenvalue));
    r.push_back(Cell::of(static_cast<double>(subdivisions)));
    r.push_back(Cell::of(ok ? std::string() : std::string(reasonName(e.reason))));
    for (const MultibodyElement& el : system.forces().elements())
        appendElementCells(r, system.forces().report(el, c), el.kind, ok);
    return r;
}

}  // namespace

ResponseTable treeResponseTable(const MultibodySystem& system, const TreeSweep& sweep) {
    ResponseTable t;
    t.columns = columnsFor(system);
    Configuration rest;
    system.configure(sweep.rest.q, rest);
    const double rest_response = system.response(rest);
    t.rest = rowFor(system, 0.0, sweep.rest, 0, rest_response);
    for (const TreeSweepPoint& p : sweep.points)
        t.points.push_back(rowFor(system, p.sweep, p.equilibrium, p.subdivisions, rest_response));
    if (sweep.rest.solved) {
        t.neutral_zone = sweep.zone.ranges;
        t.neutral_zone_bounded = sweep.zone.bounded;
    }
    return t;
}

std::string treeResponseJson(const ResponseTable& t, const MultibodySystem& system) {
    const ModelDescription& model = system.description();
    JsonWriter w;
    w.beginObject();
    w.field("model", model.name);
    w.field("source", model.source_file);
    w.key("joints").beginArray();
    for (const Joint& j : model.joints)
        w.beginObject()
            .field("name", j.label())
            .field("type", jointTypeSpec(j.type).name)
            .field("parent", j.parent)
            .field("child", j.child)
            .endObject();
    w.endArray();
    w.field("tolerance", model.solver.tolerance);
    writeJsonUnits(w);
    w.key("rest");
    writeJsonRow(w, t.columns, t.rest);
    writeJsonNeutralZone(w, t);
    w.key("points").beginArray();
    for (const auto& row : t.points) writeJsonRow(w, t.columns, row);
    w.endArray();
    w.endObject();
    return w.str() + "\n";
}

void printTreeSummary(const MultibodySystem& system, const TreeSweep& sweep) {
    const ModelDescription& model = system.description();
    std::printf("model: %s (%s): %zu bodies, %zu joints, %d coordinates (%zu free)\n", model.name.c_str(),
                model.source_file.c_str(), model.bodies.size(), model.joints.size(),
                system.kinematics().coordinateCount(), system.freeCoordinates().size());
    const std::vector<std::string> names = system.coordinateColumns();
    std::printf("rest location (residual %.2e, %s):", sweep.rest.residual,
                sweep.rest.solved ? "solved" : reasonName(sweep.rest.reason));
    for (std::size_t i = 0; i < names.size(); ++i)
        std::printf(" %s = %.4f", names[i].c_str(), system.coordinateValue(sweep.rest.q, static_cast<int>(i)));
    std::printf("\n");
    Configuration rest;
    system.configure(sweep.rest.q, rest);
    const double rest_response = system.response(rest);
    std::printf("%12s %16s %10s\n", system.sweepColumn().c_str(), system.responseColumn().c_str(), "residual");
    const int n = static_cast<int>(sweep.points.size());
    const int rows = std::min(n, 11);
    int failed = 0;
    for (const TreeSweepPoint& p : sweep.points) failed += !p.equilibrium.solved;
    for (int k = 0; k < rows; ++k) {
        const TreeSweepPoint& p = sweep.points[rows == 1 ? 0 : k * (n - 1) / (rows - 1)];
        if (!p.equilibrium.solved) {
            std::printf("%12.3f %16s %10.2e (%s)\n", p.sweep, "-", p.equilibrium.residual,
                        reasonName(p.equilibrium.reason));
            continue;
        }
        Configuration c;
        system.configure(p.equilibrium.q, c);
        std::printf("%12.3f %16.4f %10.2e\n", p.sweep, system.response(c) - rest_response, p.equilibrium.residual);
    }
    if (failed > 0) std::printf("%d of %d load steps did not solve (see the 'reason' column)\n", failed, n);
}

}  // namespace ankle
