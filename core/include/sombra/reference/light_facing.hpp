#pragma once
// Which surface samples see the light from their visible side: the pixels where shadow methods
// can differ at all (a sample on a side turned away from the light is in shadow for every method).
#include <cstdint>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

// 1 where the G-buffer sample's triangle has its camera side facing `light`, by the exact sign of
// its plane in double precision (a face seen edge-on by the light faces neither way: 0); 0 on the
// background. The G-buffer must come from `scene` seen from `camera`; throws std::invalid_argument
// for a triangle index out of range.
std::vector<uint8_t> facingLightMask(const Scene& scene, const GBuffer& gbuffer, const glm::vec4& light,
                                     const glm::vec3& camera);

}  // namespace sombra
