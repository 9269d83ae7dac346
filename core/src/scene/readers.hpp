#pragma once
// sombra's own readers of the formats whose numbers must be exact: each parses the file's bytes
// with correctly rounded number conversion (text_scanner.hpp), so a coordinate in the scene is
// the float nearest to the decimal in the file (text) or the stored value itself (binary).
// Positions are the file's vertices in file order (STL: three per facet); every face refers to
// them directly. Each throws InputError(path, ...) naming the line (text) or byte offset (binary)
// and the problem: malformed or truncated data, a NaN/Inf coordinate, an index out of range,
// no triangle at all. None sets the light or camera.
#include <string>
#include <string_view>

#include "sombra/scene/scene.hpp"

namespace sombra {

// Wavefront OBJ: `v`, `f` (indices from 1 or negative, relative to the vertices read so far;
// v/vt/vn corners), `o`, `g`, `usemtl`, `mtllib` (Kd as base colour); other statements ignored.
// Meshes as Assimp makes them: "defaultobject" for faces before any `o` or `g`, a new mesh at
// each `o NAME` (first word) and `g NAME` (whole rest of the line) that changes the name, and
// at `usemtl` that changes the material of a mesh that has faces, named after that material.
// Base colour: the material's Kd, 0.6 grey without one (Assimp's default material).
Scene readObj(const std::string& path, std::string_view bytes);

// Stanford PLY, ASCII and binary of either endianness, any elements and property layout: x, y, z
// of `vertex` (any numeric type), faces from the list `vertex_indices` (or `vertex_index`) of
// `face` (any count and index type). One mesh "mesh 0", base colour white (Assimp's).
Scene readPly(const std::string& path, std::string_view bytes);

// STL: binary when the size is 84 + 50 x (triangle count in the header), else ASCII starting
// with `solid`. ASCII: one mesh per solid, named by its first word ("mesh <i>" without one);
// binary: one mesh "mesh 0". Base colour white, or a Materialise COLOR= header's colour.
Scene readStl(const std::string& path, std::string_view bytes);

}  // namespace sombra
