#include "app/report/report_format.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "app/common/json_writer.h"

namespace ankle::report {

const char* const kDash = "–";

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return kDash;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    std::string s = buf;
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no "-0.00"
    return s;
}

std::string param(double v) {
    const std::string s = formatNumber(v);
    return s.empty() ? kDash : s;
}

std::string cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|') out += "\\|";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out.empty() ? kDash : out;
}

std::string numberList(const std::vector<std::string>& ids) {
    std::string s;
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + ids[i];
    return s;
}

std::string fileSafe(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
    return out;
}

std::string lastLines(const std::string& s, int n) {
    std::size_t at = s.size();
    for (int k = 0; k < n && at != std::string::npos && at > 0; ++k) at = s.rfind('\n', at - 1);
    std::string out = at == std::string::npos ? s : s.substr(at + 1);
    std::size_t fence;
    while ((fence = out.find("```")) != std::string::npos) out.replace(fence, 3, "'''");
    return out;
}

// A tic label is a format: a literal % is written %%.
std::string ticLabel(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '%' ? std::string("%%") : std::string(1, c);
    return out;
}

std::string num(double v) {
    if (!std::isfinite(v)) return "NaN";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return buf;
}

}  // namespace ankle::report
