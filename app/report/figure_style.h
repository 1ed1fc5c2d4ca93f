// The colours and line opacities every figure of the report shares.
#pragma once

#include <cstddef>
#include <string>

namespace ankle::report {

std::string colour(int k);  // the k-th colour of the palette, "#rrggbb"

// A colour with an opacity in [0, 1], as gnuplot's #AARRGGBB (AA = transparency).
std::string translucent(const std::string& rgb_hash, double opacity);

// Thin lines fade with their number, so that hundreds of models still show their spread.
double opacityFor(std::size_t lines);

}  // namespace ankle::report
