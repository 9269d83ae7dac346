#include "assimp_import.hpp"

#include <assimp/anim.h>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "polygon_triangulation.hpp"
#include "sombra/scene/node_animation.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // aiMatrix4x4 is row-major (translation in a4, b4, c4); glm is column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

glm::vec3 baseColor(const aiMaterial* material) {
  if (material == nullptr) return glm::vec3(0.8f);
  aiColor4D base;
  if (material->Get(AI_MATKEY_BASE_COLOR, base) == aiReturn_SUCCESS) return {base.r, base.g, base.b};
  aiColor3D diffuse;
  if (material->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == aiReturn_SUCCESS) return {diffuse.r, diffuse.g, diffuse.b};
  return glm::vec3(0.8f);
}

class SoupBuilder {
 public:
  // With `animation`, every instance and its mesh-space positions are recorded in it too.
  SoupBuilder(const std::string& path, const aiScene& ai, Scene& scene, NodeAnimation* animation)
      : path_(path), ai_(ai), scene_(scene), animation_(animation) {}

  // Appends mesh `index` as instanced by `node` (number `nodeIndex` in depth-first order) with
  // world matrix `world`.
  void append(const aiNode& node, uint32_t nodeIndex, unsigned index, const glm::dmat4& world) {
    if (index >= ai_.mNumMeshes)
      throw InputError(path_,
                       fmt::format("node '{}' refers to mesh {} of {}", node.mName.C_Str(), index, ai_.mNumMeshes));
    const aiMesh& mesh = *ai_.mMeshes[index];
    const std::string name = mesh.mName.length > 0   ? mesh.mName.C_Str()
                             : node.mName.length > 0 ? node.mName.C_Str()
                                                     : fmt::format("mesh {}", index);
    const uint64_t triangleCount = countTriangles(mesh, name);
    if (triangleCount == 0) return;
    const uint64_t base = scene_.positions.size();
    if (base + mesh.mNumVertices > std::numeric_limits<uint32_t>::max() ||
        scene_.triangles.size() + triangleCount > std::numeric_limits<uint32_t>::max())
      throw InputError(path_, "more than 2^32 - 1 vertices or triangles");

    // A mirroring transform turns the stored winding inside out; swapping two corners restores it.
    const bool mirrored = glm::determinant(world) < 0.0;
    if (animation_ != nullptr)
      animation_->instances.push_back({nodeIndex, uint32_t(base), mesh.mNumVertices, uint32_t(mirrored)});
    appendPositions(mesh, name, world);
    MeshRange range;
    range.name = name;
    range.firstTriangle = static_cast<uint32_t>(scene_.triangles.size());
    range.triangleCount = static_cast<uint32_t>(triangleCount);
    range.baseColor =
        baseColor(mesh.mMaterialIndex < ai_.mNumMaterials ? ai_.mMaterials[mesh.mMaterialIndex] : nullptr);
    scene_.meshes.push_back(std::move(range));

    auto emit = [&](const aiFace& face, uint32_t a, uint32_t b, uint32_t c) {
      const glm::uvec3 t(base + face.mIndices[a], base + face.mIndices[b], base + face.mIndices[c]);
      scene_.triangles.push_back(mirrored ? glm::uvec3(t.x, t.z, t.y) : t);
    };
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 3) {
        emit(face, 0, 1, 2);
      } else if (face.mNumIndices > 3) {
        corners_.clear();
        for (unsigned k = 0; k < face.mNumIndices; ++k) {
          const aiVector3D& p = mesh.mVertices[face.mIndices[k]];
          corners_.emplace_back(p.x, p.y, p.z);
        }
        local_.clear();
        triangulatePolygon(corners_, local_);
        for (const glm::uvec3& t : local_) emit(face, t.x, t.y, t.z);
      }
    }
  }

 private:
  // Triangles the mesh's faces make (n - 2 per face of n >= 3 corners) after checking their
  // indices; points and lines make none.
  uint64_t countTriangles(const aiMesh& mesh, const std::string& name) const {
    uint64_t count = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) continue;
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw InputError(path_, fmt::format("mesh '{}' face {} has vertex index {} out of range ({} vertices)", name,
                                              f, face.mIndices[k], mesh.mNumVertices));
      }
      count += face.mNumIndices - 2;
    }
    return count;
  }

  void appendPositions(const aiMesh& mesh, const std::string& name, const glm::dmat4& world) {
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(path_,
                         fmt::format("vertex {} of mesh '{}' is not finite ({}, {}, {})", v, name, p.x, p.y, p.z));
      const glm::vec3 local(p.x, p.y, p.z);
      scene_.positions.push_back(transformPosition(world, local));
      if (animation_ != nullptr) animation_->local.push_back(local);
    }
  }

  const std::string& path_;
  const aiScene& ai_;
  Scene& scene_;
  NodeAnimation* animation_;
  std::vector<glm::dvec3> corners_;  // of the polygon being split, reused
  std::vector<glm::uvec3> local_;    // its triangles as corner numbers
};

// The file's node hierarchy in depth-first order, children in order (an explicit stack, so that
// deep hierarchies cannot overflow), each with its parent and local transform.
std::vector<const aiNode*> flattenNodes(const aiScene& ai, NodeAnimation& animation) {
  std::vector<const aiNode*> order;
  std::vector<std::pair<const aiNode*, uint32_t>> pending{{ai.mRootNode, NodeAnimation::kNone}};
  while (!pending.empty()) {
    const auto [node, parent] = pending.back();
    pending.pop_back();
    const uint32_t index = uint32_t(order.size());
    order.push_back(node);
    animation.nodes.push_back({node->mName.C_Str(), parent, NodeAnimation::kNone, toGlm(node->mTransformation)});
    for (unsigned c = node->mNumChildren; c-- > 0;) pending.emplace_back(node->mChildren[c], index);
  }
  return order;
}

