// `ankle solve`: the rest location and angular response of one model.
#include <cstdio>
#include <iostream>
#include <optional>

#include "app/commands.h"
#include "app/common/output_files.h"
#include "app/model_source.h"
#include "app/response_table.h"
#include "app/solve_figure.h"
#include "app/tree_response.h"
#include "description/joint_types.h"
#include "description/validate.h"
#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/multibody_statics.h"
#include "model/pose_angles.h"
#include "model/rest_strain.h"
#include "model/tree_rest_strain.h"
#include "xml/model_writer.h"

namespace ankle {
namespace {

// The table shows at most 11 of the load steps; every failed one is listed here, runs of
// neighbouring steps that failed alike on one line.
void printFailures(const SweepResult& sweep) {
    const auto why = [](const Equilibrium& e) {
        std::string s = std::string(reasonName(e.reason)) + ", last path tried: " + pathName(e.path);
        if (!e.detail.empty()) s += " (" + e.detail + ")";
        return s;
    };
    int failed = 0;
    for (const SweepPoint& p : sweep.points) failed += !p.equilibrium.solved;
    if (!sweep.rest.solved) std::printf("the rest location did not solve: %s\n", why(sweep.rest).c_str());
    if (failed == 0) return;
    std::printf("%d of %zu load steps did not solve:\n", failed, sweep.points.size());
    const std::size_t n = sweep.points.size();
    for (std::size_t i = 0; i < n;) {
        if (sweep.points[i].equilibrium.solved) {
            ++i;
            continue;
        }
        const std::string reason = why(sweep.points[i].equilibrium);
        std::size_t j = i + 1;
        while (j < n && !sweep.points[j].equilibrium.solved && why(sweep.points[j].equilibrium) == reason) ++j;
        if (j - i == 1) std::printf("  M = %.3f N*m: %s\n", sweep.points[i].moment_Nm, reason.c_str());
        else
            std::printf("  M = %.3f to %.3f N*m (%zu steps): %s\n", sweep.points[i].moment_Nm,
                        sweep.points[j - 1].moment_Nm, j - i, reason.c_str());
        i = j;
    }
}

// The neutral zone: the range of every coordinate over the no-load equilibria (a
// two-body NeutralZone or a tree's TreeZone).
template <class Zone>
void printZone(const Zone& zone) {
    if (!zone.bounded) {
        std::printf("neutral zone: unbounded (nothing holds the segment at zero load)\n");
        return;
    }
    if (!zone.exists) {
        std::printf("neutral zone: none (the rest is unique)\n");
        return;
    }
    // A tree's zone may be a subtree's alone (tree_zone.h): its coordinates are those that vary.
    std::printf(
        "neutral zone (no ligament taut, no contact touching on the bodies whose coordinates vary; the rest is "
        "its pose nearest the reference pose):\n");
    for (const ZoneRange& r : zone.ranges)
        std::printf("  %-22s %12.4f to %12.4f  (width %.4f)\n", r.name.c_str(), r.lo, r.hi, r.hi - r.lo);
}

void printSummary(const ModelDescription& model, const SweepResult& sweep) {
    const Equilibrium& rest = sweep.rest;
    const JointAngles a = jointAngles(rest.pose);
    std::printf("model: %s (%s)\n", model.name.c_str(), model.source_file.c_str());
    std::printf("rest location: theta = %.4f deg, x = %.4f mm, y = %.4f mm  (residual %.2e, %s, %s)\n", a.flexion_deg,
                rest.pose.p_mm.x(), rest.pose.p_mm.y(), rest.residual, pathName(rest.path),
                rest.solved ? "solved" : reasonName(rest.reason));
    if (sweep.rest.solved) printZone(sweep.zone);
    // A free joint also shows the coupled motions (from the rest location, but z).
    const bool spatial = !jointTypeSpec(model.joints.front().type).extra_reported.empty();
    std::printf("%10s %12s %10s %10s %10s %10s", "M [N*m]", "dtheta [deg]", "x [mm]", "y [mm]", "residual", "solver");
    if (spatial) std::printf(" %10s %10s %10s", "dinv [deg]", "dint [deg]", "z [mm]");
    std::printf("\n");
    const int n = static_cast<int>(sweep.points.size());
    const int rows = std::min(n, 11);
    for (int k = 0; k < rows; ++k) {
        const SweepPoint& p = sweep.points[rows == 1 ? 0 : k * (n - 1) / (rows - 1)];
        const Equilibrium& e = p.equilibrium;
        if (!e.solved) {
            std::printf("%10.3f %12s %10s %10s %10.2e %10s (%s)\n", p.moment_Nm, "-", "-", "-", e.residual, "failed",
                        reasonName(e.reason));
            continue;
        }
        const JointAngles b = jointAngles(e.pose);
        std::printf("%10.3f %12.4f %10.4f %10.4f %10.2e %10s", p.moment_Nm, b.flexion_deg - a.flexion_deg,
                    e.pose.p_mm.x(), e.pose.p_mm.y(), e.residual, pathName(e.path));
        if (spatial)
            std::printf(" %10.4f %10.4f %10.4f", b.inversion_deg - a.inversion_deg,
                        b.internal_rotation_deg - a.internal_rotation_deg, e.pose.p_mm.z());
        std::printf("\n");
    }
    printFailures(sweep);
}

// The model as solved: every slack as an explicit slack_length.
ModelDescription solvedModel(const ModelDescription& model, const std::vector<double>& slack_mm) {
    ModelDescription out = model;
    for (size_t i = 0; i < out.ligaments.size(); ++i) {
        out.ligaments[i].slack_kind = SlackKind::Length;
        out.ligaments[i].slack_value = slack_mm[i];
    }
    return out;
}

// response.csv, response.json, the model's picture and the model as solved (when asked);
// 3 when some point did not solve.
int writeOutputs(const std::string& out_dir, const std::string& csv, const std::string& json,
                 const std::string& write_model, const ModelDescription& solved, bool complete,
                 const std::optional<ModelImage>& image) {
    makeDirectories(out_dir);
    writeFileAtomically(out_dir + "/response.csv", csv);
    writeFileAtomically(out_dir + "/response.json", json);
    if (image) {
        writeFileAtomically(out_dir + "/" + image->file, image->bytes);
        std::printf("wrote %s/%s\n", out_dir.c_str(), image->file.c_str());
    }
    if (!write_model.empty()) {
        writeFileAtomically(write_model, writeModelString(solved));
        std::printf("wrote %s (every slack as an explicit slack_length)\n", write_model.c_str());
    }
    std::printf("wrote %s/response.csv and %s/response.json\n", out_dir.c_str(), out_dir.c_str());
    if (!complete) {
        std::fprintf(stderr, "warning: some points did not solve; see the 'reason' column\n");
        return 3;
    }
    return 0;
}

// A rest-strain solve's outcome: on stdout where it solved, else its cause on stderr.
bool reportRestStrains(const ModelDescription& model, bool solved, const std::string& detail, int iterations,
                       double residual) {
    if (!solved) {
        std::fprintf(stderr, "%s: %s\n", model.source_file.c_str(), detail.c_str());
        return false;
    }
    std::printf("rest strains held at the rest: slack lengths solved in %d Newton steps (residual %.2e)\n", iterations,
                residual);
    return true;
}

// Any other tree of bodies, by the general statics.
int runTreeSolve(const ModelDescription& model, const std::string& out_dir, const std::string& write_model,
                 bool figure) {
    MultibodySystem system(model);
    Eigen::VectorXd start = system.start();
    if (hasRestStrains(model)) {
        // As on the two-body path: the rest-strain slack lengths first, solved with their
        // rest, which the sweep starts from.
        const TreeRestStrainSolution rs = solveTreeRestStrains(system);
        if (!reportRestStrains(model, rs.solved, rs.detail, rs.iterations, rs.residual)) return 3;
        start = rs.q;
    }
    const TreeSweep sweep = solveTreeSweep(system, model.load, model.solver, start);
    printTreeSummary(system, sweep);
    if (sweep.rest.solved) printZone(sweep.zone);
    const ResponseTable table = treeResponseTable(system, sweep);
    const std::optional<ModelImage> image = figure ? std::optional(drawTreeModel(system, sweep)) : std::nullopt;
    std::vector<double> slack;
    for (int i = 0; i < system.forces().ligamentCount(); ++i) slack.push_back(system.forces().elements()[i].slack_mm);
    return writeOutputs(out_dir, responseCsv(table), treeResponseJson(table, system), write_model,
                        solvedModel(model, slack), sweep.complete(), image);
}

int runSolve(const std::string& model_path, const std::string& out_dir, const std::string& write_model, bool figure) {
    checkOutOption(out_dir);
    refuseReplacingInput({out_dir + "/response.csv", out_dir + "/response.json", out_dir + "/model.png"}, model_path,
                         "input model", "--out");
    refuseReplacingInput({write_model}, model_path, "input model", "--write-model");
    const ModelDescription model = loadModel(model_path);  // throws InputError before any output
    if (!fitsTwoBodyPath(model)) return runTreeSolve(model, out_dir, write_model, figure);
    AnkleSystem system(model);
    if (hasRestStrains(model)) {
        // The rest-strain slack lengths first, solved jointly with their rest.
        const RestStrainSolution rs = solveRestStrains(system, model);
        if (!reportRestStrains(model, rs.solved, rs.detail, rs.iterations, rs.residual)) return 3;
    }
    const SweepResult sweep = solveSweep(system, model.load, model.solver);
    printSummary(model, sweep);
    const ResponseTable table = responseTable(system, sweep);
    const std::vector<PlausibilityWarning> warnings = plausibilityWarnings(system, sweep);
    for (const PlausibilityWarning& w : warnings)
        std::fprintf(stderr, "%s: warning: %s\n", model.source_file.c_str(), w.message.c_str());
    const std::optional<ModelImage> image = figure ? std::optional(drawTwoBodyModel(model, sweep)) : std::nullopt;
    std::vector<double> slack;
    for (int i = 0; i < system.forces().ligamentCount(); ++i) slack.push_back(system.forces().ligament(i).slack_mm);
    return writeOutputs(out_dir, responseCsv(table), responseJson(table, model, warnings), write_model,
                        solvedModel(model, slack), sweep.complete(), image);
}

}  // namespace

void addSolveCommand(CLI::App& app, CommandResult& result) {
    auto* cmd = app.add_subcommand("solve", "Solve the rest location and the flexion-moment sweep of a model");
    auto model = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>("results");
    cmd->add_option("MODEL", *model, "Model description (XML); the embedded planar ankle if omitted");
    cmd->add_option("--out", *out, "Output directory for response.csv and response.json")->capture_default_str();
    auto write_model = std::make_shared<std::string>();
    cmd->add_option("--write-model", *write_model,
                    "Write the model as solved, every slack as an explicit slack_length, to this file");
    auto figure = std::make_shared<bool>(false);
    cmd->add_flag("--figure", *figure,
                  "Also write model.png: the model in three orthographic views at the rest and at both ends of the "
                  "sweep (gnuplot)");
    cmd->callback([model, out, write_model, figure, &result] {
        result.exit_code = runSolve(*model, *out, *write_model, *figure);
    });
}

}  // namespace ankle
