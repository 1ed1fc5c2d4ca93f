// `ankle calibrate`: a model's parameters fitted to measured response curves
// (model/calibration.h, docs/calibration.md), written as the calibrated model, its
// response and the fit's statistics.
#include <cstdio>
#include <stdexcept>

#include "app/calibration_json.h"
#include "app/commands.h"
#include "app/common/json_writer.h"
#include "app/common/output_files.h"
#include "app/curve_csv.h"
#include "app/model_source.h"
#include "app/response_table.h"
#include "app/tree_response.h"
#include "description/input_error.h"
#include "description/validate.h"
#include "model/ankle_system.h"
#include "model/calibration.h"
#include "model/load_sweep.h"
#include "model/multibody_statics.h"
#include "xml/model_writer.h"

namespace ankle {
namespace {

struct CalibrateOptions {
    std::string model_path;
    std::vector<std::string> curve_paths;
    bool free_offset = false;
    std::string fit_list = "slack";
    std::string out_dir = "results";
    int max_iterations = CalibrationSettings{}.max_iterations;
};

void printResult(const CalibrationResult& r, const CalibrationData& data) {
    std::printf("calibration: %s after %d Ipopt iterations (%d start%s, %d sweeps); RMS %.3e %s over %d points\n",
                r.converged ? "converged" : "NOT converged", r.iterations, r.starts_tried,
                r.starts_tried == 1 ? "" : "s", r.sweeps, r.rms, data.unit.c_str(), r.observations);
    std::printf("%-10s %-8s %14s %14s %12s %s\n", "ligament", "param", "start", "fitted", "std. error", "");
    for (const CalibratedParameter& p : r.parameters)
        std::printf("%-10s %-8s %14.6f %14.6f %12.3e %s%s\n", p.ligament.c_str(), p.name.c_str(), p.start, p.value,
                    p.standard_error, p.unit.c_str(), p.identifiable ? "" : "  (not identifiable)");
    std::printf("condition number of J'J: %.4e (parameters relative to their starts: %.4e)\n", r.condition_number,
                r.relative_condition_number);
    std::printf("%s\n", r.identifiability.c_str());
}

// The fitted model's response.csv, as `ankle solve` writes it for the model's statics.
std::string fittedResponseCsv(const ModelDescription& model) {
    if (!fitsTwoBodyPath(model)) {
        const MultibodySystem system(model);
        return responseCsv(treeResponseTable(system, solveTreeSweep(system, model.load, model.solver)));
    }
    AnkleSystem system(model);
    return responseCsv(responseTable(system, solveSweep(system, model.load, model.solver)));
}

std::vector<std::string> calibrationOutputs(const std::string& dir) {
    return {dir + "/calibrated.xml", dir + "/response.csv", dir + "/calibration.json"};
}

// The curves' file names, for the fitted model's name.
std::string curveList(const CalibrationData& data) {
    std::string s;
    for (const MeasuredCurve& c : data.curves) s += (s.empty() ? "" : ", ") + c.name;
    return s;
}

// Every curve, read against the model: refused before anything is fitted or written.
CalibrationData readCurves(const CalibrateOptions& o, const ModelDescription& model) {
    for (size_t i = 0; i < o.curve_paths.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (o.curve_paths[i] == o.curve_paths[j])
                throw CLI::ValidationError("--curve: '" + o.curve_paths[i] + "' is given twice");
    CalibrationData data;
    CurveFileOptions options;
    options.free_offset = o.free_offset;
    for (const std::string& path : o.curve_paths) readCurveFile(path, model, options, data);
    return data;
}

int runCalibrate(const CalibrateOptions& o) {
    checkOutOption(o.out_dir);
    for (const std::string& curve : o.curve_paths)
        refuseReplacingInput(calibrationOutputs(o.out_dir), curve, "input curve", "--out");
    refuseReplacingInput(calibrationOutputs(o.out_dir), o.model_path, "input model", "--out");
    const ModelDescription model = loadModel(o.model_path);  // throws InputError before any output
    std::vector<FitParameter> parameters;
    try {
        parameters = parseFitParameters(model, o.fit_list);
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError(e.what());  // a bad command line: one line, exit 2
    }
    const CalibrationData data = readCurves(o, model);
    int observations = 0;
    for (const CurveObservation& c : data.observations)
        observations += !(measuredFromRest(c.angle) && c.moment_Nm == 0 && !data.curves[c.curve].free_offset);
    int offsets = 0;
    for (const MeasuredCurve& c : data.curves) offsets += c.free_offset ? static_cast<int>(c.angles.size()) : 0;
    const int unknowns = static_cast<int>(parameters.size()) + offsets;
    if (observations < unknowns)
        throw InputError(data.curves.size() == 1 ? data.curves[0].name : curveList(data), 0,
                         "the curve has " + std::to_string(observations) +
                             " points with a non-zero moment, fewer than the " + std::to_string(parameters.size()) +
                             " parameters" + (offsets > 0 ? " and " + std::to_string(offsets) + " offsets" : "") +
                             " fitted");
    CalibrationSettings settings;
    settings.max_iterations = o.max_iterations;
    CalibrationResult r = calibrate(model, data, parameters, settings);
    r.model.name = model.name + " (calibrated to " + curveList(data) + ")";
    printResult(r, data);

    const std::string response = fittedResponseCsv(r.model);
    makeDirectories(o.out_dir);
    const std::vector<std::string> outputs = calibrationOutputs(o.out_dir);
    writeFileAtomically(outputs[0], writeModelString(r.model));
    writeFileAtomically(outputs[1], response);
    writeFileAtomically(outputs[2], calibrationJson(r, model, data, o.fit_list, settings));
    std::printf("wrote %s/calibrated.xml, %s/response.csv and %s/calibration.json\n", o.out_dir.c_str(),
                o.out_dir.c_str(), o.out_dir.c_str());
    if (!r.converged) {
        std::fprintf(stderr, "the fit %s; the best point found is written, marked \"converged\": false\n",
                     r.explanation.c_str());
        return 3;
    }
    return 0;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, CommandResult& result) {
    auto* cmd = app.add_subcommand(
        "calibrate",
        "Fit a model's parameters to measured curves (moment_Nm and dtheta_deg, ...) by weighted least squares "
        "(Ipopt, exact gradients); writes calibrated.xml, response.csv and calibration.json (docs/calibration.md)");
    auto o = std::make_shared<CalibrateOptions>();
    cmd->add_option("MODEL", o->model_path, "Model description (XML); the embedded planar ankle if omitted");
    cmd->add_option("--curve", o->curve_paths,
                    "A measured curve (repeat for several: specimens or directions): CSV with the header columns "
                    "moment_Nm and dtheta_deg (for a free joint also or instead inversion_deg, "
                    "internal_rotation_deg), optionally sd_deg or weight; for a model of the general statics its "
                    "sweep and response (force_N and displacement_mm for a force sweep; moment_Nm and dtheta_deg, "
                    "dinversion_deg or dinternal_rotation_deg), optionally sd_mm or sd_deg or weight; other "
                    "columns ignored, so ankle solve's response.csv reads as one. Points anywhere in the model's "
                    "load range")
        ->required();
    cmd->add_flag("--free-offset", o->free_offset,
                  "Each curve's zero is fitted (an offset per column), not assumed at the model's rest: for a lab's "
                  "curve measured from where its specimen sat. A curve then needs a point near M = 0");
    cmd->add_option("--fit", o->fit_list,
                    "Parameters to fit, comma-separated: 'slack' (every ligament's slack length), a law parameter "
                    "('A', 'B', 'stiffness', 'transition_strain': every ligament whose law has it), or "
                    "LIGAMENT.NAME for one ligament's ('ATF.slack', 'CF.A'; the name is what follows the last dot)")
        ->capture_default_str();
    cmd->add_option("--out", o->out_dir, "Output directory for calibrated.xml, response.csv and calibration.json")
        ->capture_default_str();
    cmd->add_option("--max-iterations", o->max_iterations, "Ipopt's iteration limit per start")
        ->check(CLI::Range(1, 10000))
        ->capture_default_str();
    cmd->callback([o, &result] { result.exit_code = runCalibrate(*o); });
}

}  // namespace ankle
