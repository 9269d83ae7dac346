#include "data_directory.hpp"

#include <optional>

namespace sombra::cli {
namespace {

std::optional<std::filesystem::path>& namedDirectory() {
  static std::optional<std::filesystem::path> directory;
  return directory;
}

}  // namespace

std::filesystem::path dataDirectory() {
  if (namedDirectory()) return *namedDirectory();
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path() / "share" / "sombra";
}

void setDataDirectory(const std::filesystem::path& directory) { namedDirectory() = directory; }

}  // namespace sombra::cli
