#pragma once
// Uniform numbers that are the same on every platform: std::mt19937's output is fixed by the
// standard, std::uniform_real_distribution's mapping is not, so the mapping is done here.
#include <random>

namespace sombra {

// One draw mapped to [0, 1) exactly (32-bit integer times 2^-32).
inline double uniform01(std::mt19937& rng) { return static_cast<double>(rng()) * 0x1p-32; }

inline double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

}  // namespace sombra
