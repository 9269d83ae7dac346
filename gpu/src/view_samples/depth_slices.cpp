#include "sombra/gpu/depth_slices.hpp"

#include <algorithm>
#include <cmath>

#include "sombra/util/check.hpp"

namespace sombra::gpu {

DepthSlicing depthSlicing(float near, float far, float fovYRadians, uint32_t height, uint32_t tileSide) {
  SOMBRA_CHECK(near > 0.0f && far > near && height > 0 && tileSide > 0);
  // A tile subtends 2 tan(fov / 2) * tileSide / height at unit depth: a slice that deep per unit
  // depth keeps its clusters about as deep as wide.
  const double tileAngle = 2.0 * std::tan(0.5 * double(fovYRadians)) * tileSide / height;
  const double span = std::log(double(far) / near);
  double logRatio = std::log1p(tileAngle);
  double count = std::ceil(span / logRatio);
  if (count > kMaxDepthSlices) {
    count = kMaxDepthSlices;
    logRatio = span / count;
  }
  return {near, float(1.0 / logRatio), uint32_t(std::max(count, 1.0))};
}

uint32_t depthSlice(const DepthSlicing& slicing, float depth) {
  const float slice = std::floor(std::log(depth / slicing.near) * slicing.inverseLogRatio);
  if (!(slice > 0.0f)) return 0;
  return std::min(uint32_t(std::min(slice, float(kMaxDepthSlices))), slicing.count - 1);
}

}  // namespace sombra::gpu
