#pragma once
// Exact segment-triangle predicates on float inputs, independent of Embree and of the tracer's
// tolerances: orientation signs from floating-point expansions (Shewchuk), exact for every float
// input whose products stay clear of underflow (coordinates above ~1e-90 in magnitude or zero).
#include <cmath>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace sombra::test {

// A number as a sum of non-overlapping doubles in increasing magnitude, without zeros.
class Expansion {
 public:
  Expansion() = default;
  explicit Expansion(double v) {
    if (v != 0.0) parts_.push_back(v);
  }

  Expansion operator+(const Expansion& o) const {
    Expansion sum = *this;
    for (const double b : o.parts_) sum.grow(b);
    return sum;
  }
  Expansion operator-() const {
    Expansion negated = *this;
    for (double& p : negated.parts_) p = -p;
    return negated;
  }
  Expansion operator-(const Expansion& o) const { return *this + (-o); }
  Expansion operator*(const Expansion& o) const {
    Expansion product;
    for (const double b : o.parts_)
      for (const double a : parts_) {
        const double x = a * b;
        product.grow(std::fma(a, b, -x));
        product.grow(x);
      }
    return product;
  }
  // The largest part carries the sign.
  int sign() const { return parts_.empty() ? 0 : (parts_.back() > 0.0) - (parts_.back() < 0.0); }

 private:
  // Shewchuk's Grow-Expansion with zero elimination: adds b exactly.
  void grow(double b) {
    std::vector<double> out;
    out.reserve(parts_.size() + 1);
    double q = b;
    for (const double e : parts_) {
      const double x = q + e;
      const double bv = x - q;
      const double y = (q - (x - bv)) + (e - bv);
      if (y != 0.0) out.push_back(y);
      q = x;
    }
    if (q != 0.0) out.push_back(q);
    parts_ = std::move(out);
  }

  std::vector<double> parts_;
};

// Sign of det[b - a, c - a, d - a]: positive when d is on the side of plane (a, b, c) that
// (b - a) x (c - a) points to. In double first, with Shewchuk's error bound for it (which covers
// the rounded differences); in expansions when that cannot tell.
inline int orient3d(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d) {
  const glm::dvec3 u = glm::dvec3(b) - glm::dvec3(a), v = glm::dvec3(c) - glm::dvec3(a), w = glm::dvec3(d) - glm::dvec3(a);
  const double det = u.x * (v.y * w.z - v.z * w.y) - u.y * (v.x * w.z - v.z * w.x) + u.z * (v.x * w.y - v.y * w.x);
  const glm::dvec3 au = glm::abs(u), av = glm::abs(v), aw = glm::abs(w);
  const double permanent = au.x * (av.y * aw.z + av.z * aw.y) + au.y * (av.x * aw.z + av.z * aw.x) +
                           au.z * (av.x * aw.y + av.y * aw.x);
  constexpr double kEpsilon = 0x1p-53;
  if (std::abs(det) > (7.0 + 56.0 * kEpsilon) * kEpsilon * permanent) return (det > 0.0) - (det < 0.0);
  Expansion m[3][3];
  const glm::vec3* rows[3] = {&b, &c, &d};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m[r][k] = Expansion((*rows[r])[k]) - Expansion(a[k]);
  const Expansion exact = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                          m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return exact.sign();
}

enum class Contact { Miss, Boundary, Cross };

// How the open segment (p, q) meets the closed triangle (a, b, c): Cross when it passes through
// the triangle's interior, p and q strictly on opposite sides of its plane; Boundary when it
// passes through an edge or corner that way; Miss otherwise (p or q in the plane counts as a
// miss: the segment is open, so it meets the plane at most at an excluded end). Degenerate
// triangles are missed.
inline Contact segmentContact(const glm::vec3& p, const glm::vec3& q, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c) {
  const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp == 0 || sq == 0 || sp == sq) return Contact::Miss;
  // Seen along p -> q, the crossing is inside when a, b, c wind the same way around the line.
  const int e0 = orient3d(p, q, a, b), e1 = orient3d(p, q, b, c), e2 = orient3d(p, q, c, a);
  if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return Contact::Miss;
  if (e0 == 0 && e1 == 0 && e2 == 0) return Contact::Miss;  // degenerate triangle
  return e0 != 0 && e1 != 0 && e2 != 0 ? Contact::Cross : Contact::Boundary;
}

// Where the float point x projects relative to triangle (a, b, c) in the projection that drops
// the normal's largest axis, exactly: 1 strictly inside, 0 on its boundary, -1 outside or for a
// degenerate triangle.
inline int projectedSide(const glm::vec3& x, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 n = glm::abs(glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a)));
  if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) return -1;
  const int drop = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
  const int i = (drop + 1) % 3, j = (drop + 2) % 3;
  const auto side = [&](const glm::vec3& u, const glm::vec3& v) {
    const Expansion ux(u[i]), uy(u[j]);
    return ((Expansion(v[i]) - ux) * (Expansion(x[j]) - uy) - (Expansion(v[j]) - uy) * (Expansion(x[i]) - ux)).sign();
  };
  const int s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
  if ((s0 < 0 || s1 < 0 || s2 < 0) && (s0 > 0 || s1 > 0 || s2 > 0)) return -1;
  return s0 != 0 && s1 != 0 && s2 != 0 ? 1 : 0;
}

// Whether the float point x lies in the closed triangle (a, b, c) exactly. A degenerate triangle
// holds nothing.
inline bool inClosedTriangle(const glm::vec3& x, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return orient3d(a, b, c, x) == 0 && projectedSide(x, a, b, c) >= 0;
}

}  // namespace sombra::test
