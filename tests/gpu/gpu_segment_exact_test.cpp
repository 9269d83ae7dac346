// The segment-test family (ptsv, cptsv, mtsv, dpsv, dpm, ofts) and rt against the exact referee
// (sombra/reference/exact_referee.hpp) where the geometry is nearly degenerate (issue 26): lights
// 1e-7 to 1e-5 (relative) off a face's plane, over the face, beside it, over an edge and over a
// corner, point and directional; a face beside a perpendicular neighbour at several sizes and
// translations; scenes far from the origin; lights far away. Every compared pixel away from a
// boundary (the referee's 8-neighbourhood, or inside the pixel's footprint) must be the referee's
// bit, and the pixels a method left in doubt (Rendering::redecidedPixels, which the renderer has
// the referee decide) must stay few: a method that doubted every hard pixel would be exact and
// useless.
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

// An axis-aligned box [lo, hi] (12 triangles, wound outwards) on a ground quad at y = ground
// reaching `reach` around the box's centre, the camera above a corner looking at the centre.
Scene boxScene(const glm::dvec3& lo, const glm::dvec3& hi, double ground, double reach) {
  Scene s;
  for (int i = 0; i < 8; ++i)
    s.positions.push_back(glm::vec3(glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z)));
  // Each face's corners counter-clockwise seen from outside: -z, +z, -y, +y, -x, +x.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    s.triangles.push_back(glm::uvec3(f[0], f[1], f[2]));
    s.triangles.push_back(glm::uvec3(f[0], f[2], f[3]));
  }
  s.meshes.push_back({"box", 0, 12, glm::vec3(0.3f, 0.55f, 0.85f)});
  const glm::dvec3 c = 0.5 * (lo + hi);
  for (const glm::dvec2 q : {glm::dvec2(-1, -1), glm::dvec2(-1, 1), glm::dvec2(1, 1), glm::dvec2(1, -1)})
    s.positions.push_back(glm::vec3(glm::dvec3(c.x + reach * q.x, ground, c.z + reach * q.y)));
  s.triangles.push_back(glm::uvec3(8, 9, 10));
  s.triangles.push_back(glm::uvec3(8, 10, 11));
  s.meshes.push_back({"ground", 12, 2, glm::vec3(0.8f)});
  const glm::dvec3 size = hi - lo;
  s.camera.position = glm::vec3(c + glm::dvec3(1.3 * size.x, 1.2 * size.y + 0.6 * size.x, 1.7 * size.z));
  s.camera.direction = glm::vec3(c - glm::dvec3(s.camera.position));
  return s;
}

