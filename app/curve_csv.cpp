#include "app/curve_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "app/common/json_writer.h"
#include "description/input_error.h"
#include "xml/xml_values.h"

namespace ankle {
namespace {

std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const size_t e = s.find_last_not_of(" \t\r");
    return s.substr(b, e + 1 - b);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    size_t begin = 0;
    while (true) {
        const size_t end = line.find(',', begin);
        out.push_back(trim(line.substr(begin, end == std::string::npos ? std::string::npos : end - begin)));
        if (end == std::string::npos) return out;
        begin = end + 1;
    }
}

// A short, printable excerpt of a field for the messages.
std::string shown(const std::string& s) {
    std::string out;
    for (char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    return s.size() > 40 ? out + "..." : out;
}

double number(const std::string& field, const std::string& column, const std::string& file, int line) {
    if (field.empty()) throw InputError(file, line, column + " is empty (expected a number)");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (end != field.c_str() + field.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError(file, line, column + " is not a finite number: '" + shown(field) + "'");
    return v;
}

}  // namespace

std::vector<CurvePoint> readCurveString(const std::string& text, const std::string& file, const Load& load) {
    if (text.find('\0') != std::string::npos)
        throw InputError(file, 1, "the file contains NUL bytes: it is a binary file, not a CSV curve");
    std::vector<std::string> lines;
    size_t begin = 0;
    while (begin < text.size()) {
        const size_t end = text.find('\n', begin);
        lines.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    size_t first = 0;
    while (first < lines.size() && trim(lines[first]).empty()) ++first;
    if (first == lines.size())
        throw InputError(file, 1, "the file is empty (expected a header line 'moment_Nm,dtheta_deg' and points)");
    const int header_line = static_cast<int>(first) + 1;
    const std::vector<std::string> header = split(lines[first]);
    int moment_col = -1, dtheta_col = -1;
    for (size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "moment_Nm") moment_col = static_cast<int>(c);
        if (header[c] == "dtheta_deg") dtheta_col = static_cast<int>(c);
    }
    for (const auto& [col, name] : {std::pair<int, const char*>{moment_col, "moment_Nm"}, {dtheta_col, "dtheta_deg"}})
        if (col < 0)
            throw InputError(file, header_line,
                             std::string("missing column '") + name +
                                 "' in the header (a curve needs the columns moment_Nm,dtheta_deg)");
    const int needed = std::max(moment_col, dtheta_col) + 1;
    const double lo = std::min(load.moment_min_Nm, load.moment_max_Nm);
    const double hi = std::max(load.moment_min_Nm, load.moment_max_Nm);
    std::vector<CurvePoint> curve;
    std::vector<int> step_line(load.steps, 0);  // where each load step was given
    for (size_t i = first + 1; i < lines.size(); ++i) {
        const int line = static_cast<int>(i) + 1;
        if (trim(lines[i]).empty()) continue;
        const std::vector<std::string> fields = split(lines[i]);
        if (static_cast<int>(fields.size()) < needed)
            throw InputError(file, line,
                             "the line has " + std::to_string(fields.size()) + " fields, the header " +
                                 std::to_string(header.size()) + " (moment_Nm and dtheta_deg are needed)");
        CurvePoint p;
        p.moment_Nm = number(fields[moment_col], "moment_Nm", file, line);
        p.dtheta_deg = number(fields[dtheta_col], "dtheta_deg", file, line);
        if (p.moment_Nm < lo - kMomentTolerance_Nm || p.moment_Nm > hi + kMomentTolerance_Nm)
            throw InputError(file, line,
                             "moment " + formatNumber(p.moment_Nm) + " N*m is outside the model's range [" +
                                 formatNumber(lo) + ", " + formatNumber(hi) + "] N*m");
        const int step = loadStepOf(load, p.moment_Nm);
        if (step < 0)
            throw InputError(file, line,
                             "moment " + formatNumber(p.moment_Nm) + " N*m is not one of the model's " +
                                 std::to_string(load.steps) + " load steps from " + formatNumber(load.moment_min_Nm) +
                                 " to " + formatNumber(load.moment_max_Nm) + " N*m (matched to " +
                                 formatNumber(kMomentTolerance_Nm) + " N*m)");
        if (step_line[step] != 0)
            throw InputError(file, line,
                             "moment " + formatNumber(p.moment_Nm) + " N*m is given twice (first at line " +
                                 std::to_string(step_line[step]) + ")");
        step_line[step] = line;
        p.moment_Nm = load.momentAt(step);  // the step's own value, within the tolerance
        curve.push_back(p);
    }
    if (curve.empty()) throw InputError(file, header_line, "the curve has a header but no points");
    return curve;
}

std::vector<CurvePoint> readCurveFile(const std::string& path, const Load& load) {
    return readCurveString(xml::readInputFile(path), path, load);
}

}  // namespace ankle
