#pragma once
// Lit and dark coverage scores of a shadow mask against the exact one (thesis Sec. 4.6, Eq. 4.5):
// S = 1 - W * N_U / N_R per region R (the reference's lit or shadowed pixels), N_U the region's
// pixels the other mask leaves unmarked, W = 15.
//
// Blur: both masks are averaged over the 3x3 window of each pixel (clipped at the image border),
// and a pixel of a region is unmarked where the two averages differ by more than one half, i.e.
// where the masks disagree on most of the pixel's neighbourhood. A precise method differs from the
// reference only in single pixels along shadow boundaries (rasterization against exact edges),
// which never make up half of a 3x3 window, so it scores 1; a shadow map's offset, blocky or
// missing shadow two pixels wide or more is counted. Scores fall below 0 when more than 1/W of a
// region is unmarked; an empty region scores 1.
#include <cstdint>
#include <vector>

namespace sombra {

inline constexpr double kCoverageWeight = 15.0;

struct CoverageScores {
  double lit = 1.0;   // over the reference's lit pixels
  double dark = 1.0;  // over its shadowed pixels
  uint64_t litPixels = 0, darkPixels = 0;        // N_R of each region
  uint64_t litUnmarked = 0, darkUnmarked = 0;    // N_U of each region
};

// Both masks hold width * height values 0 (shadow) or 1 (lit); `counted`, when not empty, as many
// flags: only pixels with a non-zero flag belong to a region (the surface samples; background
// pixels still take part in the blur). Throws std::invalid_argument on other sizes or values.
CoverageScores coverageScores(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                              const std::vector<uint8_t>& other, const std::vector<uint8_t>& counted = {});

}  // namespace sombra
