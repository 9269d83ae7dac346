#include "sombra/reference/exact_shadow_mask.hpp"

#include <chrono>

namespace sombra {

ExactShadowMask exactShadowMask(const EmbreeScene& embree, const ExactReferee& referee, const Camera& camera,
                                const GBuffer& gbuffer, const glm::vec4& light) {
  const auto start = std::chrono::steady_clock::now();
  ExactShadowMask r;
  r.mask = traceShadowMask(embree, gbuffer, light, &r.trace);
  if (!r.trace.doubtful.empty()) {
    const RefereeMasks decided =
        referee.decidePixels(camera, gbuffer.width, gbuffer.height, light, gbuffer.triangle, r.trace.doubtful);
    for (size_t k = 0; k < r.trace.doubtful.size(); ++k) r.mask[r.trace.doubtful[k]] = decided.mask[k];
    r.redecided = r.trace.doubtful.size();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace sombra
