#pragma once
// Per light, the triangles of the scene's eligible closed parts that the shadow definition never
// needs (sombra/topology/closed_parts.hpp; docs/EXACTNESS.md, "Closed parts"), for the shaders that
// leave them out (closed_part_rules.glslh): a storage buffer of the part per triangle and one of
// each part's rule for the current light, written by record(). Decided on the world positions for
// the world light, as the referee decides.
#include <deque>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "context.hpp"
#include "scene_resources.hpp"
#include "sombra/topology/closed_parts.hpp"

namespace sombra::gpu {

class ClosedPartRules {
 public:
  // For `scene`'s triangles, from its shared analysis (SceneResources::closedParts(); context and
  // scene must outlive this); without `enabled`, or where the scene has no eligible part, no
  // triangle has a part and nothing is ever dropped.
  ClosedPartRules(const Context& context, SceneResources& scene, bool enabled);

  // Records the rules for `worldLight`, ordered after earlier reads of them by `readers`; on exit
  // they are visible to those stages. The last few lights' rules are kept on the host.
  void record(vk::CommandBuffer cmd, const glm::vec4& worldLight, vk::PipelineStageFlags2 readers);
  // The positions moved (the scene's analysis is dropped): the parts may intersect themselves, so
  // from the next record() on every triangle stays.
  void positionsMoved();

  const Buffer& partOf() const { return partOf_; }
  const Buffer& rules() const { return rules_; }
  uint64_t memoryBytes() const { return partOf_.size + rules_.size; }
  // What the buffers take for `triangles`, on or off.
  static uint64_t memoryEstimate(uint64_t triangles);

 private:
  const std::vector<uint32_t>& rulesFor(const glm::vec4& light);

  const ClosedParts* parts_ = nullptr;  // the scene's; none when off, without eligible parts, or moved
  bool cleared_ = true;               // no rule drops a triangle
  Buffer partOf_;
  Buffer rules_;
  std::deque<std::pair<glm::vec4, std::vector<uint32_t>>> cache_;
};

}  // namespace sombra::gpu
