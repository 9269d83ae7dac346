#include "data_directory.hpp"

namespace sombra::cli {

std::filesystem::path dataDirectory() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path() / "share" / "sombra";
}

}  // namespace sombra::cli
