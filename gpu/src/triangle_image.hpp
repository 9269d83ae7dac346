#pragma once
// The triangle image (glsl/triangle_image.glslh): the triangles' corners and light sides, three
// 16-byte texels a triangle, kTrianglesPerImageRow triangles a row, for the shaders that load a
// triangle per lane. The light grid writes it for dpm, ptsv's frusta pass for ptsv and cptsv.
#include <cstdint>
#include <string>

#include "context.hpp"

namespace sombra::gpu {

// The bytes of the image for `triangles` triangles: what lavapipe allocates (texel_image_rows.hpp).
uint64_t triangleImageBytes(uint64_t triangles);

// "" where the image for `triangles` fits the device, else why not (its rows over
// maxImageDimension2D).
std::string triangleImageProblem(const Context& context, uint64_t triangles);

// The image for `triangles` (rgba32ui, storage, in the undefined layout); throws
// OptionError(MemoryBudget, triangleImageProblem()) where it does not fit the device.
Image createTriangleImage(const Context& context, uint64_t triangles);

}  // namespace sombra::gpu
