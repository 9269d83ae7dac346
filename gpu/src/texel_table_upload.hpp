#pragma once
// A table of 16-byte texels from the host in a 2D storage image (rgba32ui): texel i at (i % width,
// i / width), the rows texelImageRows()'s. lavapipe loads an image's texel for all lanes of a
// group at once, a storage buffer's value at an offset not uniform over the group lane by lane.
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "context.hpp"

namespace sombra::gpu {

// The image, in the General layout, texel i holding texels[i] and the rest zero, filled through a
// staging buffer (waits for the copy); Context::createImage() throws where its rows exceed
// maxImageDimension2D.
Image uploadTexelTable(const Context& context, const std::vector<glm::uvec4>& texels, uint32_t width);

}  // namespace sombra::gpu
