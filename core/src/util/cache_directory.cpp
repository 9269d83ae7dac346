#include "sombra/util/cache_directory.hpp"

#include <cstdlib>

namespace sombra {

std::filesystem::path cacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "sombra";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".cache" / "sombra";
  return std::filesystem::temp_directory_path() / "sombra-cache";
}

}  // namespace sombra
