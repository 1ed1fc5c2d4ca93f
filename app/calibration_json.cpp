#include "app/calibration_json.h"

#include "app/common/json_writer.h"

namespace ankle {
namespace {

const char* weightsName(CurveWeights w) {
    switch (w) {
        case CurveWeights::None: return "none";
        case CurveWeights::StandardDeviation: return "sd_deg";
        case CurveWeights::Relative: return "weight";
    }
    return "";
}

void writeMatrix(JsonWriter& w, const char* values_key, const Eigen::VectorXd& values, const char* vectors_key,
                 const Eigen::MatrixXd& vectors) {
    w.key(values_key).beginArray();
    for (Eigen::Index k = 0; k < values.size(); ++k) w.value(values[k]);
    w.endArray();
    w.key(vectors_key).beginArray();
    for (Eigen::Index k = 0; k < vectors.cols(); ++k) {
        w.beginArray();
        for (Eigen::Index j = 0; j < vectors.rows(); ++j) w.value(vectors(j, k));
        w.endArray();
    }
    w.endArray();
}

// A curve's column: a two-body model's angle, or the tree model's response.
std::string columnOf(CurveAngle a, const CalibrationData& data) {
    return a == CurveAngle::Response ? data.response_column : curveColumn(a);
}

// A key in the curves' unit ("rms_deg", "rms_mm"): a two-body model's are in deg.
std::string unitKey(const std::string& name, const CalibrationData& data, const char* suffix = "") {
    return name + "_" + data.unit + suffix;
}

void writeCurves(JsonWriter& w, const CalibrationData& data, const CalibrationResult& r) {
    w.key("curves").beginArray();
    for (size_t c = 0; c < data.curves.size(); ++c) {
        const MeasuredCurve& curve = data.curves[c];
        w.beginObject();
        w.field("file", curve.name);
        w.key("columns").beginArray();
        for (CurveAngle a : curve.angles) w.value(columnOf(a, data));
        w.endArray();
        w.field("weights", weightsName(curve.weights));
        w.field("free_offset", curve.free_offset);
        w.key("offsets").beginArray();
        for (const CalibratedOffset& o : r.offsets) {
            if (o.curve != static_cast<int>(c)) continue;
            w.beginObject();
            w.field("column", columnOf(o.angle, data));
            w.field(unitKey("value", data), o.value);
            w.field(unitKey("standard_error", data), o.standard_error);
            w.endObject();
        }
        w.endArray();
        w.endObject();
    }
    w.endArray();
    w.key("points").beginArray();
    for (size_t k = 0; k < r.observed.size(); ++k) {
        const CurveObservation& o = r.observed[k];
        w.beginObject();
        w.field("curve", o.curve);
        w.field("line", o.line);
        w.field("column", columnOf(o.angle, data));
        w.field(data.sweep_column, o.moment_Nm);
        w.field("weight", o.weight);
        w.field(unitKey("target", data), o.value);
        w.field(unitKey("fitted", data), r.fitted[k]);
        w.field(unitKey("residual", data), r.observed_residual[k]);
        w.endObject();
    }
    w.endArray();
}

void writeParameters(JsonWriter& w, const CalibrationResult& r, const CalibrationData& data) {
    w.key("parameters").beginArray();
    for (const CalibratedParameter& p : r.parameters) {
        w.beginObject();
        w.field("name", p.name);
        w.field("ligament", p.ligament);
        w.field("unit", p.unit);
        w.field("start", p.start);
        w.field("value", p.value);
        w.key("bounds").beginArray().value(p.lower).value(p.upper).endArray();
        w.field("at_bound", p.value <= p.lower || p.value >= p.upper);
        w.field("standard_error", p.standard_error);
        w.field(unitKey("standard_error_per", data), p.standard_error_per_deg);
        w.field("identifiable", p.identifiable);
        w.field("identifiability", p.identifiability);
        w.endObject();
    }
    w.endArray();
}

}  // namespace

std::string calibrationJson(const CalibrationResult& r, const ModelDescription& model, const CalibrationData& data,
                            const std::string& fit_list, const CalibrationSettings& s) {
    JsonWriter w;
    w.beginObject();
    w.field("model", model.source_file.empty() ? model.name : model.source_file);
    w.field("fitted_model", r.model.name);
    writeCurves(w, data, r);
    w.field("fit", fit_list);
    w.field("converged", r.converged);
    w.field("status", r.status);
    w.field("explanation", r.explanation);
    w.field("iterations", r.iterations);
    w.field("starts_tried", r.starts_tried);
    w.field("best_start", r.best_start);
    w.field("sweeps", r.sweeps);
    w.field("observations", r.observations);
    w.field(unitKey("ssr", data, "2"), r.ssr_deg2);
    w.field("weighted_ssr", r.weighted_ssr);
    w.field(unitKey("rms", data), r.rms);
    w.key("steps").beginArray();
    for (size_t k = 0; k < r.target.size(); ++k) {
        w.beginObject();
        w.field(data.sweep_column, r.target[k].moment_Nm);
        w.field(unitKey("target", data), r.target[k].dtheta_deg);
        w.field(unitKey("fitted", data), r.fitted_response[k]);
        w.field(unitKey("residual", data), r.residual[k]);
        w.endObject();
    }
    w.endArray();
    writeParameters(w, r, data);
    w.field("identifiability", r.identifiability);
    w.key("fisher").beginObject();
    w.field("condition_number", r.condition_number);
    writeMatrix(w, "eigenvalues", r.fisher_eigenvalues, "eigenvectors", r.fisher_eigenvectors);
    w.field("relative_condition_number", r.relative_condition_number);
    writeMatrix(w, "relative_eigenvalues", r.relative_fisher_eigenvalues, "relative_eigenvectors",
                r.relative_fisher_eigenvectors);
    w.endObject();
    w.key("settings").beginObject();
    w.key("slack_bounds_factor").beginArray().value(s.slack_lower_factor).value(s.slack_upper_factor).endArray();
    w.key("law_bounds_factor").beginArray().value(s.law_lower_factor).value(s.law_upper_factor).endArray();
    w.field("max_starts", s.max_starts);
    w.field(unitKey("good_fit_rms", data), s.good_fit_rms);
    w.field("max_iterations", s.max_iterations);
    w.field("tolerance", s.tolerance);
    w.field("max_relative_standard_error", s.max_relative_standard_error);
    w.field(unitKey("max_offset", data), s.max_offset);
    w.endObject();
    w.endObject();
    return w.str() + "\n";
}

}  // namespace ankle
