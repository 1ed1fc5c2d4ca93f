#include "app/report/figure_style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ankle::report {
namespace {

const char* const kPalette[] = {"1f77b4", "d62728", "2ca02c", "ff7f0e", "9467bd", "8c564b", "e377c2", "17becf"};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

}  // namespace

std::string colour(int k) { return std::string("#") + kPalette[((k % kPaletteSize) + kPaletteSize) % kPaletteSize]; }

std::string translucent(const std::string& rgb_hash, double opacity) {
    const int aa = std::clamp(static_cast<int>(std::lround((1 - opacity) * 255)), 0, 255);
    char buf[4];
    std::snprintf(buf, sizeof buf, "%02x", aa);
    return std::string("#") + buf + rgb_hash.substr(1);
}

double opacityFor(std::size_t lines) { return std::clamp(2.0 / std::sqrt(std::max<std::size_t>(lines, 1)), 0.08, 0.7); }

}  // namespace ankle::report
