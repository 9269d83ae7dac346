// Exactness of the reference shadow masks against shadows computed analytically.
#include "sombra/reference/shadow_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reference/hand_scenes.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 321;  // not multiples of 4: edge tiles have lanes outside the image
constexpr uint32_t kHeight = 239;
constexpr double kMargin = 1e-3;  // world units; samples closer than this to an edge are not judged

enum class Seen { Occluder, Ground, Background };

struct Expectation {
  Seen seen;
  uint8_t lit;
};

// Where the ray of pixel (x, y) lands in groundAndOccluder, and whether that point is lit, or
// nothing when it lands within kMargin of an edge of the occluder, the ground or the shadow.
// `shadowOfOccluderCorner` maps an occluder point onto the ground along the light.
template <typename Project>
std::optional<Expectation> expect(const Scene& scene, uint32_t x, uint32_t y, Project shadowOnGround) {
  const PinholeRays rays(scene.camera, kWidth, kHeight);
  const glm::dvec3 o = rays.origin();
  const glm::dvec3 d = rays.direction(float(x) + 0.5f, float(y) + 0.5f);
  const auto inside = [](double value, double half, double margin) { return std::abs(value) < half - margin; };
  const auto outside = [](double value, double half, double margin) { return std::abs(value) > half + margin; };

  const glm::dvec3 onOccluder = o + (test::kOccluderY - o.y) / d.y * d;
  const double oh = test::kOccluderHalf;
  if (inside(onOccluder.x, oh, kMargin) && inside(onOccluder.z, oh, kMargin)) return Expectation{Seen::Occluder, 1};
  if (!outside(onOccluder.x, oh, kMargin) && !outside(onOccluder.z, oh, kMargin)) return std::nullopt;

  if (d.y >= 0.0) return Expectation{Seen::Background, 1};
  const glm::dvec3 onGround = o + (-o.y / d.y) * d;
  const double gh = test::kGroundHalf;
  if (outside(onGround.x, gh, kMargin) || outside(onGround.z, gh, kMargin)) return Expectation{Seen::Background, 1};
  if (!inside(onGround.x, gh, kMargin) || !inside(onGround.z, gh, kMargin)) return std::nullopt;

  // The shadow is the occluder square projected from the light: an axis-aligned rectangle.
  const glm::dvec2 low = shadowOnGround(glm::dvec3(-oh, test::kOccluderY, -oh));
  const glm::dvec2 high = shadowOnGround(glm::dvec3(oh, test::kOccluderY, oh));
  const glm::dvec2 centre = 0.5 * (low + high), half = 0.5 * (high - low);
  const double sx = onGround.x - centre.x, sz = onGround.z - centre.y;
  if (inside(sx, half.x, kMargin) && inside(sz, half.y, kMargin)) return Expectation{Seen::Ground, 0};
  if (outside(sx, half.x, kMargin) || outside(sz, half.y, kMargin)) return Expectation{Seen::Ground, 1};
  return std::nullopt;
}

struct Tally {
  uint64_t occluder = 0, litGround = 0, shadowedGround = 0, background = 0, mismatches = 0;
};

template <typename Project>
Tally compareWithAnalytic(const glm::vec4& light, Project shadowOnGround) {
  const Scene scene = test::groundAndOccluder(light);
  const EmbreeScene embree(scene);
  const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
  const std::vector<uint8_t> mask = traceShadowMask(embree, gbuffer, light);
  Tally tally;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      const auto expected = expect(scene, x, y, shadowOnGround);
      if (!expected) continue;
      const size_t i = size_t(y) * kWidth + x;
      const uint32_t triangle = gbuffer.triangle[i];
      const bool seenRight = expected->seen == Seen::Occluder     ? triangle == 2 || triangle == 3
                             : expected->seen == Seen::Ground     ? triangle == 0 || triangle == 1
                                                                  : triangle == GBuffer::kNoHit;
      EXPECT_TRUE(seenRight) << "pixel " << x << "," << y << " hit triangle " << triangle;
      if (mask[i] != expected->lit) {
        ++tally.mismatches;
        ADD_FAILURE() << "pixel " << x << "," << y << ": mask " << int(mask[i]) << ", expected "
                      << int(expected->lit);
      }
      if (expected->seen == Seen::Occluder) ++tally.occluder;
      else if (expected->seen == Seen::Background) ++tally.background;
      else if (expected->lit) ++tally.litGround;
      else ++tally.shadowedGround;
    }
  }
  return tally;
}

