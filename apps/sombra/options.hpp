#pragma once
// Options shared by the subcommands: the scene and overrides of its light and camera.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra::cli {

struct ViewOptions {
  std::string light;   // "x,y,z[,w]"
  std::string camera;  // "x,y,z,vx,vy,vz[,ux,uy,uz]"
  float fov = 0.0f;    // degrees; 0 keeps the scene's
};

void addLightOption(CLI::App& command, ViewOptions& view);
void addCameraOptions(CLI::App& command, ViewOptions& view);

// Applies the overrides to the scene; throws sombra::InputError("--light", ...) on a bad value.
void applyView(const ViewOptions& view, Scene& scene);

glm::vec4 parseLight(const std::string& text);
Camera parseCamera(const std::string& text);

nlohmann::json toJson(const glm::vec3& v);
nlohmann::json toJson(const glm::vec4& v);

}  // namespace sombra::cli
