#pragma once
// sombra compare's work without its files and table: every method's masks against the exact
// reference traced from that method's own G-buffer, as the report compare.json holds.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "method_runner.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli {

// What compare shows of one method, per light in the order of the lights.
struct MethodImages {
  Image shaded;
  std::vector<Image> masks;        // maskImage()
  std::vector<Image> differences;  // red: missing shadow, green: extra shadow
};

// Called after each method with its name, its entry in the report's "methods" and its images.
using MethodCompared = std::function<void(const std::string& method, const nlohmann::json& entry, const MethodImages&)>;

// `scene` seen from its camera with `lights` (applyView's), every one of `methods` rendered by
// `runner` (made from `settings` for them) at width x height. Returns compare.json's report.
nlohmann::json compareMethods(const Scene& scene, const std::vector<glm::vec4>& lights,
                              const std::vector<std::string>& methods, const MethodSettings& settings,
                              MethodRunner& runner, uint32_t width, uint32_t height,
                              const MethodCompared& compared = {});

}  // namespace sombra::cli
