#include "options.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "sombra/scene/animation.hpp"
#include "sombra/scene/ground.hpp"
#include "sombra/util/error.hpp"
#include "sombra/util/float_text.hpp"

namespace sombra::cli {
namespace {

std::vector<float> parseFloats(const std::string& option, const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    float v = 0.0f;
    const std::string problem = parseFloat(item, v);
    if (!problem.empty()) throw InputError(option, fmt::format("'{}' {} in '{}'", item, problem, text));
    values.push_back(v);
  }
  return values;
}

glm::vec4 parseLight(const std::string& text, const std::string& where) {
  const auto v = parseFloats(where, text);
  if (v.size() != 3 && v.size() != 4) throw InputError(where, "expected x,y,z[,w], got '" + text + "'");
  const glm::vec4 light(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f);
  if (light.w < 0.0f) throw InputError(where, "w must be >= 0 (w < 0 names the same light as -x,-y,-z,-w)");
  if (light.w == 0.0f && light.x == 0.0f && light.y == 0.0f && light.z == 0.0f)
    throw InputError(where, "a directional light (w = 0) needs a non-zero direction");
  return light;
}

}  // namespace

glm::vec4 parseLight(const std::string& text) { return parseLight(text, "--light"); }

std::vector<glm::vec4> loadLights(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "cannot read the lights file");
  std::vector<glm::vec4> lights;
  std::string line;
  for (uint32_t number = 1; std::getline(file, line); ++number) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const size_t last = line.find_last_not_of(" \t\r");
    lights.push_back(parseLight(line.substr(first, last - first + 1), fmt::format("{}: line {}", path, number)));
  }
  if (lights.empty()) throw InputError(path, "the lights file holds no light");
  return lights;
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
  command
      .add_option("--light", view.lights,
                  "Light x,y,z[,w] (w = 0: directional, towards x,y,z); repeat it for several lights, each with its own mask")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command.add_option("--lights", view.lightsFile, "File of lights, one x,y,z[,w] per line, after those of --light");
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

void addTimeOption(CLI::App& command, ViewOptions& view) {
  command.add_option("--time", view.time, "Seconds into an animated scene's motion (spheres:NxM:orbit, hairball:N:wave, a file's node animation)")
      ->check(CLI::Range(-1e6, 1e6))
      ->capture_default_str();
}

void addGroundOption(CLI::App& command, bool& ground) {
  command.add_flag("--ground", ground, "Add a receiver plane under the scene's bounds, so a lone model shows its shadow");
}

SceneAnimation motionOf(const Scene& scene) {
  std::optional<SceneAnimation> animation = SceneAnimation::of(scene);
  if (!animation)
    throw InputError("--time", fmt::format("scene {} has no motion (animated scenes: spheres:NxM:orbit, "
                                           "hairball:N:wave, a file with node animation)", scene.name));
  return std::move(*animation);
}

std::vector<glm::vec4> applyView(const ViewOptions& view, Scene& scene) {
  if (view.time != 0.0) scene.positions = motionOf(scene).positionsAt(view.time);
  std::vector<glm::vec4> lights;
  for (const std::string& light : view.lights) lights.push_back(parseLight(light));
  if (!view.lightsFile.empty())
    for (const glm::vec4& light : loadLights(view.lightsFile)) lights.push_back(light);
  if (lights.empty())
    lights.push_back(scene.light);
  else
    scene.light = lights.front();
  if (!view.camera.empty()) {
    const float fov = scene.camera.fovYDegrees;
    scene.camera = parseCamera(view.camera);
    scene.camera.fovYDegrees = fov;
  }
  if (view.fov > 0.0f) scene.camera.fovYDegrees = view.fov;
  if (view.ground) addGroundUnder(scene);
  return lights;
}

void applySingleLightView(const ViewOptions& view, Scene& scene, const std::string& command) {
  const size_t lights = applyView(view, scene).size();
  if (lights > 1) throw InputError("--light", fmt::format("{} takes one light, {} were given", command, lights));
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

nlohmann::json viewJson(const Scene& scene, const std::vector<glm::vec4>& lights) {
  nlohmann::json all = nlohmann::json::array();
  for (const glm::vec4& light : lights) all.push_back(toJson(light));
  return {{"light", toJson(lights.front())},
          {"lights", all},
          {"camera",
           {{"position", toJson(scene.camera.position)},
            {"direction", toJson(scene.camera.direction)},
            {"up", toJson(scene.camera.up)},
            {"fov_y_degrees", scene.camera.fovYDegrees}}}};
}

nlohmann::json toJson(const glm::vec3& v) { return {v.x, v.y, v.z}; }
nlohmann::json toJson(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

}  // namespace sombra::cli
