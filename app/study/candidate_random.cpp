#include "app/study/candidate_random.h"

namespace ankle {
namespace {

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;  // SplitMix64's increment

// Folds one more key component into the hash; distinct components give unrelated states.
std::uint64_t combine(std::uint64_t h, std::uint64_t v) { return splitMix64(h ^ splitMix64(v + kGoldenGamma)); }

}  // namespace

std::uint64_t splitMix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

CandidateRandom::CandidateRandom(std::uint64_t seed, int run, int index, RandomStream stream) {
    std::uint64_t h = splitMix64(seed + kGoldenGamma);
    h = combine(h, static_cast<std::uint64_t>(static_cast<std::uint32_t>(run)));
    h = combine(h, static_cast<std::uint64_t>(static_cast<std::uint32_t>(index)));
    h = combine(h, static_cast<std::uint64_t>(stream));
    state_ = h;
}

std::uint64_t CandidateRandom::nextBits() {
    state_ += kGoldenGamma;
    return splitMix64(state_);
}

double CandidateRandom::uniform01() { return static_cast<double>(nextBits() >> 11) * 0x1.0p-53; }

}  // namespace ankle
