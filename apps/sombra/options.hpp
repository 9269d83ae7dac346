#pragma once
// Options shared by the subcommands: the scene and overrides of its light and camera.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sombra/scene/animation.hpp"
#include "sombra/scene/import.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli {

struct ViewOptions {
  std::vector<std::string> lights;  // "x,y,z[,w]" each (--light, repeatable)
  std::string lightsFile;           // --lights: one x,y,z[,w] per line
  std::string camera;  // "x,y,z,vx,vy,vz[,ux,uy,uz]"
  float fov = 0.0f;    // degrees; 0 keeps the scene's
  bool ground = false; // --ground: a receiver plane under the scene (addGroundUnder)
  double time = 0.0;   // --time: seconds into an animated scene's motion (sombra/scene/animation.hpp)
};

// --light (repeatable) and --lights FILE; with neither the scene's own light is the only one.
void addLightOption(CLI::App& command, ViewOptions& view);
// --importer auto|assimp and --import-timeout SECONDS (0: no watchdog) for a file scene.
void addImportOptions(CLI::App& command, ImportOptions& import);
void addCameraOptions(CLI::App& command, ViewOptions& view);
// --time SECONDS: an animated scene (spheres:NxM:orbit, hairball:N:wave, a file with node
// animation) at that time.
void addTimeOption(CLI::App& command, ViewOptions& view);
// The scene's motion (SceneAnimation::of); throws InputError("--time", ...) for a scene without.
SceneAnimation motionOf(const Scene& scene);
// --ground: a receiver plane under the scene's bounds (sombra/scene/ground.hpp).
void addGroundOption(CLI::App& command, bool& ground);

// Applies the overrides to the scene (its positions at --time first, the ground last) and returns the view's lights: those of
// --light in their order, then those of --lights, or scene.light when neither is given;
// scene.light becomes the first. Throws sombra::InputError("--light", ...) or InputError(FILE, "line N: ...") on a bad
// value or an unreadable file, InputError("--time", ...) for a time other than 0 on a scene without
// motion.
std::vector<glm::vec4> applyView(const ViewOptions& view, Scene& scene);
// For commands about one light: as applyView, but more than one light is an InputError naming
// `command`.
void applySingleLightView(const ViewOptions& view, Scene& scene, const std::string& command);

glm::vec4 parseLight(const std::string& text);
// The lights of a --lights file: one x,y,z[,w] per line (w = 1 when left out); blank lines and
// lines starting with '#' are skipped. Throws InputError(path, ...) naming the line, or when the
// file cannot be read or holds no light.
std::vector<glm::vec4> loadLights(const std::string& path);
Camera parseCamera(const std::string& text);

// "WxH" with 1 <= W, H <= 16384; throws InputError("--size", ...) otherwise.
void parseSize(const std::string& text, uint32_t& width, uint32_t& height);
// Creates `dir` and its parents; throws InputError(dir, ...) when that fails.
void createOutputDirectory(const std::string& dir);
// Writes `text` to `path`; throws InputError(path, ...) when that fails.
void writeText(const std::string& path, const std::string& text);
// The lights and the scene's camera as JSON, as every report writes them: "light" (the first)
// and "lights" (all of them).
nlohmann::json viewJson(const Scene& scene, const std::vector<glm::vec4>& lights);

nlohmann::json toJson(const glm::vec3& v);
nlohmann::json toJson(const glm::vec4& v);

}  // namespace sombra::cli
