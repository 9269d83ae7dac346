// Closed parts (topology/closed_parts.hpp): the exact referee's bits with the triangles a light
// drops removed equal its bits with all triangles, on samples on and off the parts (spheres,
// boxes, tori, parts turned inside out, nested, pinched at a vertex, a hair apart; lights outside,
// inside, on a face's plane and a hair off it, directional). And for each proof condition a part
// that lacks it, where the rule applied without the proof changes bits, and the analysis refuses.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include "reference/hand_scenes.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/topology/closed_parts.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;
constexpr float kPi = 3.14159265358979f;

uint32_t addMesh(Scene& scene, const char* name, const std::vector<glm::vec3>& positions,
                 const std::vector<glm::uvec3>& triangles, bool flip = false) {
  const auto base = uint32_t(scene.positions.size());
  const auto first = uint32_t(scene.triangles.size());
  scene.positions.insert(scene.positions.end(), positions.begin(), positions.end());
  for (glm::uvec3 t : triangles) {
    if (flip) std::swap(t[1], t[2]);
    scene.triangles.push_back(t + base);
  }
  scene.meshes.push_back({name, first, uint32_t(triangles.size()), glm::vec3(0.8f)});
  return first;
}

// UV sphere with single poles, wound outwards: segments longitudes, segments / 2 rings.
void addSphere(Scene& scene, glm::vec3 centre, float radius, uint32_t segments, bool flip = false) {
  std::vector<glm::vec3> p{centre + glm::vec3(0, radius, 0), centre - glm::vec3(0, radius, 0)};
  const uint32_t rings = segments / 2 - 1;
  for (uint32_t i = 1; i <= rings; ++i)
    for (uint32_t j = 0; j < segments; ++j) {
      const float theta = kPi * float(i) / float(rings + 1), phi = 2.0f * kPi * float(j) / float(segments);
      p.push_back(centre + radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                              std::sin(theta) * std::sin(phi)));
    }
  auto at = [&](uint32_t ring, uint32_t j) { return 2 + ring * segments + j % segments; };
  std::vector<glm::uvec3> t;
  for (uint32_t j = 0; j < segments; ++j) {
    t.push_back({0, at(0, j + 1), at(0, j)});
    t.push_back({1, at(rings - 1, j), at(rings - 1, j + 1)});
    for (uint32_t i = 0; i + 1 < rings; ++i) {
      t.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  addMesh(scene, "sphere", p, t, flip);
}

std::vector<glm::vec3> boxCorners(glm::vec3 lo, glm::vec3 hi) {
  std::vector<glm::vec3> p;
  for (uint32_t i = 0; i < 8; ++i) p.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  return p;
}

// The box's faces wound outwards, -x +x -y +y -z +z, two triangles each.
std::vector<glm::uvec3> boxTriangles() {
  const uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<glm::uvec3> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

void addBox(Scene& scene, glm::vec3 lo, glm::vec3 hi, bool flip = false) {
  addMesh(scene, "box", boxCorners(lo, hi), boxTriangles(), flip);
}

void addTorus(Scene& scene, glm::vec3 centre, float major, float minor, uint32_t around, uint32_t tube) {
  std::vector<glm::vec3> p;
  for (uint32_t i = 0; i < around; ++i)
    for (uint32_t j = 0; j < tube; ++j) {
      const float u = 2.0f * kPi * float(i) / float(around), v = 2.0f * kPi * float(j) / float(tube);
      const float rho = major + minor * std::cos(v);
      p.push_back(centre + glm::vec3(rho * std::cos(u), minor * std::sin(v), rho * std::sin(u)));
    }
  std::vector<glm::uvec3> t;
  for (uint32_t i = 0; i < around; ++i)
    for (uint32_t j = 0; j < tube; ++j) {
      const uint32_t a = i * tube + j, b = (i + 1) % around * tube + j, c = (i + 1) % around * tube + (j + 1) % tube,
                     d = i * tube + (j + 1) % tube;
      t.push_back({a, c, b});
      t.push_back({a, d, c});
    }
  addMesh(scene, "torus", p, t);
}

void addGround(Scene& scene, float y, float half) {
  test::addQuad(scene, "ground", {-half, y, -half}, {-half, y, half}, {half, y, half}, {half, y, -half});
}

// Image points whose samples lie on the planes of the scene's triangles: in them and beyond
// their edges, for up to `triangleCount` triangles.
std::vector<ImagePoint> samplePoints(const Scene& scene, uint32_t triangleCount, uint32_t seed) {
  const PinholeRays rays(scene.camera, kWidth, kHeight);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<uint32_t> chosen(scene.triangles.size());
  for (uint32_t i = 0; i < chosen.size(); ++i) chosen[i] = i;
  std::shuffle(chosen.begin(), chosen.end(), rng);
  chosen.resize(std::min<size_t>(chosen.size(), triangleCount));
  std::vector<ImagePoint> points;
  for (uint32_t k : chosen) {
    const glm::uvec3& t = scene.triangles[k];
    for (int s = 0; s < 6; ++s) {
      const float spread = s < 4 ? 1.0f : 2.5f;
      float u = unit(rng) * spread, v = unit(rng) * spread;
      if (s < 4 && u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
      if (s >= 4) u -= 0.75f, v -= 0.75f;
      const glm::vec3 q = scene.positions[t[0]] + u * (scene.positions[t[1]] - scene.positions[t[0]]) +
                          v * (scene.positions[t[2]] - scene.positions[t[0]]);
      const glm::vec3 d = q - rays.origin();
      const float along = glm::dot(d, rays.forward());
      if (!(along > 1e-3f)) continue;
      points.push_back({(glm::dot(d, rays.right()) / along + rays.halfWidth()) / rays.pixelScale(),
                        (rays.halfHeight() - glm::dot(d, rays.up()) / along) / rays.pixelScale(), k});
    }
  }
  return points;
}

// The referee's bits with the triangles `dropped` marks removed: a sample on a dropped triangle's
// plane keeps that triangle as its own (it is never its own occluder).
std::vector<uint8_t> bitsWithout(const Scene& scene, const std::vector<uint8_t>& dropped, const glm::vec4& light,
                                 const std::vector<ImagePoint>& points) {
  Scene kept = scene;
  kept.triangles.clear();
  std::vector<uint32_t> index(scene.triangles.size());
  for (uint32_t t = 0; t < scene.triangles.size(); ++t)
    if (!dropped[t]) {
      index[t] = uint32_t(kept.triangles.size());
      kept.triangles.push_back(scene.triangles[t]);
    }
  kept.meshes = {{"kept", 0, uint32_t(kept.triangles.size()), glm::vec3(0.8f)}};
  std::map<uint32_t, std::vector<size_t>> byOwn;  // dropped triangle -> its samples
  std::vector<size_t> onKept;
  for (size_t i = 0; i < points.size(); ++i) (dropped[points[i].triangle] ? byOwn[points[i].triangle] : onKept).push_back(i);
  std::vector<uint8_t> bits(points.size());
  auto decide = [&](const Scene& s, const std::vector<size_t>& which, uint32_t own) {
    std::vector<ImagePoint> subset;
    for (size_t i : which) subset.push_back({points[i].x, points[i].y, own == ~0u ? index[points[i].triangle] : own});
    const std::vector<uint8_t> b = ExactReferee(s).decidePoints(s.camera, kWidth, kHeight, light, subset);
    for (size_t n = 0; n < which.size(); ++n) bits[which[n]] = b[n];
  };
  decide(kept, onKept, ~0u);
  for (const auto& [own, which] : byOwn) {
    Scene withOwn = kept;
    withOwn.triangles.push_back(scene.triangles[own]);
    decide(withOwn, which, uint32_t(withOwn.triangles.size() - 1));
  }
  return bits;
}

uint64_t differences(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  uint64_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

std::string lightText(const glm::vec4& l) {
  char text[128];
  std::snprintf(text, sizeof text, "(%.9g, %.9g, %.9g, %.9g)", l.x, l.y, l.z, l.w);
  return text;
}

// Asserts for each light that dropping changes none of the referee's bits on the samples;
// returns the triangles dropped over all lights.
uint64_t expectDroppingExact(const Scene& scene, const ClosedParts& parts, const std::vector<glm::vec4>& lights,
                             uint32_t sampledTriangles = 80) {
  const ExactReferee referee(scene);
  uint64_t droppedTotal = 0;
  for (size_t l = 0; l < lights.size(); ++l) {
    const std::vector<ImagePoint> points = samplePoints(scene, sampledTriangles, 1000 + uint32_t(l));
    const std::vector<uint8_t> dropped = parts.dropped(lights[l]);
    droppedTotal += uint64_t(std::count(dropped.begin(), dropped.end(), uint8_t(1)));
    const auto all = referee.decidePoints(scene.camera, kWidth, kHeight, lights[l], points);
    EXPECT_EQ(differences(all, bitsWithout(scene, dropped, lights[l], points)), 0u)
        << scene.name << ", light " << lightText(lights[l]) << ", " << points.size() << " samples";
  }
  return droppedTotal;
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// The rule applied without the analysis: of the triangles [first, first + count), those facing
// the point light (exact) the wrong way for `keep`.
std::vector<uint8_t> naiveDropped(const Scene& scene, uint32_t first, uint32_t count, const glm::vec3& light,
                                  ClosedPartKeep keep) {
  std::vector<uint8_t> dropped(scene.triangles.size(), 0);
  auto point = [](glm::vec3 v) { return Kernel::Point_3(v.x, v.y, v.z); };
  for (uint32_t t = first; t < first + count; ++t) {
    const glm::uvec3& tri = scene.triangles[t];
    const CGAL::Orientation o = CGAL::orientation(point(scene.positions[tri[0]]), point(scene.positions[tri[1]]),
                                                  point(scene.positions[tri[2]]), point(light));
    dropped[t] = keep == ClosedPartKeep::lightFacing ? o == CGAL::NEGATIVE : o == CGAL::POSITIVE;
  }
  return dropped;
}

// Differences between all triangles and the naive rule over the lights.
uint64_t naiveDifferences(const Scene& scene, uint32_t first, uint32_t count, const std::vector<glm::vec3>& lights,
                          ClosedPartKeep keep) {
  const ExactReferee referee(scene);
  uint64_t n = 0;
  for (size_t l = 0; l < lights.size(); ++l) {
    const glm::vec4 light(lights[l], 1.0f);
    const std::vector<ImagePoint> points = samplePoints(scene, 200, 2000 + uint32_t(l));
    n += differences(referee.decidePoints(scene.camera, kWidth, kHeight, light, points),
                     bitsWithout(scene, naiveDropped(scene, first, count, lights[l], keep), light, points));
  }
  return n;
}

Scene framed(Scene scene, const char* name, glm::vec3 camera, glm::vec3 target) {
  scene.name = name;
  scene.camera = test::lookingAt(camera, target);
  return scene;
}

TEST(ClosedParts, SpheresBoxTorusAndGroundDropExactly) {
  Scene scene;
  addSphere(scene, {-2.5f, 1.5f, 0.0f}, 1.0f, 8);
  addSphere(scene, {0.0f, 1.2f, 2.0f}, 0.7f, 10);
  addBox(scene, {1.0f, 0.5f, -1.0f}, {2.0f, 1.5f, 0.5f});
  addTorus(scene, {0.0f, 1.0f, -2.5f}, 1.0f, 0.35f, 8, 6);
  addGround(scene, 0.0f, 6.0f);
  scene = framed(scene, "spheres-box-torus", {4.0f, 6.0f, 7.0f}, {0.0f, 1.0f, 0.0f});
  const ClosedParts parts(scene);
  ASSERT_EQ(parts.parts().size(), 5u);
  for (uint32_t p = 0; p < 4; ++p) {
    EXPECT_EQ(parts.parts()[p].status, ClosedPartStatus::eligible) << p;
    EXPECT_EQ(parts.parts()[p].orientation, 1) << p;
  }
  EXPECT_EQ(parts.parts()[4].status, ClosedPartStatus::openEdge);
  EXPECT_EQ(parts.eligibleTriangleCount(), scene.triangles.size() - 2);

  const float boxFace = 2.0f;  // the box's +x face
  const std::vector<glm::vec4> lights = {
      {1.0f, 8.0f, 3.0f, 1.0f},                               // outside, above
      {-2.5f, 1.5f, 0.1f, 1.0f},                              // inside the first sphere
      {1.5f, 1.0f, -0.25f, 1.0f},                             // inside the box
      {1.0f, 1.0f, -2.5f, 1.0f},                              // inside the torus' tube
      {0.0f, 1.0f, -2.5f, 1.0f},                              // in the torus' hole
      {boxFace, 4.0f, 0.0f, 1.0f},                            // in the plane of the box's +x face
      {std::nextafter(boxFace, 3.0f), 4.0f, 0.0f, 1.0f},      // a hair outside it
      {std::nextafter(boxFace, 0.0f), 1.0f, 0.0f, 1.0f},      // a hair inside the box
      {0.3f, 1.0f, 0.4f, 0.0f},                               // directional
      {2.0f, 1.5f, 0.5f, 1.0f},                               // on a corner of the box
      {6.0f, 16.0f, 2.0f, 2.0f},                              // w = 2
  };
  EXPECT_GT(expectDroppingExact(scene, parts, lights), 0u);

  const auto inPlane = parts.keep(lights[5]);
  EXPECT_EQ(inPlane[2], ClosedPartKeep::all);
  EXPECT_EQ(inPlane[0], ClosedPartKeep::lightFacing);
  EXPECT_EQ(parts.keep(lights[6])[2], ClosedPartKeep::lightFacing);
  EXPECT_EQ(parts.keep(lights[7])[2], ClosedPartKeep::facingAway);
  EXPECT_EQ(parts.keep(lights[1])[0], ClosedPartKeep::facingAway);
  EXPECT_EQ(parts.keep(lights[3])[3], ClosedPartKeep::facingAway);
  EXPECT_EQ(parts.keep(lights[4])[3], ClosedPartKeep::lightFacing);
  EXPECT_EQ(parts.keep(lights[9])[2], ClosedPartKeep::all);
}

TEST(ClosedParts, InsideOutNestedPinchedAndAHairApartDropExactly) {
  Scene scene;
  addSphere(scene, {0.0f, 2.0f, 0.0f}, 2.0f, 10);         // outer, outwards
  addSphere(scene, {0.0f, 2.0f, 0.0f}, 1.0f, 8, true);    // nested inside it, inwards
  addSphere(scene, {4.0f, 2.0f, 0.0f}, 1.0f, 8);          // pinched at a pole with
  addSphere(scene, {4.0f, 0.0f, 0.0f}, 1.0f, 8, true);    // this one, turned inside out
  addBox(scene, {-4.0f, 0.0f, -1.0f}, {-3.0f, 1.0f, 0.0f}, true);
  addBox(scene, {std::nextafter(-3.0f, 0.0f), 0.0f, -1.0f}, {-2.0f, 1.0f, 0.0f});  // a hair apart
  addGround(scene, -1.0f, 8.0f);
  scene = framed(scene, "inside-out-nested-pinched", {2.0f, 7.0f, 9.0f}, {0.0f, 1.0f, 0.0f});
  const ClosedParts parts(scene);
  ASSERT_EQ(parts.parts().size(), 7u);
  const int8_t orientation[6] = {1, -1, 1, -1, -1, 1};
  for (uint32_t p = 0; p < 6; ++p) {
    EXPECT_EQ(parts.parts()[p].status, ClosedPartStatus::eligible) << p;
    EXPECT_EQ(parts.parts()[p].orientation, orientation[p]) << p;
  }
  const std::vector<glm::vec4> lights = {
      {1.0f, 9.0f, 2.0f, 1.0f},     // outside everything
      {0.0f, 3.5f, 0.3f, 1.0f},     // between the nested spheres
      {0.1f, 2.0f, 0.2f, 1.0f},     // inside both
      {4.1f, 0.5f, 0.1f, 1.0f},     // inside the inside-out sphere
      {-3.5f, 0.5f, -0.5f, 1.0f},   // inside the inside-out box
      {-0.5f, 1.0f, 0.2f, 0.0f},    // directional
      {-3.0f, 0.5f, 3.0f, 1.0f},    // in the plane between the boxes
  };
  EXPECT_GT(expectDroppingExact(scene, parts, lights), 0u);
  EXPECT_EQ(parts.keep(lights[0])[1], ClosedPartKeep::facingAway);
  EXPECT_EQ(parts.keep(lights[2])[1], ClosedPartKeep::lightFacing);
  EXPECT_EQ(parts.keep(lights[3])[3], ClosedPartKeep::lightFacing);
}

TEST(ClosedParts, ProceduralScenesDropExactly) {
  for (const char* spec : {"default", "random-spheres:6:segments=8"}) {
    SCOPED_TRACE(spec);
    Scene scene = makeProceduralScene(spec);
    const ClosedParts parts(scene);
    std::mt19937 rng(7);
    const Bounds b = scene.bounds();
    std::uniform_real_distribution<float> x(b.min.x, b.max.x), y(0.0f, 6.0f), z(b.min.z, b.max.z);
    std::vector<glm::vec4> lights = {scene.light, {0.2f, 1.0f, 0.3f, 0.0f}};
    for (int i = 0; i < 3; ++i) lights.push_back({x(rng), y(rng), z(rng), 1.0f});
    EXPECT_GT(expectDroppingExact(scene, parts, lights, 60), 0u);
  }
  const ClosedParts demo(makeProceduralScene("default"));
  uint32_t open = 0;
  for (const ClosedPart& part : demo.parts()) open += part.status == ClosedPartStatus::openEdge;
  EXPECT_EQ(open, 3u);  // the fin, the open box, the ground
  EXPECT_EQ(demo.eligibleTriangleCount(), 9u * 960u);
}

// Without the orientation: an inside-out sphere, lit from outside, keeps the triangles facing away.
TEST(ClosedParts, InsideOutSphereNeedsItsOrientation) {
  Scene scene;
  addSphere(scene, {0.0f, 2.0f, 0.0f}, 1.0f, 8, true);
  addGround(scene, 0.0f, 5.0f);
  scene = framed(scene, "inside-out-sphere", {3.0f, 5.0f, 5.0f}, {0.0f, 1.5f, 0.0f});
  const std::vector<glm::vec3> lights = {{0.5f, 6.0f, 1.0f}};
  EXPECT_GT(naiveDifferences(scene, 0, 48, lights, ClosedPartKeep::lightFacing), 0u);
  const ClosedParts parts(scene);
  EXPECT_EQ(parts.parts()[0].orientation, -1);
  EXPECT_EQ(parts.keep({lights[0], 1.0f})[0], ClosedPartKeep::facingAway);
  EXPECT_GT(expectDroppingExact(scene, parts, {{lights[0], 1.0f}}, 200), 0u);
}

// Without the light's side: a light inside a sphere keeps the triangles facing away from it.
TEST(ClosedParts, LightInsideASphereNeedsItsSide) {
  Scene scene;
  addSphere(scene, {0.0f, 2.0f, 0.0f}, 1.0f, 8);
  addGround(scene, 0.0f, 5.0f);
  scene = framed(scene, "light-inside-sphere", {3.0f, 5.0f, 5.0f}, {0.0f, 1.0f, 0.0f});
  const std::vector<glm::vec3> lights = {{0.1f, 2.2f, 0.1f}};
  EXPECT_GT(naiveDifferences(scene, 0, 48, lights, ClosedPartKeep::lightFacing), 0u);
  const ClosedParts parts(scene);
  EXPECT_EQ(parts.keep({lights[0], 1.0f})[0], ClosedPartKeep::facingAway);
  // A convex part faces away from a light inside it everywhere: nothing to drop (the torus of
  // SpheresBoxTorusAndGroundDropExactly drops triangles for a light in its tube).
  EXPECT_EQ(expectDroppingExact(scene, parts, {{lights[0], 1.0f}}, 200), 0u);
}

// Without the edge condition: a box without its top, lit from inside and from above beside it.
TEST(ClosedParts, OpenBoxIsRefused) {
  Scene scene;
  std::vector<glm::uvec3> t = boxTriangles();
  t.erase(t.begin() + 6, t.begin() + 8);  // the +y face
  addMesh(scene, "open-box", boxCorners({-1.0f, 0.0f, -1.0f}, {1.0f, 2.0f, 1.0f}), t);
  addGround(scene, 0.0f, 6.0f);
  scene = framed(scene, "open-box", {4.0f, 6.0f, 5.0f}, {0.0f, 0.5f, 0.0f});
  // Inside it, and above beside it, looking in over the rim at the far wall's inside.
  const std::vector<glm::vec3> lights = {{0.2f, 1.0f, 0.3f}, {-3.0f, 4.0f, 0.1f}};
  for (const glm::vec3& light : lights)
    EXPECT_GT(naiveDifferences(scene, 0, 10, {light}, ClosedPartKeep::lightFacing), 0u) << lightText({light, 1.0f});
  const ClosedParts parts(scene);
  EXPECT_EQ(parts.parts()[0].status, ClosedPartStatus::openEdge);
  EXPECT_EQ(expectDroppingExact(scene, parts, {{lights[0], 1.0f}, {lights[1], 1.0f}}), 0u);
}

// Without the winding condition: a box with one triangle turned over.
TEST(ClosedParts, InconsistentlyWoundBoxIsRefused) {
  Scene scene;
  std::vector<glm::uvec3> t = boxTriangles();
  std::swap(t[9][1], t[9][2]);  // a triangle of the -z face
  addMesh(scene, "turned-triangle", boxCorners({-1.0f, 0.5f, -1.0f}, {1.0f, 2.5f, 1.0f}), t);
  addGround(scene, 0.0f, 6.0f);
  scene = framed(scene, "turned-triangle", {3.0f, 5.0f, 6.0f}, {0.0f, 1.0f, 0.0f});
  const std::vector<glm::vec3> lights = {{0.3f, 1.5f, -6.0f}, {-0.4f, 1.2f, -5.0f}};
  EXPECT_GT(naiveDifferences(scene, 0, 12, lights, ClosedPartKeep::lightFacing), 0u);
  const ClosedParts parts(scene);
  EXPECT_EQ(parts.parts()[0].status, ClosedPartStatus::inconsistentWinding);
  EXPECT_EQ(expectDroppingExact(scene, parts, {{lights[0], 1.0f}}), 0u);
}

// Without embeddedness: a bipyramid whose two apexes are on the same side of its equator, the
// tents crossing: the winding number is +1 in one, -1 in the other, 0 outside, so a light
// outside is at neither extreme and each rule loses a shadow.
TEST(ClosedParts, SelfIntersectingBipyramidIsRefused) {
  Scene scene;
  const std::vector<glm::vec3> p = {{0.0f, 0.5f, 0.0f}, {2.0f, 0.5f, 0.0f}, {0.0f, 0.5f, 2.0f},
                                    {1.4f, 1.5f, 0.1f}, {0.6f, 2.5f, 0.6f}};
  addMesh(scene, "bipyramid", p, {{1, 0, 3}, {2, 1, 3}, {0, 2, 3}, {2, 0, 4}, {1, 2, 4}, {0, 1, 4}});
  addGround(scene, 0.0f, 6.0f);
  scene = framed(scene, "bipyramid", {4.0f, 5.0f, 5.0f}, {0.8f, 1.2f, 0.6f});
  const std::vector<glm::vec3> lights = {{0.7f, 6.0f, 0.5f}, {3.5f, 1.2f, -0.5f}, {-2.0f, 3.0f, 1.0f},
                                         {1.0f, 1.0f, 4.0f}};
  EXPECT_GT(naiveDifferences(scene, 0, 6, lights, ClosedPartKeep::lightFacing), 0u);
  EXPECT_GT(naiveDifferences(scene, 0, 6, lights, ClosedPartKeep::facingAway), 0u);
  const ClosedParts parts(scene);
  EXPECT_EQ(parts.parts()[0].status, ClosedPartStatus::selfIntersecting);
  std::vector<glm::vec4> homogeneous;
  for (const glm::vec3& l : lights) homogeneous.push_back({l, 1.0f});
  EXPECT_EQ(expectDroppingExact(scene, parts, homogeneous), 0u);
}

// A torus pinched at one vertex (a ring collapsed to a point): that vertex has two fans.
TEST(ClosedParts, PinchedTorusIsRefused) {
  Scene scene;
  addTorus(scene, {0.0f, 1.0f, 0.0f}, 1.0f, 0.4f, 8, 6);
  for (uint32_t j = 0; j < 6; ++j) scene.positions[j] = {1.0f, 1.0f, 0.0f};
  const ClosedParts parts(scene);
  ASSERT_EQ(parts.parts().size(), 1u);
  EXPECT_EQ(parts.parts()[0].status, ClosedPartStatus::nonManifoldVertex);
}

// A closed box whose -y face has a vertex on its edge 0-1 that the -z face does not have, the
// gap closed by a zero-area triangle: every edge used twice in opposite directions, refused.
TEST(ClosedParts, CollinearTriangleIsRefused) {
  Scene scene;
  std::vector<glm::vec3> p = boxCorners({0.0f, 0.0f, 0.0f}, {2.0f, 2.0f, 2.0f});
  p.push_back({1.0f, 0.0f, 0.0f});  // 8: the midpoint of the edge 0-1
  std::vector<glm::uvec3> t = boxTriangles();
  t[4] = {0, 8, 5};  // was (0, 1, 5)
  t.push_back({8, 1, 5});
  t.push_back({1, 8, 0});
  addMesh(scene, "box", p, t);
  const ClosedParts parts(scene);
  ASSERT_EQ(parts.parts().size(), 1u);
  EXPECT_EQ(parts.parts()[0].status, ClosedPartStatus::collinearTriangle);
}

TEST(ClosedParts, RefusesLightsTheRefereeRefuses) {
  Scene scene;
  addBox(scene, {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f});
  const ClosedParts parts(scene);
  EXPECT_THROW(parts.keep({0.0f, 0.0f, 0.0f, 0.0f}), std::invalid_argument);
  EXPECT_THROW(parts.dropped({1.0f, 2.0f, 3.0f, -1.0f}), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
