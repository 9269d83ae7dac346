#pragma once
// Animated procedural scenes: a procedural spec (procedural.hpp) with a motion suffix keeps its
// triangles, meshes, light and camera, and its positions become a function of time that equals the
// scene's own positions at time 0, bit for bit.
//   spheres:NxM[:segments=S]:orbit  every sphere circles its rest centre in the horizontal plane
//                                   (radius 0.45, so neighbours 3 apart never touch; period 4 s;
//                                   phase 2 pi frac(0.618 i) for sphere i); the ground stays.
//   hairball:N:wave                 every tube vertex at rest (x, y, z) rises by
//                                   0.3 (sin(k x - w t) - sin(k x)), k = 2 pi / 6, w = 2 pi / 2 s:
//                                   a wave travelling along +x; the ground stays.
// A move is a function of the rest position (and the sphere), so positions that coincide at rest
// coincide at every time: the welding of the soup, hence its topology, never changes.
// An imported file with node animation (Scene::nodeAnimation, node_animation.hpp) moves each
// (node, mesh) instance by its node's posed world transform; its scene's positions are the pose at
// time 0. Positions of one instance that coincide stay so; those of different instances need not.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/scene/node_animation.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

class SceneAnimation {
 public:
  enum class Motion { Orbit, Wave, Nodes };

  // The file's node animation (Motion::Nodes) when `scene.nodeAnimation` is set, else the
  // animation `scene.name` names (makeProceduralScene's spec with ":orbit" or ":wave"), over the
  // positions `scene` has now (positions added after it was made, e.g. a ground under it, stay);
  // nullopt for a scene without motion.
  static std::optional<SceneAnimation> of(const Scene& scene);

  Motion motion() const { return motion_; }
  // The scene's positions at `seconds` (finite; any sign): the rest positions at 0. Motion::Nodes
  // throws InputError naming the file when a node's pose mirrors at `seconds` unlike at 0
  // (NodeAnimation::pose).
  std::vector<glm::vec3> positionsAt(double seconds) const;

 private:
  static constexpr uint32_t kStays = UINT32_MAX;
  Motion motion_ = Motion::Orbit;
  std::vector<glm::vec3> rest_;
  std::vector<uint32_t> group_;  // per position: the sphere (orbit) or 0 (wave) that moves it, or kStays
  std::shared_ptr<const NodeAnimation> nodes_;  // Motion::Nodes: it poses rest_[0, nodes_->local.size())
};

// The motion suffix of a procedural spec ("orbit", "wave") or "" when it has none.
std::string motionOfSpec(const std::string& spec);

}  // namespace sombra
