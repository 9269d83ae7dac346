#include "sombra/reference/exact_referee.hpp"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "filtered_sample.hpp"
#include "sombra/image/gbuffer.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "upward_rounding.hpp"

namespace sombra {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The exact light side of every triangle for one light, each computed when first asked for (the
// same value by any thread that races to it).
class LightSides {
 public:
  LightSides(size_t triangles, const glm::vec4& light) : light_(light), sides_(new std::atomic<int8_t>[triangles]) {
    for (size_t t = 0; t < triangles; ++t) sides_[t].store(kUnknown, std::memory_order_relaxed);
  }
  // Inside a ScopedUpwardRounding.
  int of(uint32_t t, const TriangleCorners& corners) const {
    int8_t side = sides_[t].load(std::memory_order_relaxed);
    if (side == kUnknown) {
      side = int8_t(lightSideSign(corners, light_));
      sides_[t].store(side, std::memory_order_relaxed);
    }
    return side;
  }

 private:
  static constexpr int8_t kUnknown = 2;
  glm::vec4 light_;
  std::unique_ptr<std::atomic<int8_t>[]> sides_;
};

struct Verdict {
  uint8_t lit = 1;
  uint8_t compared = 0;
};

// A sample to decide: its ray's direction (computed in the caller's rounding) and triangle.
struct RaySample {
  glm::vec3 direction{0.0f};
  uint32_t triangle = GBuffer::kNoHit;
};

// The view's rays; throws std::invalid_argument for a camera they cannot be made from.
PinholeRays viewRays(const Camera& camera, uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) throw std::invalid_argument("the referee's view has no pixel");
  if (!finite(camera.position))
    throw std::invalid_argument(fmt::format("the camera position ({}, {}, {}) is not finite", camera.position.x,
                                            camera.position.y, camera.position.z));
  const PinholeRays rays(camera, width, height);
  if (!finite(rays.forward()) || !finite(rays.right()) || !finite(rays.up()) || !std::isfinite(rays.pixelScale()) ||
      !std::isfinite(rays.halfWidth()))
    throw std::invalid_argument("the camera's view directions are not finite (a zero direction, an up vector along "
                                "it, or a field of view of 180 degrees or more)");
  return rays;
}

}  // namespace

void checkRefereeLight(const glm::vec4& light) {
  const char* names[4] = {"x", "y", "z", "w"};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(light[i]))
      throw std::invalid_argument(fmt::format("the light's {} component ({}) is not a finite number", names[i], light[i]));
    if (std::fpclassify(light[i]) == FP_SUBNORMAL)
      throw std::invalid_argument(fmt::format(
          "the light's {} component ({:g}) underflows float: it is below the smallest normal float, 1.17549435e-38",
          names[i], light[i]));
  }
  if (light.w < 0.0f) throw std::invalid_argument(fmt::format("the light's w ({}) is negative", light.w));
  if (light.w == 0.0f && light.x == 0.0f && light.y == 0.0f && light.z == 0.0f)
    throw std::invalid_argument("the directional light (w = 0) has no direction");
}

struct ExactReferee::Impl {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;

  TriangleCorners corners(uint32_t t) const {
    const glm::uvec3& i = triangles[t];
    return {positions[i.x], positions[i.y], positions[i.z]};
  }

  void checkTriangle(uint32_t t) const {
    if (t != GBuffer::kNoHit && t >= triangles.size())
      throw std::invalid_argument(fmt::format("the referee was given triangle {} of a scene with {}", t, triangles.size()));
  }

  // The verdict of one sample; runs in the caller's rounding mode, switching for its predicates.
  Verdict decide(const glm::vec3& camera, const RaySample& r, const glm::vec4& light, const LightSides& sides) const {
    Verdict v;
    if (r.triangle == GBuffer::kNoHit) return v;
    const ScopedUpwardRounding upward;
    const FilteredSample sample(camera, r.direction, corners(r.triangle), light);
    if (!sample.defined()) return v;
    v.compared = sample.compared();
    for (uint32_t t = 0; t < triangles.size(); ++t) {
      if (t == r.triangle) continue;
      const TriangleCorners c = corners(t);
      if (sample.occludedBy(c, sides.of(t, c))) {
        v.lit = 0;
        break;
      }
    }
    return v;
  }

