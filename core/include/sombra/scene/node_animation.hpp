#pragma once
// A file's node animation (Assimp's aiAnimation channels, e.g. glTF's): the node hierarchy, each
// animated node's translation, rotation and scaling keys, and the mesh instances of the soup with
// their mesh-space positions, so that the soup can be posed at any time with its triangles kept.
//  - Key times are seconds (Assimp's ticks over its ticks per second; 25 where the file gives 0,
//    as Assimp's viewer takes). Before the first key a channel holds its first value, after the
//    last its last (glTF's clamping; Assimp's pre/post states are not read).
//  - Between keys translation and scaling are linear, rotation is slerp along the shorter arc,
//    normalized. Assimp 5.2 keeps no interpolation mode: glTF's STEP samplers are interpolated
//    linearly as well, and of CUBICSPLINE samplers it keeps the values without the tangents, which
//    are then interpolated linearly.
//  - An animated node's local transform is translation * rotation * scaling of its keys (Assimp
//    gives a glTF channel of one path the node's own values for the other two); every other node
//    keeps its file transform. World = parent's world * local, in double.
//  - Every animation of the file plays at once from time 0; a node that several animations move
//    takes the first's channel. Skinning (bones) and morph targets are not posed: their meshes
//    move rigidly with their node.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace sombra {

struct NodeAnimation {
  static constexpr uint32_t kNone = UINT32_MAX;

  struct VectorKey {
    double seconds = 0.0;
    glm::dvec3 value{0.0};
  };
  struct RotationKey {
    double seconds = 0.0;
    glm::dquat value{1.0, 0.0, 0.0, 0.0};
  };
  // Keys of one node, each list non-empty, times strictly increasing, values finite, rotations
  // not zero.
  struct Channel {
    std::vector<VectorKey> translation;
    std::vector<RotationKey> rotation;
    std::vector<VectorKey> scaling;
  };
  struct Node {
    std::string name;
    uint32_t parent = kNone;   // an earlier node; kNone for the root
    uint32_t channel = kNone;  // index into channels, kNone when the node is not animated
    glm::dmat4 transform{1.0};  // the file's local transform
  };
  // One (node, mesh) pair of the soup: positions [firstPosition, firstPosition + positionCount).
  struct Instance {
    uint32_t node = 0;
    uint32_t firstPosition = 0;
    uint32_t positionCount = 0;
    uint32_t mirrored = 0;  // 1 when its world transform at time 0 mirrors (the triangles were turned)
  };

  std::string source;                  // the file, for errors
  std::vector<Node> nodes;             // depth-first order, parents first
  std::vector<Channel> channels;
  std::vector<Instance> instances;     // in soup order, covering positions [0, local.size())
  std::vector<glm::vec3> local;        // every instance's mesh-space positions, in soup order

  // Every node's world transform at `seconds` (finite).
  std::vector<glm::dmat4> worldsAt(double seconds) const;
  // Writes the posed positions of the instances into positions[0, local.size()) (positions must
  // hold at least that many). Throws InputError(source, ...) naming the node when an instance's
  // world transform mirrors at `seconds` where it did not at 0 or the reverse: the soup's winding
  // was fixed at 0 and would turn inside out.
  void pose(double seconds, std::vector<glm::vec3>& positions) const;
};

// `p` in world space: copied bit for bit when `world` is the identity (multiplying by 1 and adding
// 0 would turn -0 into +0), else transformed in double and rounded once.
glm::vec3 transformPosition(const glm::dmat4& world, const glm::vec3& p);

}  // namespace sombra