void expectEnoughOfEach(const Tally& tally) {
  EXPECT_EQ(tally.mismatches, 0u);
  EXPECT_GT(tally.occluder, 1000u);
  EXPECT_GT(tally.litGround, 20000u);
  EXPECT_GT(tally.shadowedGround, 400u);
  EXPECT_GT(tally.background, 5000u);
}

TEST(ShadowTracer, PointLightMatchesAnalyticShadow) {
  const glm::dvec3 light(0.7, 4.0, 0.4);
  const Tally tally = compareWithAnalytic(glm::vec4(glm::vec3(light), 1.0f), [&](const glm::dvec3& q) {
    const glm::dvec3 g = light + (q - light) * (light.y / (light.y - q.y));
    return glm::dvec2(g.x, g.z);
  });
  expectEnoughOfEach(tally);
}

TEST(ShadowTracer, HomogeneousPointLightIsDividedByW) {
  const glm::dvec3 light(0.7, 4.0, 0.4);
  const Tally tally = compareWithAnalytic(glm::vec4(glm::vec3(2.0 * light), 2.0f), [&](const glm::dvec3& q) {
    const glm::dvec3 g = light + (q - light) * (light.y / (light.y - q.y));
    return glm::dvec2(g.x, g.z);
  });
  expectEnoughOfEach(tally);
}

TEST(ShadowTracer, DirectionalLightMatchesAnalyticShadow) {
  const glm::dvec3 towardsLight(0.3, 1.0, 0.2);
  const Tally tally = compareWithAnalytic(glm::vec4(glm::vec3(towardsLight), 0.0f), [&](const glm::dvec3& q) {
    const glm::dvec3 g = q - towardsLight * (q.y / towardsLight.y);
    return glm::dvec2(g.x, g.z);
  });
  expectEnoughOfEach(tally);
}

TEST(ShadowTracer, LightBetweenOccluderAndGroundCastsNoShadowOnGround) {
  // The segment to a point light ends at the light: the occluder above it must not count.
  const glm::vec4 light(0.2f, 0.5f, -0.3f, 1.0f);
  const Scene scene = test::groundAndOccluder(light);
  const EmbreeScene embree(scene);
  const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
  const std::vector<uint8_t> mask = traceShadowMask(embree, gbuffer, light);
  uint64_t groundPixels = 0, shadowedGround = 0;
  for (size_t i = 0; i < mask.size(); ++i)
    if (gbuffer.triangle[i] == 0 || gbuffer.triangle[i] == 1) {
      ++groundPixels;
      shadowedGround += mask[i] == 0;
    }
  EXPECT_GT(groundPixels, 10000u);
  EXPECT_EQ(shadowedGround, 0u);
}

// Random points on a tilted, finely tessellated plane, each on triangle `onTriangle[i]`.
struct PlaneSamples {
  Scene scene;
  std::vector<glm::vec3> points;
  std::vector<uint32_t> onTriangle;
};

PlaneSamples samplePlane(uint32_t count) {
  PlaneSamples s{test::tessellatedPlane(glm::vec3(0.3f, 1.0f, -0.2f), 16, 4.0f), {}, {}};
  std::mt19937 random(20210611u);
  std::uniform_int_distribution<uint32_t> pickTriangle(0, uint32_t(s.scene.triangles.size()) - 1);
  std::uniform_real_distribution<float> unit(0.02f, 0.96f);
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t t = pickTriangle(random);
    float a = unit(random), b = unit(random);
    while (a + b > 0.96f) a = unit(random), b = unit(random);
    const glm::uvec3 v = s.scene.triangles[t];
    const glm::vec3 p0 = s.scene.positions[v.x], p1 = s.scene.positions[v.y], p2 = s.scene.positions[v.z];
    s.points.push_back(p0 + a * (p1 - p0) + b * (p2 - p0));
    s.onTriangle.push_back(t);
  }
  return s;
}

