#include "assimp_import.hpp"

#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

#include "polygon_triangulation.hpp"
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
  SoupBuilder(const std::string& path, const aiScene& ai, Scene& scene) : path_(path), ai_(ai), scene_(scene) {}

  // Appends mesh `index` as instanced by `node` with world matrix `world`.
  void append(const aiNode& node, unsigned index, const glm::dmat4& world) {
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

    appendPositions(mesh, name, world);
    MeshRange range;
    range.name = name;
    range.firstTriangle = static_cast<uint32_t>(scene_.triangles.size());
    range.triangleCount = static_cast<uint32_t>(triangleCount);
    range.baseColor =
        baseColor(mesh.mMaterialIndex < ai_.mNumMaterials ? ai_.mMaterials[mesh.mMaterialIndex] : nullptr);
    scene_.meshes.push_back(std::move(range));

    // A mirroring transform turns the stored winding inside out; swapping two corners restores it.
    const bool mirrored = glm::determinant(world) < 0.0;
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
    const bool identity = world == glm::dmat4(1.0);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(path_,
                         fmt::format("vertex {} of mesh '{}' is not finite ({}, {}, {})", v, name, p.x, p.y, p.z));
      // Untransformed positions are copied bit for bit (multiplying by 1 and adding 0 would turn -0 into +0).
      if (identity) {
        scene_.positions.emplace_back(p.x, p.y, p.z);
      } else {
        scene_.positions.emplace_back(world * glm::dvec4(p.x, p.y, p.z, 1.0));
      }
    }
  }

  const std::string& path_;
  const aiScene& ai_;
  Scene& scene_;
  std::vector<glm::dvec3> corners_;  // of the polygon being split, reused
  std::vector<glm::uvec3> local_;    // its triangles as corner numbers
};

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
    SoupBuilder builder(path, *ai, scene);
    // Depth-first, children in order; an explicit stack so that deep hierarchies cannot overflow.
    std::vector<std::pair<const aiNode*, glm::dmat4>> pending{{ai->mRootNode, glm::dmat4(1.0)}};
    while (!pending.empty()) {
      const auto [node, parent] = pending.back();
      pending.pop_back();
      const glm::dmat4 world = parent * toGlm(node->mTransformation);
      for (unsigned i = 0; i < node->mNumMeshes; ++i) builder.append(*node, node->mMeshes[i], world);
      for (unsigned c = node->mNumChildren; c-- > 0;) pending.emplace_back(node->mChildren[c], world);
    }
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
