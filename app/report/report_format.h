// Formatting numbers and text for report.md and the figures' data files.
#pragma once

#include <string>
#include <vector>

namespace ankle::report {

extern const char* const kDash;  // an empty cell

std::string fixed(double v, int digits);                      // "1.23"; a dash when not finite; never "-0.00"
std::string param(double v);                                  // the shortest exact form of a parameter
std::string cell(const std::string& s);                       // a Markdown table cell: '|' escaped, one line
std::string numberList(const std::vector<std::string>& ids);  // "a, b, c"
std::string fileSafe(const std::string& s);                   // for file names
std::string lastLines(const std::string& s, int n);           // for a fenced block
std::string ticLabel(const std::string& s);                   // a gnuplot tic label (a format)
std::string num(double v);                                    // for data files: %.7g, NaN

}  // namespace ankle::report
