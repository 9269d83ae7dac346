#include "sombra/scene/animation.hpp"

#include <cmath>
#include <numbers>

#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr double kOrbitRadius = 0.45;
constexpr double kOrbitPeriod = 4.0;
constexpr double kWaveAmplitude = 0.3;
constexpr double kWaveLength = 6.0;
constexpr double kWavePeriod = 2.0;

}  // namespace

std::string motionOfSpec(const std::string& spec) {
  const size_t colon = spec.rfind(':');
  if (colon == std::string::npos) return "";
  const std::string last = spec.substr(colon + 1);
  const std::string name = spec.substr(0, spec.find(':'));
  if ((name == "spheres" && last == "orbit") || (name == "hairball" && last == "wave")) return last;
  return "";
}

std::optional<SceneAnimation> SceneAnimation::of(const Scene& scene) {
  if (scene.nodeAnimation != nullptr) {
    if (scene.positions.size() < scene.nodeAnimation->local.size())
      throw InputError(scene.name, "has fewer positions than its node animation poses");
    SceneAnimation a;
    a.motion_ = Motion::Nodes;
    a.rest_ = scene.positions;
    a.nodes_ = scene.nodeAnimation;
    return a;
  }
  const std::string motion = motionOfSpec(scene.name);
  if (motion.empty()) return std::nullopt;
  SceneAnimation a;
  a.motion_ = motion == "orbit" ? Motion::Orbit : Motion::Wave;
  a.rest_ = scene.positions;
  a.group_.assign(scene.positions.size(), kStays);
  // Every mesh but the ground moves: a sphere as a whole, a tube vertex by vertex.
  uint32_t moving = 0;
  for (const MeshRange& mesh : scene.meshes) {
    if (mesh.name == "ground") continue;
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t)
      for (int c = 0; c < 3; ++c) a.group_[scene.triangles[t][c]] = a.motion_ == Motion::Orbit ? moving : 0;
    ++moving;
  }
  return a;
}

std::vector<glm::vec3> SceneAnimation::positionsAt(double seconds) const {
  std::vector<glm::vec3> p = rest_;
  if (motion_ == Motion::Nodes) {
    nodes_->pose(seconds, p);
    return p;
  }
  const double tau = 2.0 * std::numbers::pi;
  if (motion_ == Motion::Orbit) {
    std::vector<glm::dvec3> offsets;
    for (size_t i = 0; i < p.size(); ++i) {
      const uint32_t g = group_[i];
      if (g == kStays) continue;
      while (offsets.size() <= g) {
        const double phase = tau * std::fmod(0.618 * double(offsets.size()), 1.0);
        const double angle = tau * seconds / kOrbitPeriod + phase;
        offsets.emplace_back(kOrbitRadius * (std::cos(angle) - std::cos(phase)), 0.0,
                             kOrbitRadius * (std::sin(angle) - std::sin(phase)));
      }
      p[i] = glm::vec3(glm::dvec3(rest_[i]) + offsets[g]);
    }
    return p;
  }
  const double k = tau / kWaveLength, w = tau / kWavePeriod;
  for (size_t i = 0; i < p.size(); ++i) {
    if (group_[i] == kStays) continue;
    const double x = rest_[i].x;
    p[i].y = float(double(rest_[i].y) + kWaveAmplitude * (std::sin(k * x - w * seconds) - std::sin(k * x)));
  }
  return p;
}

}  // namespace sombra
