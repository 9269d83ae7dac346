#pragma once
// The difference of a method's mask against the exact reference traced (Embree) from the same
// G-buffer, as `sombra compare` writes difference.png: red where shadow is missing, green where
// it is extra; other pixels keep the view.
#include <cstdint>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

// `gbuffer` and `mask` are the method's for `camera` and `light` on `scene`, `embree` from
// `scene`; the image is gbuffer-sized RGB. Returns the number of differing pixels.
uint64_t drawReferenceDifference(Image& image, const EmbreeScene& embree, const Scene& scene, const Camera& camera,
                                 const glm::vec4& light, const GBuffer& gbuffer, const std::vector<uint8_t>& mask);

}  // namespace sombra::cli::view
