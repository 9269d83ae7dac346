#include "sombra/image/coverage_score.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <fmt/core.h>

namespace sombra {
namespace {

// Per pixel, the number of lit pixels in its clipped 3x3 window and the window's size.
struct WindowSums {
  std::vector<uint8_t> lit, size;
};

WindowSums windowSums(uint32_t width, uint32_t height, const std::vector<uint8_t>& mask) {
  WindowSums s{std::vector<uint8_t>(mask.size()), std::vector<uint8_t>(mask.size())};
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const uint32_t x0 = x > 0 ? x - 1 : 0, x1 = std::min(x + 1, width - 1);
      const uint32_t y0 = y > 0 ? y - 1 : 0, y1 = std::min(y + 1, height - 1);
      uint8_t lit = 0;
      for (uint32_t j = y0; j <= y1; ++j)
        for (uint32_t i = x0; i <= x1; ++i) lit += mask[size_t(j) * width + i];
      s.lit[size_t(y) * width + x] = lit;
      s.size[size_t(y) * width + x] = uint8_t((x1 - x0 + 1) * (y1 - y0 + 1));
    }
  return s;
}

double score(uint64_t unmarked, uint64_t region) {
  return region == 0 ? 1.0 : 1.0 - kCoverageWeight * double(unmarked) / double(region);
}

}  // namespace

CoverageScores coverageScores(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                              const std::vector<uint8_t>& other, const std::vector<uint8_t>& counted) {
  const size_t n = size_t(width) * height;
  if (reference.size() != n || other.size() != n || (!counted.empty() && counted.size() != n))
    throw std::invalid_argument(fmt::format("coverage scores: {}x{} needs {} values, got {}, {} and {} flags", width,
                                            height, n, reference.size(), other.size(), counted.size()));
  const auto binary = [](const std::vector<uint8_t>& m) {
    return std::all_of(m.begin(), m.end(), [](uint8_t v) { return v <= 1; });
  };
  if (!binary(reference) || !binary(other)) throw std::invalid_argument("coverage scores: mask values must be 0 or 1");
  const WindowSums ref = windowSums(width, height, reference);
  const WindowSums oth = windowSums(width, height, other);
  CoverageScores s;
  for (size_t i = 0; i < n; ++i) {
    if (!counted.empty() && counted[i] == 0) continue;
    // |ref / size - other / size| > 1/2, in integers.
    const bool unmarked = 2 * std::abs(int(ref.lit[i]) - int(oth.lit[i])) > int(ref.size[i]);
    if (reference[i]) {
      ++s.litPixels;
      s.litUnmarked += unmarked;
    } else {
      ++s.darkPixels;
      s.darkUnmarked += unmarked;
    }
  }
  s.lit = score(s.litUnmarked, s.litPixels);
  s.dark = score(s.darkUnmarked, s.darkPixels);
  return s;
}

}  // namespace sombra
