#pragma once
// Builds the Scene of one of sombra's own file readers (OBJ, PLY, STL): meshes in file order,
// positions as read, polygons split into n - 2 triangles as import.hpp describes.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "sombra/scene/scene.hpp"

namespace sombra {

class SoupAssembler {
 public:
  // `path` names the file in errors; the scene is built in `scene`, whose name becomes `path`.
  SoupAssembler(const std::string& path, Scene& scene);

  // Starts a mesh; following triangles and polygons belong to it. A mesh that gets none is
  // dropped, so a reader may begin meshes freely (an OBJ group without faces).
  void beginMesh(std::string name, const glm::vec3& baseColor);
  // The mesh being filled (the one beginMesh started last); there must be one.
  MeshRange& currentMesh() { return scene_.meshes.back(); }

  // Corners are indices into scene.positions, checked by the reader.
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    scene_.triangles.emplace_back(a, b, c);
    ++scene_.meshes.back().triangleCount;
  }
  // A face of n corners: nothing for n < 3 (points and lines), else n - 2 triangles.
  void polygon(const std::vector<uint32_t>& corners);

  // Drops a last empty mesh; throws InputError(path, "no triangles") when there is no triangle at
  // all, or when there are more than 2^32 - 1.
  void finish();

 private:
  const std::string& path_;
  Scene& scene_;
  std::vector<glm::dvec3> points_;  // of the polygon being split, reused
  std::vector<glm::uvec3> local_;   // its triangles as corner numbers
};

}  // namespace sombra