uint64_t countShadowed(const std::vector<uint8_t>& mask) {
  uint64_t n = 0;
  for (uint8_t m : mask) n += m == 0;
  return n;
}

TEST(ShadowTracer, OwnTriangleIsIgnoredWithoutBiasEvenAtGrazingLight) {
  const PlaneSamples s = samplePlane(20000);
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
  const glm::vec3 along = glm::normalize(glm::cross(n, glm::vec3(0.0f, 0.0f, 1.0f)));
  const EmbreeScene embree(s.scene);
  // Lights 0.5 degrees above the plane: a point light far off and a directional one.
  const float lift = std::tan(glm::radians(0.5f));
  const glm::vec3 grazing = along + lift * n;
  for (const glm::vec4 light : {glm::vec4(40.0f * grazing, 1.0f), glm::vec4(grazing, 0.0f)}) {
    ShadowTraceStats stats;
    const std::vector<uint8_t> mask = traceShadowMask(embree, s.points, s.onTriangle, light, &stats);
    EXPECT_EQ(stats.rays, s.points.size());
    EXPECT_EQ(countShadowed(mask), 0u) << "light " << light.x << "," << light.y << "," << light.z << "," << light.w;
  }
}

TEST(ShadowTracer, OwnTriangleIsIgnoredAtAnyDistance) {
  // Points 1e-3 behind their triangle, far beyond rounding, with the light straight above it:
  // ignoring their own triangle they are lit; ignoring another, it shadows every one of them.
  PlaneSamples s = samplePlane(5000);
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
  for (glm::vec3& p : s.points) p -= 1e-3f * n;
  std::vector<uint32_t> other(s.onTriangle.size());
  for (size_t i = 0; i < other.size(); ++i) other[i] = s.onTriangle[i] ^ 1u;
  const EmbreeScene embree(s.scene);
  for (const glm::vec4 light : {glm::vec4(20.0f * n, 1.0f), glm::vec4(n, 0.0f)}) {
    EXPECT_EQ(countShadowed(traceShadowMask(embree, s.points, s.onTriangle, light)), 0u);
    EXPECT_EQ(countShadowed(traceShadowMask(embree, s.points, other, light)), s.points.size());
  }
}

TEST(ShadowTracer, UnoccludedTessellatedSurfaceIsLitEverywhere) {
  // Without bias, samples rounded to just behind the plane next to an edge hit the coplanar
  // neighbour at t ~ 1e-7; that contact must not count, from near and far cameras, at steep and
  // grazing light.
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
  const glm::vec3 along = glm::normalize(glm::cross(n, glm::vec3(0.0f, 0.0f, 1.0f)));
  const Scene scene = test::tessellatedPlane(n, 100, 25.0f);
  const EmbreeScene embree(scene);
  for (const float cameraDistance : {6.0f, 60.0f, 250.0f}) {
    Camera camera = scene.camera;
    camera.position = cameraDistance * n + glm::vec3(1.3f, 0.2f, -0.7f);
    camera.fovYDegrees = 300.0f / cameraDistance;
    const GBuffer gbuffer = traceGBuffer(embree, scene, camera, 320, 240);
    for (const float degrees : {90.0f, 10.0f, 2.0f, 0.5f}) {
      const glm::vec3 towards = std::cos(glm::radians(degrees)) * along + std::sin(glm::radians(degrees)) * n;
      for (const glm::vec4 light : {glm::vec4(30.0f * towards + glm::vec3(0.5f, 0.0f, 0.2f), 1.0f),
                                    glm::vec4(towards, 0.0f)}) {
        ShadowTraceStats stats;
        const std::vector<uint8_t> mask = traceShadowMask(embree, gbuffer, light, &stats);
        EXPECT_EQ(stats.rays, 320u * 240u);
        EXPECT_EQ(countShadowed(mask), 0u) << "camera at " << cameraDistance << ", light " << degrees
                                           << " degrees above the plane, w = " << light.w;
      }
    }
  }
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double s = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + s * ab));
}

