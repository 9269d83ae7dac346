#pragma once
// The formats that sombra has no reader of its own for, read with Assimp (import.hpp).
#include <string>

#include "sombra/scene/scene.hpp"

namespace sombra {

// The soup of every (node, mesh) pair of the file as import.hpp describes it, without the light
// and camera. Throws InputError(path, ...) when Assimp cannot read it (with Assimp's message), a
// vertex is NaN/Inf, an index is out of range, or there is no triangle at all.
Scene importWithAssimp(const std::string& path);

// The Assimp importer that claims the file's extension, e.g. "Assimp's Collada Importer", or
// "Assimp" when none does (Assimp then guesses from the content).
std::string assimpImporterName(const std::string& path);

}  // namespace sombra