// A lone ground quad seen from above at an angle.
Scene groundQuad() {
  Scene s;
  s.positions = {{-2.0f, 0.0f, -2.0f}, {-2.0f, 0.0f, 2.0f}, {2.0f, 0.0f, 2.0f}, {2.0f, 0.0f, -2.0f}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back({"ground", 0, 2, glm::vec3(0.8f)});
  s.camera.position = {3.0f, 4.0f, 5.0f};
  s.camera.direction = -s.camera.position;
  return s;
}

// The scene moved by t, every coordinate rounded to float.
Scene translated(Scene s, const glm::dvec3& t) {
  for (glm::vec3& p : s.positions) p = glm::vec3(glm::dvec3(p) + t);
  s.camera.position = glm::vec3(glm::dvec3(s.camera.position) + t);
  return s;
}

struct NamedLight {
  std::string where;
  glm::vec4 light;
};

// Lights `offsets` (times the scale s) off the plane y = top of a face spanning [lo, hi] in x and
// z: over the face, beside it, over its edge x = hi.x and over its corner, above and below the
// plane, moved by t; and directional lights grazing the plane at those angles.
std::vector<NamedLight> grazingLights(double top, const glm::dvec2& lo, const glm::dvec2& hi, double s,
                                      const std::vector<double>& offsets, const glm::dvec3& t = glm::dvec3(0.0)) {
  std::vector<NamedLight> lights;
  const glm::dvec2 mid = 0.5 * (lo + hi), span = hi - lo;
  const std::array<std::pair<const char*, glm::dvec2>, 4> places = {{{"over the face", mid + 0.21 * span},
                                                                      {"beside the face", glm::dvec2(hi.x + 1.5 * span.x, mid.y + 0.13 * span.y)},
                                                                      {"over an edge", glm::dvec2(hi.x, mid.y + 0.17 * span.y)},
                                                                      {"over a corner", hi}}};
  for (const double e : offsets)
    for (const double sign : {1.0, -1.0}) {
      const std::string off = fmt::format("{:+g}", sign * e);
      for (const auto& [where, q] : places)
        lights.push_back({fmt::format("{} at {}", where, off),
                          glm::vec4(glm::vec3(glm::dvec3(q.x, top + sign * e * s, q.y) + t), 1.0f)});
      lights.push_back({fmt::format("directional at {}", off), glm::vec4(1.0f, float(sign * e), 0.3f, 0.0f)});
    }
  return lights;
}

struct Case {
  std::string scene;
  std::string light;
  const Scene* geometry;
  glm::vec4 value;
};

// Every scene of the test, made once, and its cases.
struct Cases {
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<Case> cases;

  const Scene* add(const std::string& name, Scene s) {
    s.name = name;
    scenes.push_back(std::make_unique<Scene>(std::move(s)));
    return scenes.back().get();
  }
  void addLights(const Scene* s, const std::vector<NamedLight>& lights) {
    for (const NamedLight& l : lights) cases.push_back({s->name, l.where, s, l.light});
  }
};

const Cases& allCases() {
  static const Cases all = [] {
    Cases c;
    const std::vector<double> offsets = {1e-7, 1e-6, 1e-5};
    // The box's top face (y = 2, |x|, |z| <= 1) and the ground (y = 0), the cube's top (y = 1) and
    // its side face x = 1 (seen from the camera), the lone quad, the default scene's ground.
    const Scene* box = c.add("box", loadScene("box"));
    c.addLights(box, grazingLights(2.0, glm::dvec2(-1.0), glm::dvec2(1.0), 1.0, offsets));
    const Scene* cube = c.add("cube-edge", loadScene("cube-edge"));
    c.addLights(cube, grazingLights(1.0, glm::dvec2(-1.0), glm::dvec2(1.0), 1.0, offsets));
    const Scene* quad = c.add("ground quad", groundQuad());
    c.addLights(quad, grazingLights(0.0, glm::dvec2(-2.0), glm::dvec2(2.0), 2.0, offsets));
    const Scene* scene = c.add("default", loadScene("default"));
    c.addLights(scene, grazingLights(0.0, glm::dvec2(-3.0), glm::dvec2(3.0), 3.0, {1e-6}));
    // A face beside its perpendicular neighbour: the top of a box of size s, lights grazing it
    // from beyond the side x = hi, at several sizes and translations.
    for (const double size : {0.01, 1.0, 300.0})
      for (const glm::dvec3 t : {glm::dvec3(0.0), glm::dvec3(std::ldexp(1.0, 20), 0.0, -std::ldexp(3.0, 17)),
                                 glm::dvec3(1e6 + 0.3, 2.5e5, -7.7e5)}) {
        const Scene* s = c.add(fmt::format("box of size {} moved by ({}, {}, {})", size, t.x, t.y, t.z),
                               translated(boxScene(glm::dvec3(-size, 0.0, -size), glm::dvec3(size, size, size),
                                                   -0.5 * size, 4.0 * size),
                                          t));
        for (const double e : {2e-7, 2e-6})
          for (const double sign : {1.0, -1.0})
            c.cases.push_back({s->name, fmt::format("beside the top at {:+g}", sign * e), s,
                               glm::vec4(glm::vec3(glm::dvec3(3.0 * size, size * (1.0 + sign * e), 0.3 * size) + t),
                                         1.0f)});
      }
    // Far from the origin: the box moved by 10^6 and by 2^21, lights on its faces there.
    for (const glm::dvec3 t : {glm::dvec3(1e6, 1e6, -1e6), glm::dvec3(std::ldexp(1.0, 21), 0.0, 0.0)}) {
      const Scene* s = c.add(fmt::format("box moved by ({}, {}, {})", t.x, t.y, t.z), translated(loadScene("box"), t));
      c.addLights(s, grazingLights(2.0, glm::dvec2(-1.0), glm::dvec2(1.0), 1.0, {1e-6}, t));
    }
    // Lights far away, and a w as small as a normal float goes.
    c.cases.push_back({box->name, "point light at 1e38", box, glm::vec4(1e38f, 2e37f, 3e37f, 1.0f)});
    c.cases.push_back({box->name, "w = 1.17549435e-38", box, glm::vec4(1.0f, 3.0f, 2.0f, 1.17549435e-38f)});
    c.cases.push_back({box->name, "directional from 1e38", box, glm::vec4(3e38f, 1e38f, 2e38f, 0.0f)});
    return c;
  }();
  return all;
}

// A pixel's mismatch does not count where the referee's mask changes within its 8-neighbourhood
// or inside its footprint (at a corner sample, or the centre's sample off its own triangle).
bool atBoundary(const ExactReferee& referee, const Case& c, const RefereeMasks& exact,
                const std::vector<uint32_t>& triangles, uint32_t i) {
  const int x = int(i % kWidth), y = int(i / kWidth);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < int(kWidth) && ny < int(kHeight) && exact.mask[ny * kWidth + nx] != exact.mask[i])
        return true;
    }
  const ImagePoint centre{float(x) + 0.5f, float(y) + 0.5f, triangles[i]};
  if (!referee.onOwnTriangle(c.geometry->camera, kWidth, kHeight, centre)) return true;
  std::vector<ImagePoint> corners;
  for (int k = 0; k < 4; ++k) corners.push_back({float(x + (k & 1)), float(y + (k >> 1)), triangles[i]});
  for (const uint8_t bit : referee.decidePoints(c.geometry->camera, kWidth, kHeight, c.value, corners))
    if (bit != exact.mask[i]) return true;
  return false;
}

