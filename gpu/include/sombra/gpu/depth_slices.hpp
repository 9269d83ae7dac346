#pragma once
// The depth slices that cluster view samples along the view direction (cptsv, Ch. 8.2.1): a tile's
// samples in one slice form one cluster. Slices grow exponentially with depth, each as deep as a
// square of a given side in pixels is wide at its depth (Olsson et al.'s clustered shading), so
// clusters keep their shape at every distance and every resolution.
//
// The thesis packs the slice into 10 bits of a 32-bit Morton key; the slices needed to reach the
// far plane grow with the vertical resolution, and from about 4096 rows on every sample beyond the
// 1023rd slice lands in the farthest cluster (Sec. 8.3.7). Here the slice is an index of its own,
// the count derived from the resolution, so it never overflows; only where a view would need more
// than kMaxDepthSlices are the slices made coarser, evenly, never collapsed into one.
#include <cstdint>

namespace sombra::gpu {

inline constexpr uint32_t kMaxDepthSlices = 1u << 16;

struct DepthSlicing {
  float near = 1.0f;             // view depth where slice 0 begins
  float inverseLogRatio = 1.0f;  // 1 / ln(depth ratio of one slice)
  uint32_t count = 1;            // slices; depths beyond the last belong to it
};

// Slices from view depth `near` to `far` (0 < near < far) for a view of `height` rows and vertical
// field of view `fovYRadians`, each as deep as `tileSide` pixels are wide at its depth.
DepthSlicing depthSlicing(float near, float far, float fovYRadians, uint32_t height, uint32_t tileSide);

// The slice of view depth `depth`: floor(ln(depth / near) * inverseLogRatio), clamped to
// [0, count - 1]; the shader view_sample_clusters.comp.glsl computes the same.
uint32_t depthSlice(const DepthSlicing& slicing, float depth);

}  // namespace sombra::gpu
