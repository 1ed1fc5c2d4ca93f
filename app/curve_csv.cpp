#include "app/curve_csv.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <map>

#include "app/common/json_writer.h"
#include "app/csv_records.h"
#include "description/input_error.h"
#include "description/joint_types.h"
#include "description/response_quantity.h"
#include "description/validate.h"
#include "xml/xml_values.h"

namespace ankle {
namespace {

constexpr CurveAngle kAngles[] = {CurveAngle::Flexion, CurveAngle::Inversion, CurveAngle::InternalRotation};

// A short, printable excerpt of a field for the messages.
std::string shown(const std::string& s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return s.size() > 40 ? out + "..." : out;
}

// A decimal number: digits, sign, point and exponent only (no "inf", "nan" or hex), finite;
// one below the smallest normal double is a number too (strtod's ERANGE on underflow).
double number(const std::string& field, const std::string& column, const std::string& file, int line) {
    if (field.empty()) throw InputError(file, line, column + " is empty (expected a number)");
    const bool decimal = field.find_first_not_of("0123456789+-.eE") == std::string::npos;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    const bool underflow = errno == ERANGE && std::abs(v) <= DBL_MIN;
    if (!decimal || end != field.c_str() + field.size() || (errno == ERANGE && !underflow) || !std::isfinite(v))
        throw InputError(file, line, column + " is not a finite number: '" + shown(field) + "'");
    return v;
}

// The header's columns by name; a name given twice, or a header in another dialect, refused.
std::map<std::string, size_t> headerColumns(const CsvRecord& header, const std::string& file) {
    if (header.fields.size() == 1)
        for (const char* sep : {";", "\t"})
            if (header.fields[0].find(sep) != std::string::npos)
                throw InputError(file, header.line,
                                 std::string("the file separates fields with '") + (sep[0] == ';' ? ";" : "\\t") +
                                     "' (a spreadsheet's export in a locale with decimal commas?); a curve separates "
                                     "them with ',' and writes numbers with a decimal point");
    std::map<std::string, size_t> columns;
    for (size_t c = 0; c < header.fields.size(); ++c) {
        const auto [at, inserted] = columns.emplace(header.fields[c], c);
        if (!inserted)
            throw InputError(file, header.line,
                             "column '" + shown(header.fields[c]) + "' is given twice (fields " +
                                 std::to_string(at->second + 1) + " and " + std::to_string(c + 1) +
                                 "): which one is meant cannot be known");
    }
    return columns;
}

// What the model's curve is: a two-body model's angles against moment_Nm, or a tree
// model's response (description/response_quantity.h) against its sweep, with the words
// the messages use for them.
struct CurveAxes {
    bool tree = false;
    std::string sweep_column = "moment_Nm";
    std::string sweep_word = "moment";  // "force"
    std::string sweep_unit = "N*m";     // "N"
    std::string at_zero = "M = 0";
    std::string response_column;  // a tree model's
    std::string sd_column = "sd_deg";
    double lo = 0, hi = 0;
};

CurveAxes curveAxes(const ModelDescription& model) {
    CurveAxes a;
    const Load& load = model.load;
    a.lo = std::min(load.moment_min_Nm, load.moment_max_Nm);
    a.hi = std::max(load.moment_min_Nm, load.moment_max_Nm);
    if (fitsTwoBodyPath(model)) return a;
    a.tree = true;
    const ResponseQuantity response = sweepResponse(model);
    a.response_column = response.column();
    a.sd_column = "sd_" + response.unit;
    if (load.force_sweep) {
        a.sweep_column = "force_N";
        a.sweep_word = "force";
        a.sweep_unit = "N";
        a.at_zero = "F = 0";
        a.lo = std::min(load.force_min_N, load.force_max_N);
        a.hi = std::max(load.force_min_N, load.force_max_N);
    }
    return a;
}

// What a file's columns are, resolved against the model.
struct CurveColumns {
    size_t moment = 0;
    std::vector<std::pair<CurveAngle, size_t>> angles;
    CurveWeights weights = CurveWeights::None;
    size_t weight = 0;
    std::string weight_name;
};

CurveColumns curveColumns(const CsvRecord& header, const std::string& file, const ModelDescription& model,
                          const CurveAxes& axes) {
    const std::map<std::string, size_t> columns = headerColumns(header, file);
    const auto at = [&](const std::string& name) { return columns.find(name); };
    CurveColumns c;
    const std::string needs =
        axes.tree ? "the model's curve needs the columns " + axes.sweep_column + "," + axes.response_column +
                        " (its sweep and its response from the rest)"
        : !planarModel(model)
            ? "a curve needs moment_Nm and at least one of dtheta_deg, inversion_deg, internal_rotation_deg"
            : "a curve needs the columns moment_Nm,dtheta_deg";
    if (at(axes.sweep_column) == columns.end())
        throw InputError(file, header.line, "missing column '" + axes.sweep_column + "' in the header (" + needs + ")");
    c.moment = at(axes.sweep_column)->second;
    if (axes.tree) {
        if (at(axes.response_column) != columns.end())
            c.angles.push_back({CurveAngle::Response, at(axes.response_column)->second});
    } else {
        // A planar joint's inversion and internal rotation are 0: their columns are not read.
        for (CurveAngle a : kAngles)
            if ((a == CurveAngle::Flexion || !planarModel(model)) && at(curveColumn(a)) != columns.end())
                c.angles.push_back({a, at(curveColumn(a))->second});
    }
    const std::string response = axes.tree ? axes.response_column : "dtheta_deg";
    if (c.angles.empty())
        throw InputError(file, header.line, "missing column '" + response + "' in the header (" + needs + ")");
    const std::string& sd_name = axes.sd_column;
    const bool sd = at(sd_name) != columns.end(), weight = at("weight") != columns.end();
    if (sd && weight)
        throw InputError(file, header.line,
                         "the header has both " + sd_name + " and weight: give one (" + sd_name +
                             ": each point's standard deviation; weight: relative weights)");
    if (sd || weight) {
        c.weights = sd ? CurveWeights::StandardDeviation : CurveWeights::Relative;
        c.weight_name = sd ? sd_name : "weight";
        c.weight = at(c.weight_name)->second;
    }
    return c;
}

std::string fieldCountMessage(const CsvRecord& r, size_t header_fields) {
    std::string m =
        "the line has " + std::to_string(r.fields.size()) + " fields, the header " + std::to_string(header_fields);
    if (r.fields.size() > header_fields)
        m += " (decimal commas? a curve writes numbers with a decimal point, as in -13.5938)";
    return m;
}

}  // namespace

void readCurveString(const std::string& text, const std::string& file, const ModelDescription& model,
                     const CurveFileOptions& options, CalibrationData& data) {
    if (text.find('\0') != std::string::npos)
        throw InputError(file, 1, "the file contains NUL bytes: it is a binary file, not a CSV curve");
    const std::vector<CsvRecord> records = readCsvRecords(text, file);
    const CurveAxes axes = curveAxes(model);
    const std::string response = axes.tree ? axes.response_column : "dtheta_deg";
    if (records.empty())
        throw InputError(
            file, 1,
            "the file is empty (expected a header line '" + axes.sweep_column + "," + response + "' and points)");
    const CsvRecord& header = records[0];
    const CurveColumns columns = curveColumns(header, file, model, axes);
    const Load& load = model.load;
    const double lo = axes.lo, hi = axes.hi;
    const int index = static_cast<int>(data.curves.size());
    MeasuredCurve curve;
    curve.name = file;
    curve.weights = columns.weights;
    curve.weight_column = columns.weight_name;
    curve.free_offset = options.free_offset;
    for (const auto& [angle, column] : columns.angles) curve.angles.push_back(angle);
    std::map<double, int> moment_line;  // where each moment was given
    double nearest_zero_Nm = INFINITY;
    for (size_t i = 1; i < records.size(); ++i) {
        const CsvRecord& r = records[i];
        if (r.fields.size() != header.fields.size())
            throw InputError(file, r.line, fieldCountMessage(r, header.fields.size()));
        const std::string& unit = axes.sweep_unit;
        double M = number(r.fields[columns.moment], axes.sweep_column, file, r.line);
        if (M < lo - kMomentTolerance_Nm || M > hi + kMomentTolerance_Nm)
            throw InputError(file, r.line,
                             axes.sweep_word + " " + formatNumber(M) + " " + unit + " is outside the model's range [" +
                                 formatNumber(lo) + ", " + formatNumber(hi) + "] " + unit);
        const int step = loadStepOf(load, M);
        if (step >= 0) M = load.sweepAt(step);  // the step's own value, within the tolerance
        const auto [first, fresh] = moment_line.emplace(M, r.line);
        if (!fresh)
            throw InputError(file, r.line,
                             axes.sweep_word + " " + formatNumber(M) + " " + unit + " is given twice (first at line " +
                                 std::to_string(first->second) + ")");
        nearest_zero_Nm = std::min(nearest_zero_Nm, std::abs(M));
        double weight = 1;
        if (columns.weights != CurveWeights::None) {
            const double w = number(r.fields[columns.weight], columns.weight_name, file, r.line);
            if (!(w > 0))
                throw InputError(file, r.line, columns.weight_name + " must be > 0 (got " + formatNumber(w) + ")");
            weight = columns.weights == CurveWeights::StandardDeviation ? 1 / (w * w) : w;
            if (!std::isfinite(weight))
                throw InputError(file, r.line, columns.weight_name + " " + formatNumber(w) + " gives no finite weight");
        }
        for (const auto& [angle, column] : columns.angles) {
            const std::string name = angle == CurveAngle::Response ? response : curveColumn(angle);
            const double v = number(r.fields[column], name, file, r.line);
            if (measuredFromRest(angle) && M == 0 && v != 0 && !options.free_offset)
                throw InputError(file, r.line,
                                 name + " is " + formatNumber(v) + " at " + axes.at_zero +
                                     ", where it is 0 by definition (" + (axes.tree ? "the response" : "Δθ") +
                                     " is measured from the rest); a curve with its own zero needs --free-offset");
            data.observations.push_back({index, angle, M, v, weight, r.line});
        }
    }
    if (records.size() == 1) throw InputError(file, header.line, "the curve has a header but no points");
    if (options.free_offset) {
        // The offset shows where the model's curve is flat in the parameters: at its zero.
        const double step_Nm = (hi - lo) / std::max(1, load.steps - 1);
        const std::string& unit = axes.sweep_unit;
        if (!(nearest_zero_Nm <= step_Nm + kMomentTolerance_Nm))
            throw InputError(file, 0,
                             "--free-offset: the curve has no point near " + axes.at_zero + " (within one load step, " +
                                 formatNumber(step_Nm) + " " + unit + "; its nearest is at " +
                                 formatNumber(nearest_zero_Nm) + " " + unit + "), where its own zero would show");
    }
    data.curves.push_back(curve);
    data.sweep_column = axes.sweep_column;
    data.response_column = axes.response_column;
    data.unit = axes.tree ? sweepResponse(model).unit : "deg";
}

void readCurveFile(const std::string& path, const ModelDescription& model, const CurveFileOptions& options,
                   CalibrationData& data) {
    readCurveString(xml::readInputFile(path), path, model, options, data);
}

}  // namespace ankle
