// The integer-exact 4x4 determinant sign of the GPU decisions (gpu/src/glsl/exact_orientation.glslh)
// against the same determinant in floating-point expansions on the CPU (reference/exact_segment.hpp),
// on cases a float filter cannot decide: exactly coplanar points (integers, dyadic grids, a plane
// through the origin far from it), points one ulp off such a plane, coordinates near 10^6 and
// 2^20, homogeneous lights with w down to the least normal float and xyz up to 10^38, subnormal
// and mixed magnitudes. Every sign must be the exact one; kOrientationUnknown (2) only where the
// terms' exponents span more than the accumulator holds, which only the last group of cases does.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "compute_stage.hpp"
#include "context.hpp"
#include "reference/exact_segment.hpp"

namespace sombra::gpu {
const std::vector<uint32_t>& shader_exact_orientation_probe_comp();
}  // namespace sombra::gpu

namespace sombra {
namespace {

using Rows = std::array<glm::vec4, 4>;

// The determinant's exact sign: the sum over permutations of sign * x * y * z * w in expansions.
int exactSign(const Rows& r) {
  test::Expansion sum;
  int t[4] = {0, 1, 2, 3};
  do {
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) inversions += t[i] > t[j];
    test::Expansion term = test::Expansion(r[t[0]].x) * test::Expansion(r[t[1]].y) * test::Expansion(r[t[2]].z) *
                           test::Expansion(r[t[3]].w);
    sum = inversions % 2 ? sum - term : sum + term;
  } while (std::next_permutation(t, t + 4));
  return sum.sign();
}

std::vector<int> gpuSigns(const std::vector<Rows>& cases) {
  setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
  static gpu::Context context(gpu::DeviceOptions{"", true, {}});
  using Usage = vk::BufferUsageFlagBits;
  const gpu::Buffer rows = context.createBuffer(cases.size() * sizeof(Rows), Usage::eStorageBuffer,
                                                gpu::Memory::HostVisible, "probe rows");
  const gpu::Buffer signs = context.createBuffer(cases.size() * sizeof(int32_t), Usage::eStorageBuffer,
                                                 gpu::Memory::HostVisible, "probe signs");
  std::memcpy(rows.mapped, cases.data(), cases.size() * sizeof(Rows));
  const gpu::ComputeStage stage =
      gpu::computeStage<2>(context, gpu::shader_exact_orientation_probe_comp(), {&rows, &signs}, sizeof(uint32_t));
  const uint32_t count = uint32_t(cases.size());
  context.submitAndWait([&](vk::CommandBuffer cmd) { stage.dispatch(cmd, count, (count + 63) / 64); });
  std::vector<int> out(cases.size());
  std::memcpy(out.data(), signs.mapped, out.size() * sizeof(int32_t));
  return out;
}

float nextUp(float x) { return std::nextafter(x, std::numeric_limits<float>::infinity()); }

glm::vec4 point(const glm::vec3& p) { return glm::vec4(p, 1.0f); }

// Cases whose exact sign the GPU must give.
std::vector<Rows> decidableCases() {
  std::vector<Rows> cases;
  std::mt19937 rng(26);
  std::uniform_int_distribution<int> small(-8, 8);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int k = 0; k < 400; ++k) {
    // Four points of the plane x + 2y - 3z = c on an integer grid (exactly zero), then the last
    // moved by an ulp (the sign of that ulp), then translated by 10^6 and 2^20 (still exact).
    const float c = float(small(rng));
    std::array<glm::vec3, 4> p;
    for (glm::vec3& q : p) {
      q.y = float(small(rng));
      q.z = float(small(rng));
      q.x = c - 2.0f * q.y + 3.0f * q.z;
    }
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), point(p[3])});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), point(p[3] + glm::vec3(nextUp(p[3].x) - p[3].x, 0, 0))});
    for (const float t : {1e6f, 1048576.0f, 0.1f})
      cases.push_back({point(p[0] + t), point(p[1] + t), point(p[2] + t), point(p[3] + t)});
    // Random points and a point one ulp off their plane as float arithmetic puts it.
    const glm::vec3 a(unit(rng), unit(rng), unit(rng)), b(unit(rng), unit(rng), unit(rng)),
        d(unit(rng), unit(rng), unit(rng));
    const glm::vec3 onPlane = a + 0.37f * (b - a) + 0.41f * (d - a);
    cases.push_back({point(a), point(b), point(d), point(onPlane)});
    cases.push_back({point(a), point(b), point(d), point(glm::vec3(onPlane.x, nextUp(onPlane.y), onPlane.z))});
    // The light's side of the plane of three integer corners, homogeneous: lights in the plane,
    // 1e-7 off it, far away (xyz near 1e38) and with w as small as normal floats go.
    const glm::vec3 l = glm::vec3(float(small(rng)), float(small(rng)), float(small(rng)));
    const glm::vec3 inPlane(c - 2.0f * l.y + 3.0f * l.z, l.y, l.z);
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), point(inPlane)});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(inPlane * (1.0f + 1e-7f), 1.0f)});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(inPlane * 1e36f, 1.17549435e-38f)});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(glm::vec3(1e38f, 2e37f, -3e37f), 1.0f)});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(glm::vec3(1.0f, -2.0f, 3.0f), 0.0f)});
    // A light direction parallel to the plane (w = 0: exactly zero) and one a part in 10^7 off.
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(2.0f, -1.0f, 0.0f, 0.0f)});
    cases.push_back({point(p[0]), point(p[1]), point(p[2]), glm::vec4(2.0f, -1.0f, 1e-7f, 0.0f)});
    // Subnormal and tiny coordinates beside ordinary ones.
    cases.push_back({point(a * 1e-30f), point(b * 1e-30f), point(d * 1e-30f), point(onPlane * 1e-30f)});
    cases.push_back({point(a), point(b), point(glm::vec3(1e-40f, 0.0f, 0.0f)), point(glm::vec3(0.0f, 1e-42f, 0.0f))});
  }
  return cases;
}

