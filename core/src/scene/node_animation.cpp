#include "sombra/scene/node_animation.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "sombra/util/error.hpp"

namespace sombra {
namespace {

// The segment of `keys` around `seconds`: indices a <= b and the fraction f in [0, 1] from a to b.
template <class Key>
void segment(const std::vector<Key>& keys, double seconds, size_t& a, size_t& b, double& f) {
  if (seconds <= keys.front().seconds) {
    a = b = 0;
    f = 0.0;
    return;
  }
  if (seconds >= keys.back().seconds) {
    a = b = keys.size() - 1;
    f = 0.0;
    return;
  }
  const auto after = std::upper_bound(keys.begin(), keys.end(), seconds,
                                      [](double s, const Key& key) { return s < key.seconds; });
  b = size_t(after - keys.begin());
  a = b - 1;
  f = (seconds - keys[a].seconds) / (keys[b].seconds - keys[a].seconds);
}

glm::dvec3 vectorAt(const std::vector<NodeAnimation::VectorKey>& keys, double seconds) {
  size_t a = 0, b = 0;
  double f = 0.0;
  segment(keys, seconds, a, b, f);
  if (a == b) return keys[a].value;
  return keys[a].value + (keys[b].value - keys[a].value) * f;
}

glm::dquat rotationAt(const std::vector<NodeAnimation::RotationKey>& keys, double seconds) {
  size_t a = 0, b = 0;
  double f = 0.0;
  segment(keys, seconds, a, b, f);
  if (a == b) return glm::normalize(keys[a].value);
  // glm::slerp takes the shorter arc (it negates one end when their dot product is negative).
  return glm::normalize(glm::slerp(glm::normalize(keys[a].value), glm::normalize(keys[b].value), f));
}

glm::dmat4 localAt(const NodeAnimation::Channel& channel, double seconds) {
  const glm::dvec3 s = vectorAt(channel.scaling, seconds);
  const glm::dmat3 r = glm::mat3_cast(rotationAt(channel.rotation, seconds));
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(r[c] * s[c], 0.0);
  m[3] = glm::dvec4(vectorAt(channel.translation, seconds), 1.0);
  return m;
}

}  // namespace

glm::vec3 transformPosition(const glm::dmat4& world, const glm::vec3& p) {
  if (world == glm::dmat4(1.0)) return p;
  return glm::vec3(world * glm::dvec4(p.x, p.y, p.z, 1.0));
}

std::vector<glm::dmat4> NodeAnimation::worldsAt(double seconds) const {
  std::vector<glm::dmat4> worlds(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const Node& node = nodes[i];
    const glm::dmat4 local = node.channel == kNone ? node.transform : localAt(channels[node.channel], seconds);
    worlds[i] = (node.parent == kNone ? glm::dmat4(1.0) : worlds[node.parent]) * local;
  }
  return worlds;
}

void NodeAnimation::pose(double seconds, std::vector<glm::vec3>& positions) const {
  const std::vector<glm::dmat4> worlds = worldsAt(seconds);
  for (const Instance& instance : instances) {
    const glm::dmat4& world = worlds[instance.node];
    if ((glm::determinant(world) < 0.0) != (instance.mirrored != 0))
      throw InputError(source, fmt::format("at {} s node '{}' {} mirrored, unlike at 0 s: the triangles' winding, "
                                           "fixed at 0 s, would turn inside out",
                                           seconds, nodes[instance.node].name, instance.mirrored ? "is not" : "is"));
    for (uint32_t v = 0; v < instance.positionCount; ++v) {
      const uint32_t i = instance.firstPosition + v;
      positions[i] = transformPosition(world, local[i]);
    }
  }
}

}  // namespace sombra
