#pragma once
// Reads any file format Assimp supports (OBJ, PLY, glTF/GLB, STL, FBX, 3DS, ...) into one
// world-space triangle soup.
#include <string>

#include "sombra/scene/scene.hpp"

namespace sombra {

// Returns the triangles of every (node, mesh) pair of the file, in depth-first node order, with
// node transforms applied (world = parent * local), so a mesh instanced by several nodes appears
// once per instance. Each pair becomes one MeshRange named after the mesh (else the node, else
// "mesh <index>") with the material's base colour (AI_MATKEY_BASE_COLOR, else
// AI_MATKEY_COLOR_DIFFUSE, else 0.8 grey).
// Positions are the mesh's vertices as Assimp stores them, concatenated: nothing is welded,
// reordered or dropped, degenerate triangles included (vertices used only by points or lines stay,
// unreferenced). A polygon of n corners becomes n - 2 triangles, ear-clipped when it is simple,
// else fanned (polygon_triangulation.hpp); points and lines are left out. A node whose transform
// mirrors (negative determinant) has its triangles' winding reversed so they keep facing the same
// side. The light and camera are set by setDefaultView (default_view.hpp); the name is `path`.
// Throws InputError(path, ...) when the file is missing, Assimp cannot read it (with Assimp's
// message), a vertex is NaN/Inf, an index is out of range, or there is no triangle at all.
Scene importScene(const std::string& path);

}  // namespace sombra
