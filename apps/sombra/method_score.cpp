#include "method_score.hpp"

namespace sombra::cli {

MethodScore scoreMethod(const ExactReferee& referee, const Scene& scene, const std::vector<glm::vec4>& lights,
                        const MethodRendering& r, uint32_t light, uint32_t width, uint32_t height) {
  MethodScore s;
  s.comparison = compareWithReference(referee, scene.camera, lights[light], r.gbuffer, r.masks[light]);
  s.compared = r.masks[light];
  for (size_t i = 0; i < s.compared.size(); ++i)
    if (!s.comparison.compared[i]) s.compared[i] = s.comparison.reference[i];
  std::vector<uint8_t> surface(r.gbuffer.triangle.size());
  for (size_t i = 0; i < surface.size(); ++i) surface[i] = r.gbuffer.triangle[i] != GBuffer::kNoHit;
  s.coverage = coverageScores(width, height, s.comparison.reference, s.compared, surface);
  return s;
}

}  // namespace sombra::cli
