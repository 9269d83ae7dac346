#pragma once
// Where sombra's data files are: the built-in benchmark suites and the report generator, in
// share/sombra beside bin/ both in the build tree and after cmake --install.
#include <filesystem>

namespace sombra::cli {

// <directory of the running executable>/../share/sombra, or the directory setDataDirectory() named.
std::filesystem::path dataDirectory();
// For a process whose executable is not sombra's (the Python module runs in the interpreter's):
// the directory dataDirectory() returns from now on.
void setDataDirectory(const std::filesystem::path& directory);

}  // namespace sombra::cli
