#include "sombra/reference/reference_comparison.hpp"

#include <array>
#include <stdexcept>

namespace sombra {

ReferenceComparison compareWithReference(const ExactReferee& referee, const Camera& camera, const glm::vec4& light,
                                         const GBuffer& gbuffer, const std::vector<uint8_t>& mask) {
  const uint32_t width = gbuffer.width, height = gbuffer.height;
  if (mask.size() != size_t(width) * height || gbuffer.triangle.size() != mask.size())
    throw std::invalid_argument("compareWithReference: the mask and the G-buffer differ in size");
  ReferenceComparison r;
  RefereeMasks decided = referee.decideImage(camera, width, height, light, gbuffer.triangle);
  r.reference = std::move(decided.mask);
  r.compared = std::move(decided.compared);
  std::vector<uint8_t> compared = mask;
  for (size_t i = 0; i < compared.size(); ++i) {
    r.surfacePixels += gbuffer.triangle[i] != GBuffer::kNoHit;
    if (r.compared[i])
      ++r.comparedPixels;
    else
      compared[i] = r.reference[i];
  }
  r.mask = compareMasks(width, height, r.reference, compared);
  if (r.mask.differing == 0) return r;

  // The few differing pixels: whether their samples lie on their triangles, and for those away
  // from image boundaries, what lies inside their footprints.
  std::vector<uint32_t> suspects;
  std::vector<uint8_t> offTriangle;
  std::vector<ImagePoint> corners;
  for (uint32_t i = 0; i < compared.size(); ++i) {
    if (compared[i] == r.reference[i]) continue;
    const ImagePoint centre{float(i % width) + 0.5f, float(i / width) + 0.5f, gbuffer.triangle[i]};
    const bool off = !referee.onOwnTriangle(camera, width, height, centre);
    r.differingOffOwnTriangle += off;
    const int x = int(i % width), y = int(i / width);
    bool boundary = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < int(width) && yy < int(height))
          boundary = boundary || r.reference[size_t(yy) * width + size_t(xx)] != r.reference[i];
      }
    if (boundary) continue;
    suspects.push_back(i);
    offTriangle.push_back(off);
    for (const auto& [cx, cy] : std::array<std::array<float, 2>, 4>{{{0, 0}, {1, 0}, {0, 1}, {1, 1}}})
      corners.push_back({float(x) + cx, float(y) + cy, gbuffer.triangle[i]});
  }
  const std::vector<uint8_t> atCorners = referee.decidePoints(camera, width, height, light, corners);
  for (size_t k = 0; k < suspects.size(); ++k) {
    const uint32_t i = suspects[k];
    bool inPixel = offTriangle[k];
    for (size_t c = 0; c < 4; ++c) inPixel = inPixel || atCorners[4 * k + c] != r.reference[i];
    if (inPixel)
      ++r.differingBoundaryInPixel;
    else
      r.elsewhere.push_back(i);
  }
  return r;
}

}  // namespace sombra