TEST(ShadowTracer, ConvexPolyhedronShadowsExactlyItsBackFaces) {
  // On a closed convex mesh a point is lit iff its triangle faces the light. Not judged: samples
  // at the terminator (|facing| < 1e-3), and samples whose distance d to an edge of their
  // triangle is so small that the rounding of the sample decides whether the ray meets the
  // neighbour across that edge (d * |facing| < 1e-5, about 4x the rounding tolerance).
  const glm::dvec3 centre(3.0, -2.0, 1.0);
  const Scene scene = test::convexSphere(glm::vec3(centre), 2.0f, 48, 96);
  const EmbreeScene embree(scene);
  const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, 400, 300);
  for (const glm::vec4 light : {glm::vec4(9.0f, 5.0f, 4.0f, 1.0f), glm::vec4(-1.0f, 0.4f, 0.7f, 0.0f)}) {
    const std::vector<uint8_t> mask = traceShadowMask(embree, gbuffer, light);
    uint64_t lit = 0, shadowed = 0, unjudged = 0, wrong = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
      if (gbuffer.triangle[i] == GBuffer::kNoHit) continue;
      const glm::uvec3 t = scene.triangles[gbuffer.triangle[i]];
      const glm::dvec3 p0 = scene.positions[t.x], p1 = scene.positions[t.y], p2 = scene.positions[t.z];
      const glm::dvec3 p = gbuffer.position[i];
      glm::dvec3 outward = glm::normalize(glm::cross(p1 - p0, p2 - p0));
      if (glm::dot(outward, p0 - centre) < 0.0) outward = -outward;
      const glm::dvec3 towards = light.w != 0.0f ? glm::dvec3(light) / double(light.w) - p : glm::dvec3(light);
      const double facing = glm::dot(outward, glm::normalize(towards));
      const double edge = std::min(std::min(distanceToSegment(p, p0, p1), distanceToSegment(p, p1, p2)),
                                   distanceToSegment(p, p2, p0));
      if (std::abs(facing) < 1e-3 || edge * std::abs(facing) < 1e-5) {
        ++unjudged;
        continue;
      }
      const uint8_t expected = facing > 0.0 ? 1 : 0;
      (expected ? lit : shadowed) += 1;
      if (mask[i] != expected) {
        ++wrong;
        ADD_FAILURE() << "pixel " << i << ": mask " << int(mask[i]) << ", facing " << facing << ", " << edge
                      << " from an edge";
      }
    }
    EXPECT_EQ(wrong, 0u) << "light " << light.x << "," << light.y << "," << light.z << "," << light.w;
    EXPECT_GT(lit, 20000u);
    EXPECT_GT(shadowed, 5000u);
    EXPECT_LT(unjudged, 1000u);
  }
}

TEST(ShadowTracer, WallShadowsAFloorInThePlaneOfTheLight) {
  // A wall through the floor at x = 0 and a light in (or 0.5 degrees above) the floor's plane:
  // every floor point behind the wall is shadowed, every one in front is lit, down to 0.01 from
  // the wall; contact tolerances must not swallow an occluder seen along the receiver's plane.
  Scene scene;
  test::addQuad(scene, "floor", {-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5});
  test::addQuad(scene, "wall", {0, -1, -5}, {0, -1, 5}, {0, 2, 5}, {0, 2, -5});
  const EmbreeScene embree(scene);
  std::vector<glm::vec3> points;
  std::vector<uint32_t> triangles;
  std::vector<uint8_t> expected;
  for (int i = 1; i <= 400; ++i) {
    const float x = (i % 2 ? -1.0f : 1.0f) * (0.01f + 4.9f * float(i) / 400.0f);
    const float z = -2.0f + 4.0f * float(i % 37) / 37.0f;
    points.push_back({x, 0.0f, z});
    triangles.push_back(x - z > 0.0f ? 0u : 1u);  // the floor's diagonal runs from (-5, -5) to (5, 5)
    expected.push_back(x > 0.0f ? 1 : 0);
  }
  for (const float degrees : {0.0f, 0.5f}) {
    const glm::vec4 light(6.0f, 6.0f * std::tan(glm::radians(degrees)), 0.0f, 1.0f);
    const std::vector<uint8_t> mask = traceShadowMask(embree, points, triangles, light);
    uint64_t wrong = 0;
    for (size_t i = 0; i < mask.size(); ++i) wrong += mask[i] != expected[i];
    EXPECT_EQ(wrong, 0u) << "light " << degrees << " degrees above the floor";
  }
}