  // Verdicts of `samples`: what `assign(i, verdict)` receives for samples[i].
  template <class Assign>
  void decideAll(const glm::vec3& camera, const std::vector<RaySample>& samples, const glm::vec4& light,
                 const Assign& assign) const {
    const LightSides sides(triangles.size(), light);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 64), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t i = range.begin(); i != range.end(); ++i) assign(i, decide(camera, samples[i], light, sides));
    });
  }
};

ExactReferee::ExactReferee(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  for (size_t i = 0; i < scene.positions.size(); ++i)
    if (!finite(scene.positions[i]))
      throw std::invalid_argument(fmt::format("the referee's scene has a position {} that is not finite", i));
  for (size_t t = 0; t < scene.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (scene.triangles[t][k] >= scene.positions.size())
        throw std::invalid_argument(fmt::format("the referee's scene has triangle {} with corner index {} of {}", t,
                                                scene.triangles[t][k], scene.positions.size()));
  impl_->positions = scene.positions;
  impl_->triangles = scene.triangles;
}

ExactReferee::~ExactReferee() = default;

uint32_t ExactReferee::triangleCount() const { return uint32_t(impl_->triangles.size()); }

RefereeMasks ExactReferee::decideImage(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                                       const std::vector<uint32_t>& triangles) const {
  std::vector<uint32_t> all(triangles.size());
  for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  return decidePixels(camera, width, height, light, triangles, all);
}

RefereeMasks ExactReferee::decidePixels(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                                        const std::vector<uint32_t>& triangles,
                                        const std::vector<uint32_t>& pixels) const {
  checkRefereeLight(light);
  const PinholeRays rays = viewRays(camera, width, height);
  if (triangles.size() != size_t(width) * height)
    throw std::invalid_argument(fmt::format("the referee was given {} triangle IDs for a {}x{} view", triangles.size(),
                                            width, height));
  std::vector<RaySample> samples(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    if (pixels[i] >= triangles.size())
      throw std::invalid_argument(fmt::format("the referee was given pixel {} of a {}x{} view", pixels[i], width, height));
    const uint32_t x = pixels[i] % width, y = pixels[i] / width;
    samples[i] = {rays.direction(float(x) + 0.5f, float(y) + 0.5f), triangles[pixels[i]]};
    impl_->checkTriangle(samples[i].triangle);
    if (!finite(samples[i].direction))
      throw std::invalid_argument(fmt::format("the ray of pixel ({}, {}) is not finite", x, y));
  }
  RefereeMasks masks;
  masks.mask.resize(pixels.size());
  masks.compared.resize(pixels.size());
  impl_->decideAll(camera.position, samples, light, [&](size_t i, const Verdict& v) {
    masks.mask[i] = v.lit;
    masks.compared[i] = v.compared;
  });
  return masks;
}

std::vector<uint8_t> ExactReferee::decidePoints(const Camera& camera, uint32_t width, uint32_t height,
                                                const glm::vec4& light, const std::vector<ImagePoint>& points) const {
  checkRefereeLight(light);
  const PinholeRays rays = viewRays(camera, width, height);
  std::vector<RaySample> samples(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    samples[i] = {rays.direction(points[i].x, points[i].y), points[i].triangle};
    impl_->checkTriangle(samples[i].triangle);
    if (!finite(samples[i].direction))
      throw std::invalid_argument(fmt::format("the ray through image point ({}, {}) is not finite", points[i].x,
                                              points[i].y));
  }
  std::vector<uint8_t> mask(points.size());
  impl_->decideAll(camera.position, samples, light, [&](size_t i, const Verdict& v) { mask[i] = v.lit; });
  return mask;
}

bool ExactReferee::onOwnTriangle(const Camera& camera, uint32_t width, uint32_t height, const ImagePoint& point) const {
  const PinholeRays rays = viewRays(camera, width, height);
  impl_->checkTriangle(point.triangle);
  if (point.triangle == GBuffer::kNoHit) return false;
  const glm::vec3 direction = rays.direction(point.x, point.y);
  if (!finite(direction))
    throw std::invalid_argument(fmt::format("the ray through image point ({}, {}) is not finite", point.x, point.y));
  const ScopedUpwardRounding upward;
  // The light plays no part in this test; any valid one completes the sample.
  const FilteredSample sample(camera.position, direction, impl_->corners(point.triangle), glm::vec4(0, 0, 1, 0));
  return sample.defined() && sample.onOwnTriangle();
}

}  // namespace sombra
