// Bootstrap percentile intervals of means, resampling the rows of paired data together.
//
// The resamples come from SplitMix64 (Steele, Lea & Flood 2014; three times faster here than
// std::mt19937_64, which matters at 10,000 resamples) seeded by the caller, and a row index
// from the high bits of a 64×64-bit product (not from std::uniform_int_distribution, whose
// algorithm the standard leaves open): the same seed gives the same intervals, bit for bit,
// with any standard library and thread count.
#pragma once

#include <cstdint>
#include <vector>

namespace ankle::stats {

struct Interval {
    double lo = 0, hi = 0;
};

// The level-percentile interval of `values` (e.g. level 0.95: the 2.5 % and 97.5 % points),
// with linear interpolation between order statistics (R's type 7). NaN for no values.
Interval percentileInterval(std::vector<double> values, double level = 0.95);

// The means of the columns over `resamples` bootstrap resamples of the rows: `columns[k][i]`
// is column k of row i (every column the same length n ≥ 1); a resample draws n rows with
// replacement and the same rows serve every column, so differences of two columns' means
// are the resampled means of the paired differences. Returns sums[k][b] / n, column-major.
//
// With `max_rows` > 0 and n > max_rows, a resample draws m = max_rows rows instead and its
// mean is rescaled about the sample mean, x̄ + sqrt(m/n)·(x̄*_m − x̄) (the rescaled m-out-of-n
// bootstrap, Bickel & Sakov 2008): the same variance σ²/n as the n-row bootstrap, at a cost
// that does not grow with n. Up to max_rows rows, nothing changes (the same bytes).
std::vector<std::vector<double>> bootstrapMeans(const std::vector<std::vector<double>>& columns, int resamples,
                                                std::uint64_t seed, std::size_t max_rows = 0);

// SplitMix64's sequence from a seed: a 64-bit state advanced by the golden-ratio increment.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t operator()() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t state_;
};

// A row index in [0, n) from 64 random bits (Lemire's multiply-shift, bias below n / 2^64).
inline std::size_t boundedIndex(std::uint64_t bits, std::size_t n) {
    return static_cast<std::size_t>((static_cast<unsigned __int128>(bits) * n) >> 64);
}

}  // namespace ankle::stats