TEST(ShadowTracer, BackgroundIsLitAndNotTraced) {
  Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  scene.camera.direction = {0.0f, 1.0f, -1.0f};  // towards the sky
  const EmbreeScene embree(scene);
  const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, 64, 48);
  ShadowTraceStats stats;
  const std::vector<uint8_t> mask = traceShadowMask(embree, gbuffer, scene.light, &stats);
  ASSERT_EQ(mask.size(), 64u * 48u);
  for (size_t i = 0; i < mask.size(); ++i) {
    ASSERT_EQ(gbuffer.triangle[i], GBuffer::kNoHit) << "pixel " << i;
    ASSERT_EQ(mask[i], 1) << "pixel " << i;
  }
  EXPECT_EQ(stats.rays, 0u);
}

TEST(ShadowTracer, PointListEqualsGBufferTiles) {
  for (const glm::vec4 light : {glm::vec4(0.7f, 4.0f, 0.4f, 1.0f), glm::vec4(-0.4f, 1.0f, 0.3f, 0.0f)}) {
    const Scene scene = test::groundAndOccluder(light);
    const EmbreeScene embree(scene);
    const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
    ShadowTraceStats tileStats, listStats;
    const std::vector<uint8_t> tiles = traceShadowMask(embree, gbuffer, light, &tileStats);
    const std::vector<uint8_t> list = traceShadowMask(embree, gbuffer.position, gbuffer.triangle, light, &listStats);
    EXPECT_EQ(tileStats.rays, listStats.rays);
    uint64_t hits = 0, differing = 0, shadowed = 0;
    for (size_t i = 0; i < tiles.size(); ++i) {
      hits += gbuffer.triangle[i] != GBuffer::kNoHit;
      differing += tiles[i] != list[i];
      shadowed += tiles[i] == 0;
    }
    EXPECT_EQ(tileStats.rays, hits);
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(shadowed, 400u);
  }
}

TEST(ShadowTracer, OneRayAtATimeGivesThePacketMask) {
  for (const char* spec : {"default", "spheres:3x3:segments=16"}) {
    const Scene scene = loadScene(spec);
    const EmbreeScene embree(scene);
    const GBuffer gbuffer = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
    ShadowTraceOptions single;
    single.oneRayAtATime = true;
    ShadowTraceStats packetStats, singleStats;
    const std::vector<uint8_t> packets = traceShadowMask(embree, gbuffer, scene.light, &packetStats);
    const std::vector<uint8_t> rays = traceShadowMask(embree, gbuffer, scene.light, &singleStats, single);
    EXPECT_EQ(rays, packets) << spec;
    EXPECT_EQ(singleStats.rays, packetStats.rays);
    EXPECT_GT(countShadowed(packets), 1000u) << spec;
  }
}

TEST(ShadowTracer, RejectsMismatchedInputs) {
  const Scene scene = test::groundAndOccluder(glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  const EmbreeScene embree(scene);
  const std::vector<glm::vec3> points(10, glm::vec3(0.0f));
  EXPECT_THROW(traceShadowMask(embree, points, std::vector<uint32_t>(9, 0u), scene.light), std::invalid_argument);
  EXPECT_THROW(traceShadowMask(embree, points, std::vector<uint32_t>(10, 0u), scene.light, nullptr, 4),
               std::invalid_argument);
  EXPECT_THROW(traceShadowMask(embree, points, std::vector<uint32_t>(10, 4u), scene.light), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
