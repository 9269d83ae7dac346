#pragma once
// Size of shadow-volume geometry: what a renderer uploads and rasterizes.
#include <cstdint>

#include "sombra/shadow_volume/geometry.hpp"

namespace sombra {

struct ShadowVolumeReport {
  uint64_t sideTriangles = 0;
  uint64_t lightCapTriangles = 0;
  uint64_t darkCapTriangles = 0;
  uint64_t bytes = 0;  // all triangles as 3 vec4 corners (48 bytes each)
};

ShadowVolumeReport analyzeShadowVolume(const ShadowVolumeGeometry& volume);

}  // namespace sombra