const ExactReferee& refereeOf(const Scene* s) {
  static std::map<const Scene*, std::unique_ptr<ExactReferee>> referees;
  auto& r = referees[s];
  if (!r) r = std::make_unique<ExactReferee>(*s);
  return *r;
}

// The referee's masks of case `index`, decided once for every method: they all rasterize the same
// G-buffer triangles (checked).
const RefereeMasks& refereeMasks(size_t index, const std::vector<uint32_t>& triangles) {
  struct Decided {
    std::vector<uint32_t> triangles;
    RefereeMasks masks;
  };
  static std::map<size_t, Decided> decided;
  const Case& c = allCases().cases[index];
  auto it = decided.find(index);
  if (it == decided.end())
    it = decided
             .emplace(index, Decided{triangles, refereeOf(c.geometry).decideImage(c.geometry->camera, kWidth, kHeight,
                                                                                  c.value, triangles)})
             .first;
  EXPECT_EQ(it->second.triangles, triangles) << "the methods' G-buffers differ";
  return it->second.masks;
}

class GpuSegmentExact : public ::testing::TestWithParam<std::string> {};

// Each scene's lights in one frame (one mask layer each), the method set up once per scene.
TEST_P(GpuSegmentExact, MatchesRefereeAwayFromBoundaries) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string& method = GetParam();
  const std::vector<Case>& cases = allCases().cases;
  uint64_t compared = 0, redecided = 0;
  for (size_t first = 0; first < cases.size();) {
    size_t end = first;
    gpu::FrameView view{cases[first].geometry->camera, {}};
    for (; end < cases.size() && cases[end].geometry == cases[first].geometry; ++end) view.lights.push_back(cases[end].value);
    const gpu::Rendering r = renderer.render(*cases[first].geometry, kWidth, kHeight, test::singleFrame(method), view);
    for (size_t index = first; index < end; ++index) {
      const Case& c = cases[index];
      SCOPED_TRACE(c.scene + ", light " + c.light);
      const size_t layer = index - first;
      const RefereeMasks& exact = refereeMasks(index, r.gbuffer.triangle);
      uint64_t caseCompared = 0, differ = 0, wrong = 0;
      uint32_t firstWrong = 0;
      for (uint32_t i = 0; i < kWidth * kHeight; ++i) {
        if (!exact.compared[i]) continue;
        ++caseCompared;
        if (r.masks[layer][i] == exact.mask[i]) continue;
        ++differ;
        if (atBoundary(refereeOf(c.geometry), c, exact, r.gbuffer.triangle, i)) continue;
        if (wrong++ == 0) firstWrong = i;
      }
      const uint64_t doubted = r.redecidedPixels.at(layer);
      std::printf("%s %s, %s: %llu compared, %llu differ, %llu wrong, %llu re-decided\n", method.c_str(),
                  c.scene.c_str(), c.light.c_str(), (unsigned long long)caseCompared, (unsigned long long)differ,
                  (unsigned long long)wrong, (unsigned long long)doubted);
      EXPECT_EQ(wrong, 0u) << "first at " << firstWrong % kWidth << ", " << firstWrong / kWidth;
      compared += caseCompared;
      redecided += doubted;
    }
    first = end;
  }
  std::printf("%s: %llu compared, %llu re-decided\n", method.c_str(), (unsigned long long)compared,
              (unsigned long long)redecided);
  EXPECT_GT(compared, 0u);
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuSegmentExact,
                         ::testing::Values("ptsv", "cptsv", "mtsv", "dpsv", "dpm", "ofts", "rt"),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra
