#pragma once
// Where sombra keeps files it can rebuild (octree caches): the user's cache directory, never the
// working directory.
#include <filesystem>

namespace sombra {

// $XDG_CACHE_HOME/sombra when XDG_CACHE_HOME is an absolute path, else $HOME/.cache/sombra, else
// <temp>/sombra-cache. Not created here.
std::filesystem::path cacheDirectory();

}  // namespace sombra
