#include "sombra/scene/import.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "assimp_import.hpp"
#include "mapped_file.hpp"
#include "readers.hpp"
#include "sombra/scene/default_view.hpp"
#include "sombra/scene/import_watchdog.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Scene readGeometry(const std::string& path, const ImportOptions& options) {
  if (options.importer == Importer::Automatic) {
    const std::string extension = lowerExtension(path);
    if (extension == ".obj") return readObj(path, MappedFile(path).bytes());
    if (extension == ".ply") return readPly(path, MappedFile(path).bytes());
    if (extension == ".stl") return readStl(path, MappedFile(path).bytes());
  }
  if (options.timeoutSeconds <= 0.0) return importWithAssimp(path);
  return importWithWatchdog(path, assimpImporterName(path), options.timeoutSeconds,
                            [&] { return importWithAssimp(path); });
}

}  // namespace

Scene importScene(const std::string& path, const ImportOptions& options) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path, "no such file");
  if (!std::filesystem::is_regular_file(path, error)) throw InputError(path, "not a regular file");
  Scene scene = readGeometry(path, options);
  scene.name = path;
  setDefaultView(scene);
  return scene;
}

}  // namespace sombra
