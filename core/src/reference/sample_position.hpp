#pragma once
// samplePosition()'s double-precision path, shared with the tile tracer's vector copy of it
// (tile_primary_kernel.cpp), which must do the same operations in the same order so that both
// round alike (no fused multiply-add: the project compiles with -ffp-contract=off).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

namespace sombra {

// One ulp of the largest |coordinate| of p, at least the smallest normal float.
inline float sampleUlp(const glm::vec3& p) {
  const float m = std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z)));
  uint32_t bits;
  std::memcpy(&bits, &m, sizeof bits);
  const uint32_t exponent = bits >> 23;  // m >= 0: no sign bit
  if (exponent <= 24u) return 0x1p-126f;
  const uint32_t ulpBits = (exponent - 23u) << 23;
  float ulp;
  std::memcpy(&ulp, &ulpBits, sizeof ulp);
  return ulp;
}

// Error bound constants of sampleInDouble, in units of the double unit roundoff u = 2^-53:
// the normal n = (b - a) x (c - a) is within 5u of its magnitude (the corner differences and the
// cross product each round), the dot products n . (a - o) and n . d add 5u and 4u of theirs (the
// rounded difference a - o, three products and two sums), the quotient one u, and s d + o two
// more of the position.
constexpr double kRoundoff = 0x1p-53;
constexpr double kOffsetUnits = 10.0;
constexpr double kAlongUnits = 9.0;

// What sampleDouble() needs of a triangle a b c seen from `origin`: its normal
// n = (b - a) x (c - a), the magnitude cross product m of the two edges (a bound on |n|), the
// offset n . (a - origin) and its magnitude m . |a - origin|, all in double.
struct SamplePlane {
  double n[3];
  double m[3];
  double offset;
  double offsetMagnitude;
};

inline SamplePlane samplePlane(const glm::vec3& origin, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const double e1x = double(b.x) - double(a.x), e1y = double(b.y) - double(a.y), e1z = double(b.z) - double(a.z);
  const double e2x = double(c.x) - double(a.x), e2y = double(c.y) - double(a.y), e2z = double(c.z) - double(a.z);
  SamplePlane p;
  p.n[0] = e1y * e2z - e1z * e2y;
  p.n[1] = e1z * e2x - e1x * e2z;
  p.n[2] = e1x * e2y - e1y * e2x;
  p.m[0] = std::abs(e1y * e2z) + std::abs(e1z * e2y);
  p.m[1] = std::abs(e1z * e2x) + std::abs(e1x * e2z);
  p.m[2] = std::abs(e1x * e2y) + std::abs(e1y * e2x);
  const double ox = double(a.x) - double(origin.x), oy = double(a.y) - double(origin.y);
  const double oz = double(a.z) - double(origin.z);
  p.offset = p.n[0] * ox + p.n[1] * oy + p.n[2] * oz;
  p.offsetMagnitude = p.m[0] * std::abs(ox) + p.m[1] * std::abs(oy) + p.m[2] * std::abs(oz);
  return p;
}

// Where origin + s direction meets a plane, in double, and a bound on the distance of each
// coordinate from the exact point (+inf or NaN where the computation cannot bound it).
struct DoubleSample {
  double position[3];
  double error;
};

inline DoubleSample sampleOnPlane(const SamplePlane& p, const glm::vec3& origin, const glm::vec3& direction) {
  const double dx = direction.x, dy = direction.y, dz = direction.z;
  const double along = p.n[0] * dx + p.n[1] * dy + p.n[2] * dz;
  const double alongMagnitude = p.m[0] * std::abs(dx) + p.m[1] * std::abs(dy) + p.m[2] * std::abs(dz);
  const double s = p.offset / along;
  DoubleSample r;
  r.position[0] = double(origin.x) + s * dx;
  r.position[1] = double(origin.y) + s * dy;
  r.position[2] = double(origin.z) + s * dz;
  const double relative = kRoundoff * (kOffsetUnits * p.offsetMagnitude / std::abs(p.offset) +
                                       kAlongUnits * alongMagnitude / std::abs(along) + 3.0);
  r.error = std::max(std::abs(s * dx), std::max(std::abs(s * dy), std::abs(s * dz))) * relative +
            2.0 * kRoundoff *
                std::max(std::abs(r.position[0]), std::max(std::abs(r.position[1]), std::abs(r.position[2])));
  return r;
}

inline DoubleSample sampleDouble(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a,
                                 const glm::vec3& b, const glm::vec3& c) {
  return sampleOnPlane(samplePlane(origin, a, b, c), origin, direction);
}

struct SampleInDouble {
  glm::vec3 position{0.0f};
  bool precise = false;  // within sampleUlp(position) of the exact point on every axis
};

inline SampleInDouble sampleInDouble(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a,
                                     const glm::vec3& b, const glm::vec3& c) {
  const DoubleSample d = sampleDouble(origin, direction, a, b, c);
  SampleInDouble r;
  r.position = glm::vec3(float(d.position[0]), float(d.position[1]), float(d.position[2]));
  // NaN (along or offset 0) fails the test.
  r.precise = d.error <= 0.5 * double(sampleUlp(r.position));
  return r;
}

// The unit normal of the plane of triangle a b c turned towards the camera seen along `direction`:
// the G-buffer's normal. n = (b - a) x (c - a) in float; where its length underflows, the reversed
// unit direction.
inline glm::vec3 facingNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& direction) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  if (!(length > 0.0f)) return -glm::normalize(direction);
  return glm::dot(n, direction) > 0.0f ? -n / length : n / length;
}

}  // namespace sombra
