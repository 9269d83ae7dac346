#pragma once
// Comparison of a shadow mask (1 lit, 0 shadow) against a reference mask of the same view.
#include <cstdint>
#include <vector>

#include "sombra/image/image.hpp"

namespace sombra {

struct MaskComparison {
  uint64_t pixels = 0;
  uint64_t differing = 0;
  uint64_t missingShadow = 0;  // reference 0, other 1
  uint64_t extraShadow = 0;    // reference 1, other 0
  // Differing pixels whose 8-neighbourhood (clipped at the image border) holds both lit and
  // shadowed reference pixels, i.e. errors next to a reference shadow boundary.
  uint64_t differingNearBoundary = 0;
};

// Both masks must hold width * height values 0 or 1; throws std::invalid_argument otherwise.
MaskComparison compareMasks(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                            const std::vector<uint8_t>& other);

// RGB image of the comparison: red (255, 0, 0) where shadow is missing, green (0, 255, 0) where it
// is extra, elsewhere grey showing the reference: 192 lit, 64 shadow. Same preconditions.
Image maskDifferenceImage(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                          const std::vector<uint8_t>& other);

// FNV-1a (64 bit) of the mask bytes: equal masks of the same size have equal checksums.
uint64_t maskChecksum(const std::vector<uint8_t>& mask);

}  // namespace sombra
