// ReferenceEdge multiplicity (Alg. 8-10, Ch. 7.7/8.2), scalar kernel: the multiplicity of A->B is
// the sum over its opposite slots of facing(oppositeOrder * triangle plane, light). Each triangle's
// facing is one evaluation of one precomputed plane, so all its edges agree and the silhouette is
// closed. Reads the same plane bytes as the SIMD kernel and evaluates them with facing() itself.
#include "kernels.hpp"
#include "sombra/silhouette/encoding.hpp"

namespace sombra::kernels {

size_t referenceEdgeScalar(const EdgePlanes& planes, size_t firstBlock, size_t lastBlock,
                           const glm::vec4& light, uint32_t* out) {
  constexpr uint32_t kLanes = EdgePlanes::kLanes;
  const uint32_t bpm = planes.bitsPerMultiplicity();
  size_t count = 0;
  for (size_t b = firstBlock; b < lastBlock; ++b) {
    const float* block = planes.block(b);
    for (uint32_t lane = 0; lane < kLanes; ++lane) {
      int m = 0;
      for (uint32_t s = 0; s < planes.slotCount(); ++s) {
        const float* slot = block + size_t{s} * 4 * kLanes + lane;
        m += facing(glm::vec4(slot[0], slot[kLanes], slot[2 * kLanes], slot[3 * kLanes]), light);
      }
      if (m != 0) out[count++] = encodeEdge(static_cast<uint32_t>(b * kLanes + lane), m, bpm);
    }
  }
  return count;
}

}  // namespace sombra::kernels
