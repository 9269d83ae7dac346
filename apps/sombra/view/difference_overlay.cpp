#include "difference_overlay.hpp"

#include "sombra/reference/light_facing.hpp"
#include "sombra/reference/shadow_tracer.hpp"

namespace sombra::cli::view {

uint64_t drawReferenceDifference(Image& image, const EmbreeScene& embree, const Scene& scene, const Camera& camera,
                                 const glm::vec4& light, const GBuffer& gbuffer, const std::vector<uint8_t>& mask) {
  const std::vector<uint8_t> reference =
      traceShadowMask(embree, gbuffer.position, gbuffer.triangle, light, nullptr, gbuffer.width);
  // Samples whose visible side does not face the light are dark for every method: they take the
  // reference's value, as in `sombra compare`.
  const std::vector<uint8_t> facing = facingLightMask(scene, gbuffer, light, camera.position);
  uint64_t differing = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    const uint8_t method = facing[i] ? mask[i] : reference[i];
    if (method == reference[i]) continue;
    ++differing;
    uint8_t* rgb = &image.pixels[i * 3];
    rgb[0] = reference[i] == 0 ? 255 : 0;
    rgb[1] = reference[i] == 0 ? 0 : 255;
    rgb[2] = 0;
  }
  return differing;
}

}  // namespace sombra::cli::view
