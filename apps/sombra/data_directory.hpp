#pragma once
// Where sombra's data files are: the built-in benchmark suites and the report generator, in
// share/sombra beside bin/ both in the build tree and after cmake --install.
#include <filesystem>

namespace sombra::cli {

// <directory of the running executable>/../share/sombra.
std::filesystem::path dataDirectory();

}  // namespace sombra::cli
