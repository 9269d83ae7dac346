#pragma once
// Options shared by the subcommands: the scene and overrides of its light and camera.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sombra/scene/import.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli {

struct ViewOptions {
  std::string light;   // "x,y,z[,w]"
  std::string camera;  // "x,y,z,vx,vy,vz[,ux,uy,uz]"
  float fov = 0.0f;    // degrees; 0 keeps the scene's
  bool ground = false; // --ground: a receiver plane under the scene (addGroundUnder)
};

void addLightOption(CLI::App& command, ViewOptions& view);
// --importer auto|assimp and --import-timeout SECONDS (0: no watchdog) for a file scene.
void addImportOptions(CLI::App& command, ImportOptions& import);
void addCameraOptions(CLI::App& command, ViewOptions& view);
// --ground: a receiver plane under the scene's bounds (sombra/scene/ground.hpp).
void addGroundOption(CLI::App& command, bool& ground);

// Applies the overrides to the scene (the ground last, under the final light); throws sombra::InputError("--light", ...) on a bad value.
void applyView(const ViewOptions& view, Scene& scene);

glm::vec4 parseLight(const std::string& text);
Camera parseCamera(const std::string& text);

// "WxH" with 1 <= W, H <= 16384; throws InputError("--size", ...) otherwise.
void parseSize(const std::string& text, uint32_t& width, uint32_t& height);
// Creates `dir` and its parents; throws InputError(dir, ...) when that fails.
void createOutputDirectory(const std::string& dir);
// Writes `text` to `path`; throws InputError(path, ...) when that fails.
void writeText(const std::string& path, const std::string& text);
// The scene's light and camera as JSON, as every report writes them.
nlohmann::json viewJson(const Scene& scene);

nlohmann::json toJson(const glm::vec3& v);
nlohmann::json toJson(const glm::vec4& v);

}  // namespace sombra::cli