TEST(GpuExactOrientation, SignsAreExact) {
  const std::vector<Rows> cases = decidableCases();
  const std::vector<int> signs = gpuSigns(cases);
  uint32_t zero = 0, wrong = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const int exact = exactSign(cases[i]);
    zero += exact == 0;
    if (signs[i] != exact && wrong++ < 5) ADD_FAILURE() << "case " << i << ": GPU " << signs[i] << ", exact " << exact;
  }
  EXPECT_EQ(wrong, 0u);
  // The integer planes and lights in them: many exact zeros, which only exact arithmetic confirms.
  EXPECT_GT(zero, 1000u);
}

// Exponents spanning more than the accumulator: a term of 2^-149 beside terms near 2^127 * 2^127.
// The sign is then either the exact one or unknown, never the wrong one.
TEST(GpuExactOrientation, WideSpansAreExactOrUnknown) {
  std::vector<Rows> cases;
  for (const float tiny : {1e-45f, 1e-40f, 1e-30f})
    for (const float huge : {1e38f, 3e38f}) {
      cases.push_back({point(glm::vec3(huge, 0, 0)), point(glm::vec3(0, huge, 0)), point(glm::vec3(0, 0, huge)),
                       point(glm::vec3(tiny))});
      cases.push_back({point(glm::vec3(huge, huge, 0)), point(glm::vec3(huge, 0, huge)), point(glm::vec3(0, tiny, 0)),
                       glm::vec4(tiny, tiny, tiny, tiny)});
    }
  const std::vector<int> signs = gpuSigns(cases);
  for (size_t i = 0; i < cases.size(); ++i) {
    const int exact = exactSign(cases[i]);
    EXPECT_TRUE(signs[i] == exact || signs[i] == 2) << "case " << i << ": GPU " << signs[i] << ", exact " << exact;
  }
}

}  // namespace
}  // namespace sombra
