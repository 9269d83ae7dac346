#include "sombra/scene/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

#include "sombra/util/error.hpp"
#include "sombra/util/float_text.hpp"

namespace sombra {
namespace {

glm::vec3 catmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3, float t) {
  const float t2 = t * t, t3 = t2 * t;
  return 0.5f * ((2.0f * p1) + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                 (3.0f * p1 - p0 - 3.0f * p2 + p3) * t3);
}

// Up made orthogonal to the unit `direction`; the keyframe's own up when interpolation turned it
// parallel.
glm::vec3 orthogonalUp(const glm::vec3& direction, const glm::vec3& up, const glm::vec3& fallback) {
  for (const glm::vec3& candidate : {up, fallback, glm::vec3(0, 1, 0), glm::vec3(1, 0, 0)}) {
    const glm::vec3 u = candidate - glm::dot(candidate, direction) * direction;
    if (glm::length(u) > 1e-6f * glm::length(candidate)) return glm::normalize(u);
  }
  return glm::vec3(0, 0, 1);
}

}  // namespace

std::vector<Keyframe> loadKeyframes(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "cannot open flythrough file");
  std::vector<Keyframe> keyframes;
  std::string line;
  for (uint32_t number = 1; std::getline(file, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream in(line);
    std::vector<float> v;
    std::string token;
    while (in >> token) {
      float value = 0.0f;
      const std::string problem = parseFloat(token, value);
      if (!problem.empty()) throw InputError(path, fmt::format("line {}: '{}' {}", number, token, problem));
      v.push_back(value);
    }
    if (v.size() != 9)
      throw InputError(path, fmt::format("line {}: expected x,y,z,vx,vy,vz,ux,uy,uz (9 numbers), got {}", number, v.size()));
    const Keyframe k{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}};
    if (glm::length(k.direction) == 0.0f) throw InputError(path, fmt::format("line {}: the view vector is zero", number));
    if (glm::length(glm::cross(k.direction, k.up)) == 0.0f)
      throw InputError(path, fmt::format("line {}: the up vector is zero or parallel to the view vector", number));
    keyframes.push_back(k);
  }
  if (keyframes.empty()) throw InputError(path, "no keyframes");
  return keyframes;
}

void saveKeyframes(const std::string& path, const std::vector<Keyframe>& keyframes) {
  std::string text = "# x,y,z,vx,vy,vz,ux,uy,uz\n";
  for (const Keyframe& k : keyframes)
    text += fmt::format("{},{},{},{},{},{},{},{},{}\n", k.position.x, k.position.y, k.position.z, k.direction.x,
                        k.direction.y, k.direction.z, k.up.x, k.up.y, k.up.z);
  std::ofstream file(path, std::ios::binary);
  if (!file || !(file << text) || !file.flush()) throw InputError(path, "cannot write flythrough file");
}

std::vector<Camera> catmullRomPath(const std::vector<Keyframe>& keyframes, uint32_t frames, float fovYDegrees) {
  if (keyframes.empty() || frames == 0) throw std::invalid_argument("a path needs keyframes and frames");
  const size_t last = keyframes.size() - 1;
  std::vector<Camera> cameras(frames);
  for (uint32_t i = 0; i < frames; ++i) {
    const double s = frames == 1 ? 0.0 : double(i) * double(last) / double(frames - 1);
    const size_t j = std::min(size_t(s), last == 0 ? 0 : last - 1);
    const float t = float(s - double(j));
    const auto at = [&](ptrdiff_t k) { return keyframes[size_t(std::clamp<ptrdiff_t>(k, 0, ptrdiff_t(last)))]; };
    const Keyframe &k0 = at(ptrdiff_t(j) - 1), &k1 = at(ptrdiff_t(j)), &k2 = at(ptrdiff_t(j) + 1), &k3 = at(ptrdiff_t(j) + 2);
    Camera& c = cameras[i];
    c.fovYDegrees = fovYDegrees;
    // Exactly on a keyframe, take it as it is (no rounding of the spline's weights).
    if (t == 0.0f || last == 0) {
      c.position = k1.position;
      c.direction = glm::normalize(k1.direction);
      c.up = orthogonalUp(c.direction, k1.up, k1.up);
      continue;
    }
    if (t == 1.0f) {
      c.position = k2.position;
      c.direction = glm::normalize(k2.direction);
      c.up = orthogonalUp(c.direction, k2.up, k2.up);
      continue;
    }
    c.position = catmullRom(k0.position, k1.position, k2.position, k3.position, t);
    glm::vec3 direction = catmullRom(glm::normalize(k0.direction), glm::normalize(k1.direction),
                                     glm::normalize(k2.direction), glm::normalize(k3.direction), t);
    // Opposite neighbouring views can cancel; the nearer keyframe's view is taken then.
    if (!(glm::length(direction) > 1e-6f)) direction = t < 0.5f ? k1.direction : k2.direction;
    c.direction = glm::normalize(direction);
    c.up = orthogonalUp(c.direction, catmullRom(k0.up, k1.up, k2.up, k3.up, t), t < 0.5f ? k1.up : k2.up);
  }
  return cameras;
}

std::vector<Camera> orbitPath(const Bounds& bounds, uint32_t frames, float fovYDegrees) {
  if (bounds.empty() || frames == 0) throw std::invalid_argument("an orbit needs a non-empty box and frames");
  if (!(fovYDegrees >= 1.0f && fovYDegrees <= 170.0f)) throw std::invalid_argument("the field of view must be 1..170 degrees");
  const glm::vec3 centre = bounds.center();
  const float radius = 0.5f * std::max(bounds.diagonal(), 1e-6f);
  // The bounding sphere fits the vertical field of view at this distance.
  const float distance = radius / std::sin(glm::radians(fovYDegrees) * 0.5f);
  const float height = 0.3f * bounds.extent().y;
  const float horizontal = std::sqrt(std::max(distance * distance - height * height, 0.25f * distance * distance));
  std::vector<Camera> cameras(frames);
  for (uint32_t i = 0; i < frames; ++i) {
    const double angle = 2.0 * M_PI * double(i) / double(frames);
    Camera& c = cameras[i];
    c.position = centre + glm::vec3(horizontal * float(std::cos(angle)), height, horizontal * float(std::sin(angle)));
    c.direction = glm::normalize(centre - c.position);
    c.up = orthogonalUp(c.direction, glm::vec3(0, 1, 0), glm::vec3(1, 0, 0));
    c.fovYDegrees = fovYDegrees;
  }
  return cameras;
}

}  // namespace sombra
