#pragma once
// Entry point for every command: a spec is either a procedural scene name (see procedural.hpp)
// or a path to a mesh file (import.hpp).
#include <string>

#include "sombra/scene/import.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

// Returns a validated scene (validate.hpp). Throws InputError naming the spec or file and the
// problem: missing file, unreadable format, empty mesh, NaN/Inf, out-of-range index, bad spec,
// an Assimp import that did not return within options.timeoutSeconds.
Scene loadScene(const std::string& spec, const ImportOptions& options = {});

}  // namespace sombra
