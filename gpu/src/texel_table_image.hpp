#pragma once
// A table of 16-byte texels in a 2D storage image (rgba32ui): texel i at (i % width, i / width),
// the rows texelImageRows()'s (texel_image_rows.hpp), so that memory estimates from those rows are
// what lavapipe allocates. lavapipe loads an image's texel for all lanes of a group at once, a
// storage buffer's value at an offset not uniform over the group lane by lane: dpsv's nodes, the
// triangle image, ptsv's frusta, the view-sample boxes and mtsv's tree are such tables.
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "context.hpp"

namespace sombra::gpu {

// The image for `texels` texels (at least one row), undefined, for shaders to write; `usage` is
// added to eStorage. Context::createImage() throws where its rows exceed maxImageDimension2D.
Image createTexelTable(const Context& context, uint64_t texels, uint32_t width, vk::ImageUsageFlags usage = {});

// The image, in the General layout, texel i holding texels[i] and the rest zero, filled through a
// staging buffer (waits for the copy); throws as createTexelTable().
Image uploadTexelTable(const Context& context, const std::vector<glm::uvec4>& texels, uint32_t width);

}  // namespace sombra::gpu
