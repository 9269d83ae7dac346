#include "options.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "sombra/scene/ground.hpp"
#include "sombra/util/error.hpp"

namespace sombra::cli {
namespace {

std::vector<float> parseFloats(const std::string& option, const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    try {
      size_t used = 0;
      const float v = std::stof(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      values.push_back(v);
    } catch (const std::exception&) {
      throw InputError(option, "'" + item + "' is not a finite number in '" + text + "'");
    }
  }
  return values;
}

}  // namespace

glm::vec4 parseLight(const std::string& text) {
  const auto v = parseFloats("--light", text);
  if (v.size() != 3 && v.size() != 4) throw InputError("--light", "expected x,y,z[,w], got '" + text + "'");
  const glm::vec4 light(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f);
  if (light.w == 0.0f && light.x == 0.0f && light.y == 0.0f && light.z == 0.0f)
    throw InputError("--light", "a directional light (w = 0) needs a non-zero direction");
  return light;
}

Camera parseCamera(const std::string& text) {
  const auto v = parseFloats("--camera", text);
  if (v.size() != 6 && v.size() != 9)
    throw InputError("--camera", "expected x,y,z,vx,vy,vz[,ux,uy,uz], got '" + text + "'");
  Camera camera;
  camera.position = {v[0], v[1], v[2]};
  camera.direction = {v[3], v[4], v[5]};
  if (v.size() == 9) camera.up = {v[6], v[7], v[8]};
  if (glm::length(camera.direction) == 0.0f) throw InputError("--camera", "view direction is zero");
  if (glm::length(glm::cross(camera.direction, camera.up)) == 0.0f)
    throw InputError("--camera", "up vector is zero or parallel to the view direction");
  return camera;
}

void addLightOption(CLI::App& command, ViewOptions& view) {
  command.add_option("--light", view.light, "Light x,y,z[,w] (w = 0: directional, towards x,y,z)");
}

void addImportOptions(CLI::App& command, ImportOptions& import) {
  const std::map<std::string, Importer> importers{{"auto", Importer::Automatic}, {"assimp", Importer::Assimp}};
  command
      .add_option("--importer", import.importer,
                  "auto: sombra's exact readers for OBJ, PLY, STL, Assimp for the rest; assimp: Assimp for all")
      ->transform(CLI::CheckedTransformer(importers, CLI::ignore_case));
  command
      .add_option("--import-timeout", import.timeoutSeconds,
                  "Seconds an Assimp import may take before it is stopped (0: no limit)")
      ->check(CLI::Range(0.0, 1e6));
}

void addCameraOptions(CLI::App& command, ViewOptions& view) {
  command.add_option("--camera", view.camera, "Camera x,y,z,vx,vy,vz[,ux,uy,uz]: position, view direction, up");
  command.add_option("--fov", view.fov, "Vertical field of view in degrees")->check(CLI::Range(1.0f, 170.0f));
}

void addGroundOption(CLI::App& command, bool& ground) {
  command.add_flag("--ground", ground, "Add a receiver plane under the scene's bounds, so a lone model shows its shadow");
}

void applyView(const ViewOptions& view, Scene& scene) {
  if (!view.light.empty()) scene.light = parseLight(view.light);
  if (!view.camera.empty()) {
    const float fov = scene.camera.fovYDegrees;
    scene.camera = parseCamera(view.camera);
    scene.camera.fovYDegrees = fov;
  }
  if (view.fov > 0.0f) scene.camera.fovYDegrees = view.fov;
  if (view.ground) addGroundUnder(scene);
}

void parseSize(const std::string& text, uint32_t& width, uint32_t& height) {
  const size_t x = text.find('x');
  const auto number = [&](const std::string& part) -> uint32_t {
    if (part.empty() || part.size() > 5 || part.find_first_not_of("0123456789") != std::string::npos) return 0;
    return uint32_t(std::stoul(part));
  };
  width = x == std::string::npos ? 0 : number(text.substr(0, x));
  height = x == std::string::npos ? 0 : number(text.substr(x + 1));
  if (width == 0 || height == 0 || width > 16384 || height > 16384)
    throw InputError("--size", "expected WxH with 1 <= W, H <= 16384, got '" + text + "'");
}

void createOutputDirectory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir, "cannot create output directory: " + error.message());
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  if (!file.flush()) throw InputError(path, "cannot write file");
}

nlohmann::json viewJson(const Scene& scene) {
  return {{"light", toJson(scene.light)},
          {"camera",
           {{"position", toJson(scene.camera.position)},
            {"direction", toJson(scene.camera.direction)},
            {"up", toJson(scene.camera.up)},
            {"fov_y_degrees", scene.camera.fovYDegrees}}}};
}

nlohmann::json toJson(const glm::vec3& v) { return {v.x, v.y, v.z}; }
nlohmann::json toJson(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

}  // namespace sombra::cli
