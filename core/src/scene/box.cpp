#include "box.hpp"

#include <utility>

namespace sombra {

void appendBox(SceneBuilder& builder, const glm::dvec3& center, const glm::dvec3& halfSize, bool withTop,
               std::string name, const glm::vec3& baseColor) {
  builder.beginMesh(std::move(name), baseColor);
  // Corner c has bit 0 set for +x, bit 1 for +y, bit 2 for +z.
  for (uint32_t c = 0; c < 8; ++c) {
    const glm::dvec3 sign((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0, (c & 4) ? 1.0 : -1.0);
    builder.vertex(center + sign * halfSize);
  }
  builder.quad(1, 3, 7, 5);               // +x
  builder.quad(0, 4, 6, 2);               // -x
  builder.quad(0, 1, 5, 4);               // -y
  builder.quad(4, 5, 7, 6);               // +z
  builder.quad(0, 2, 3, 1);               // -z
  if (withTop) builder.quad(2, 6, 7, 3);  // +y
}

}  // namespace sombra
