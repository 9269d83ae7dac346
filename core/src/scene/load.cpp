#include "sombra/scene/load.hpp"

#include <filesystem>

#include "sombra/scene/import.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/scene/validate.hpp"
#include "sombra/util/error.hpp"

namespace sombra {

Scene loadScene(const std::string& spec, const ImportOptions& options) {
  Scene scene;
  if (isProceduralSpec(spec)) {
    scene = makeProceduralScene(spec);
  } else {
    std::error_code error;
    if (!std::filesystem::exists(spec, error))
      throw InputError(spec, "no such file, and not a procedural scene (" + proceduralSpecForms() + ")");
    scene = importScene(spec, options);
  }
  validateScene(scene);
  return scene;
}

}  // namespace sombra
