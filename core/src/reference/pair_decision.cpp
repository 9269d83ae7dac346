#include "pair_decision.hpp"

#include <algorithm>
#include <cmath>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpq.h>

#include "sample_position.hpp"

namespace sombra {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Bounded {
  double value;
  double bound;  // |value - exact| <= bound
};

// det(r0, r1, r2) of rows known to within `error` (per component, absolute) of exact rows: the
// first-order effect of each row's error on the cofactor of the other two (their magnitudes
// widened by their errors) plus the rounding of the determinant of the rounded rows, 8u of the
// permanent.
Bounded determinant(const double r[3][3], const double error[3]) {
  const auto cofactor = [&](int i, int j, double* out) {
    out[0] = r[i][1] * r[j][2] - r[i][2] * r[j][1];
    out[1] = r[i][2] * r[j][0] - r[i][0] * r[j][2];
    out[2] = r[i][0] * r[j][1] - r[i][1] * r[j][0];
  };
  const auto magnitude = [&](int i, int j, double* out) {
    const auto m = [&](int row, int k) { return std::abs(r[row][k]) + error[row]; };
    out[0] = m(i, 1) * m(j, 2) + m(i, 2) * m(j, 1);
    out[1] = m(i, 2) * m(j, 0) + m(i, 0) * m(j, 2);
    out[2] = m(i, 0) * m(j, 1) + m(i, 1) * m(j, 0);
  };
  double c[3];
  cofactor(1, 2, c);
  const double value = r[0][0] * c[0] + r[0][1] * c[1] + r[0][2] * c[2];
  double bound = 0.0;
  double permanent = 0.0;
  for (int row = 0; row < 3; ++row) {
    double m[3];
    magnitude((row + 1) % 3, (row + 2) % 3, m);
    const double rowMagnitude = (std::abs(r[row][0]) + error[row]) * m[0] + (std::abs(r[row][1]) + error[row]) * m[1] +
                                (std::abs(r[row][2]) + error[row]) * m[2];
    permanent = std::max(permanent, rowMagnitude);
    bound += error[row] * (m[0] + m[1] + m[2]);
  }
  bound += 8.0 * kRoundoff * permanent;
  return {value, bound * (1.0 + 0x1p-40)};
}

// Rows x_j - y in double, each within u |x_j - y| + yError of the exact difference.
void differences(const glm::vec3* x, int count, const double* y, double yError, double rows[3][3], double* error) {
  for (int j = 0; j < count; ++j) {
    double big = 0.0;
    for (int k = 0; k < 3; ++k) {
      rows[j][k] = double(x[j][k]) - y[k];
      big = std::max(big, std::abs(rows[j][k]));
    }
    error[j] = kRoundoff * big + yError;
  }
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

PairDecision decidePairInDouble(const PairInput& pair) {
  const DoubleSample sample = sampleDouble(pair.origin, pair.direction, pair.own[0], pair.own[1], pair.own[2]);
  if (!(sample.error < 1e300)) return PairDecision::Undecided;
  const double light[3] = {pair.light.x, pair.light.y, pair.light.z};

  // The light's side of T's plane: det(v0 - L, v1 - L, v2 - L), exact where the bound cannot tell.
  double rows[3][3], error[3];
  differences(pair.occluder, 3, light, 0.0, rows, error);
  const Bounded v = determinant(rows, error);
  int lightSide = std::abs(v.value) > v.bound ? sign(v.value) : 0;
  if (lightSide == 0) {
    const auto point = [](const glm::vec3& p) { return Kernel::Point_3(p.x, p.y, p.z); };
    lightSide = int(CGAL::orientation(point(pair.light), point(pair.occluder[0]), point(pair.occluder[1]),
                                      point(pair.occluder[2])));
    if (lightSide == 0) return PairDecision::NotOccluding;
  }

  // The sample's side: det(v0 - p, v1 - p, v2 - p) must have the other sign.
  double planeRows[3][3], planeError[3];
  differences(pair.occluder, 3, sample.position, sample.error, planeRows, planeError);
  const Bounded plane = determinant(planeRows, planeError);
  bool undecided = false;
  if (sign(plane.value) * lightSide >= 0 && std::abs(plane.value) > plane.bound) return PairDecision::NotOccluding;
  if (std::abs(plane.value) <= plane.bound) undecided = true;

  // The crossing inside the closed triangle: lightSide det(v_j - L, v_(j+1) - L, p - L) >= 0.
  double toSample[3][3], toSampleError[3];
  for (int k = 0; k < 3; ++k) toSample[0][k] = sample.position[k] - light[k];
  {
    double big = 0.0;
    for (int k = 0; k < 3; ++k) big = std::max(big, std::abs(toSample[0][k]));
    toSampleError[0] = kRoundoff * big + sample.error;
  }
  for (int j = 0; j < 3; ++j) {
    const int next = (j + 1) % 3;
    const double edge[3][3] = {{rows[j][0], rows[j][1], rows[j][2]},
                               {rows[next][0], rows[next][1], rows[next][2]},
                               {toSample[0][0], toSample[0][1], toSample[0][2]}};
    const double edgeError[3] = {error[j], error[next], toSampleError[0]};
    const Bounded e = determinant(edge, edgeError);
    const double signed_ = e.value * lightSide;
    if (signed_ < -e.bound) return PairDecision::NotOccluding;
    if (signed_ <= e.bound) undecided = true;
  }
  return undecided ? PairDecision::Undecided : PairDecision::Occluding;
}

bool decidePairExactly(const PairInput& pair) {
  using Q = CGAL::Gmpq;
  const auto q3 = [](const glm::vec3& p, Q* out) {
    for (int k = 0; k < 3; ++k) out[k] = Q(p[k]);
  };
  Q a[3], b[3], c[3], o[3], d[3], l[3];
  q3(pair.own[0], a), q3(pair.own[1], b), q3(pair.own[2], c), q3(pair.origin, o), q3(pair.direction, d);
  q3(pair.light, l);
  const auto cross = [](const Q* x, const Q* y, Q* out) {
    out[0] = x[1] * y[2] - x[2] * y[1];
    out[1] = x[2] * y[0] - x[0] * y[2];
    out[2] = x[0] * y[1] - x[1] * y[0];
  };
  const auto dot = [](const Q* x, const Q* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const auto minus = [](const Q* x, const Q* y, Q* out) {
    for (int k = 0; k < 3; ++k) out[k] = x[k] - y[k];
  };
  // The exact sample.
  Q e1[3], e2[3], n[3], ao[3];
  minus(b, a, e1), minus(c, a, e2), cross(e1, e2, n), minus(a, o, ao);
  const Q along = dot(n, d);
  if (CGAL::sign(along) == CGAL::ZERO) return false;
  const Q s = dot(n, ao) / along;
  Q p[3];
  for (int k = 0; k < 3; ++k) p[k] = o[k] + s * d[k];
  const auto det = [&](const Q* x, const Q* y, const Q* z) {
    Q yz[3];
    cross(y, z, yz);
    return CGAL::sign(dot(x, yz));
  };
  Q v[3][3];
  for (int j = 0; j < 3; ++j) q3(pair.occluder[j], v[j]);
  Q vl[3][3], vp[3][3], pl[3];
  for (int j = 0; j < 3; ++j) minus(v[j], l, vl[j]), minus(v[j], p, vp[j]);
  minus(p, l, pl);
  const int lightSide = int(det(vl[0], vl[1], vl[2]));
  if (lightSide == 0) return false;
  const int sampleSide = int(det(vp[0], vp[1], vp[2]));
  if (sampleSide != -lightSide) return false;
  for (int j = 0; j < 3; ++j)
    if (int(det(vl[j], vl[(j + 1) % 3], pl)) * lightSide < 0) return false;
  return true;
}

}  // namespace sombra