// One key list of a channel in seconds, checked; `fallback` when the channel has no key of it.
template <class Key, class AiKey, class Convert>
std::vector<Key> readKeys(const AiKey* keys, unsigned count, double ticksPerSecond, const Key& fallback,
                          Convert convert, const std::string& path, const std::string& what) {
  if (count == 0) return {fallback};
  std::vector<Key> out;
  for (unsigned k = 0; k < count; ++k) {
    Key key;
    key.seconds = keys[k].mTime / ticksPerSecond;
    key.value = convert(keys[k].mValue);
    bool finite = std::isfinite(key.seconds);
    for (int c = 0; c < key.value.length(); ++c) finite = finite && std::isfinite(key.value[c]);
    if (!finite) throw InputError(path, fmt::format("{} key {} is not finite", what, k));
    if (!out.empty() && !(key.seconds > out.back().seconds))
      throw InputError(path, fmt::format("{} key {} at {} s does not come after key {} at {} s", what, k,
                                         key.seconds, k - 1, out.back().seconds));
    out.push_back(key);
  }
  return out;
}

// The channels of every animation of the file, each on the first node (depth-first) of its name;
// a node several animations move keeps the first's.
void readChannels(const aiScene& ai, const std::string& path, NodeAnimation& animation) {
  for (unsigned a = 0; a < ai.mNumAnimations; ++a) {
    const aiAnimation& clip = *ai.mAnimations[a];
    const double ticksPerSecond = clip.mTicksPerSecond > 0.0 ? clip.mTicksPerSecond : 25.0;
    for (unsigned c = 0; c < clip.mNumChannels; ++c) {
      const aiNodeAnim& channel = *clip.mChannels[c];
      const std::string_view name = channel.mNodeName.C_Str();
      const auto node = std::find_if(animation.nodes.begin(), animation.nodes.end(),
                                     [&](const NodeAnimation::Node& n) { return n.name == name; });
      const std::string what = fmt::format("animation '{}' channel {} (node '{}')", clip.mName.C_Str(), c, name);
      if (node == animation.nodes.end()) throw InputError(path, what + " moves a node the file does not have");
      if (node->channel != NodeAnimation::kNone) continue;
      // The node's own transform stands in for a path the channel has no keys of.
      aiVector3D scaling, position;
      aiQuaternion rotation;
      aiMatrix4x4 transform;
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) transform[r][k] = ai_real(node->transform[k][r]);
      transform.Decompose(scaling, rotation, position);
      const auto vector = [](const aiVector3D& v) { return glm::dvec3(v.x, v.y, v.z); };
      const auto quaternion = [](const aiQuaternion& q) { return glm::dquat(q.w, q.x, q.y, q.z); };
      NodeAnimation::Channel keys;
      keys.translation = readKeys(channel.mPositionKeys, channel.mNumPositionKeys, ticksPerSecond,
                                  NodeAnimation::VectorKey{0.0, vector(position)}, vector, path, what + " translation");
      keys.rotation = readKeys(channel.mRotationKeys, channel.mNumRotationKeys, ticksPerSecond,
                               NodeAnimation::RotationKey{0.0, quaternion(rotation)}, quaternion, path,
                               what + " rotation");
      keys.scaling = readKeys(channel.mScalingKeys, channel.mNumScalingKeys, ticksPerSecond,
                              NodeAnimation::VectorKey{0.0, vector(scaling)}, vector, path, what + " scaling");
      for (size_t k = 0; k < keys.rotation.size(); ++k)
        if (glm::dot(keys.rotation[k].value, keys.rotation[k].value) == 0.0)
          throw InputError(path, fmt::format("{} rotation key {} is the zero quaternion", what, k));
      node->channel = uint32_t(animation.channels.size());
      animation.channels.push_back(std::move(keys));
    }
  }
}

}  // namespace

Scene importWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  // No post-processing: welding, degenerate removal and reordering would change the soup the
  // scenes' README counts, and Assimp's Triangulate drops the triangles of polygons it cannot
  // ear-clip, so polygons are split here (polygon_triangulation.hpp).
  const aiScene* ai = importer.ReadFile(path, 0);
  if (ai == nullptr) throw InputError(path, fmt::format("Assimp could not read it: {}", importer.GetErrorString()));

  Scene scene;
  scene.name = path;
  if (ai->mRootNode != nullptr) {
    // Without channels the worlds at time 0 are the file's (parent * local): the still import.
    auto animation = std::make_shared<NodeAnimation>();
    animation->source = path;
    const std::vector<const aiNode*> nodes = flattenNodes(*ai, *animation);
    readChannels(*ai, path, *animation);
    const bool animated = !animation->channels.empty();
    const std::vector<glm::dmat4> worlds = animation->worldsAt(0.0);
    SoupBuilder builder(path, *ai, scene, animated ? animation.get() : nullptr);
    for (uint32_t n = 0; n < nodes.size(); ++n)
      for (unsigned i = 0; i < nodes[n]->mNumMeshes; ++i) builder.append(*nodes[n], n, nodes[n]->mMeshes[i], worlds[n]);
    if (animated) scene.nodeAnimation = std::move(animation);
  }
  if (scene.triangles.empty()) throw InputError(path, "no triangles");
  return scene;
}

std::string assimpImporterName(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  const Assimp::Importer importer;
  const size_t index = extension.empty() ? size_t(-1) : importer.GetImporterIndex(extension.c_str());
  const aiImporterDesc* info = index == size_t(-1) ? nullptr : importer.GetImporterInfo(index);
  return info == nullptr ? "Assimp" : fmt::format("Assimp's {}", info->mName);
}

}  // namespace sombra
