#pragma once
// Reads a mesh file into one world-space triangle soup: OBJ, PLY and STL with sombra's own
// readers, whose coordinates are exactly the file's numbers (correctly rounded from the text,
// or the stored binary value); every other format Assimp supports (glTF/GLB, Collada, FBX, 3DS,
// ...) with Assimp, bounded in time by a watchdog.
#include <string>

#include "sombra/scene/scene.hpp"

namespace sombra {

enum class Importer {
  Automatic,  // sombra's readers for .obj, .ply, .stl (any letter case), Assimp for the rest
  Assimp,     // Assimp for every format (to compare, or for files sombra's readers refuse)
};

struct ImportOptions {
  Importer importer = Importer::Automatic;
  // Longest time an Assimp import may take before it is stopped with an InputError; 0 runs it
  // in this process without a limit. With a limit it runs in a forked child process, so a crash
  // inside Assimp also becomes an InputError.
  double timeoutSeconds = 60.0;
};

// Returns the triangles of the file as one soup of MeshRanges, each with a name and base colour.
// Polygons of n corners become n - 2 triangles, ear-clipped when simple, else fanned
// (polygon_triangulation.hpp); points and lines are left out; nothing is welded, reordered or
// dropped, degenerate triangles included.
//  - OBJ, PLY, STL: positions are the file's vertices in order (STL: three per facet); meshes,
//    names and base colours as Assimp makes them (details in readers.hpp).
//  - Assimp: every (node, mesh) pair in depth-first node order with node transforms applied
//    (world = parent * local), so a mesh instanced by several nodes appears once per instance,
//    named after the mesh (else the node, else "mesh <index>"), with the material's base colour
//    (AI_MATKEY_BASE_COLOR, else AI_MATKEY_COLOR_DIFFUSE, else 0.8 grey); positions are the
//    meshes' vertices concatenated. A node whose transform mirrors has its triangles' winding
//    reversed so they keep facing the same side.
// The light and camera are set by setDefaultView (default_view.hpp); the name is `path`.
// Throws InputError(path, ...) when the file is missing or malformed (naming the line or byte
// offset for sombra's readers, with Assimp's message otherwise), a vertex is NaN/Inf, an index is
// out of range, there is no triangle at all, or Assimp did not return within the timeout.
Scene importScene(const std::string& path, const ImportOptions& options = {});

}  // namespace sombra
