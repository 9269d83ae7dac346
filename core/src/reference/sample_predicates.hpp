#pragma once
// The referee's predicates as polynomials in the float inputs (docs/EXACTNESS.md), written once
// for any number type. No division: the sample p, where the ray c + t d meets the plane of its
// triangle (a0, a1, a2) with normal n = (a1 - a0) x (a2 - a0), is the homogeneous point
// (c D + d N, D) with D = n . d and N = n . (a0 - c), so p - u = ((c - u) D + d N) / D for any
// point u. A light (l, w) is the point l / w (w > 0) or the direction l (w = 0); l - w u is then
// the homogeneous offset of the light from u, and every formula below holds for both kinds.
// Degrees in the inputs: D, N 3; the sample's side of a plane 6; an edge's side 7. Every formula
// is invariant under translation: points may be given in any frame (stage_inputs.hpp).
#include <array>

#include <glm/glm.hpp>

#include "number_vector.hpp"

namespace sombra {

using TriangleCorners = std::array<glm::vec3, 3>;

template <class NT>
struct Corners {
  NumberVector<NT> u[3];
  NumberVector<NT> normal() const { return cross(u[1] - u[0], u[2] - u[0]); }
};

template <class NT>
struct HomogeneousLight {
  NumberVector<NT> l;
  NT w;
  // l - w u: the light's offset from u, times w (its direction for w = 0).
  NumberVector<NT> offsetFrom(const NumberVector<NT>& u) const { return l - u * w; }
};

// The sample of one ray on the plane of its own triangle.
template <class NT>
struct SampleTerms {
  NumberVector<NT> c, d;  // camera position, ray direction
  NT D, N;                // n . d and n . (a0 - c): t = N / D

  static SampleTerms of(const NumberVector<NT>& camera, const NumberVector<NT>& direction, const Corners<NT>& own) {
    SampleTerms s{camera, direction, NT(0.0), NT(0.0)};
    const NumberVector<NT> n = own.normal();
    s.D = dot(n, s.d);
    s.N = dot(n, own.u[0] - s.c);
    return s;
  }
  // D (p - u).
  NumberVector<NT> offsetFrom(const NumberVector<NT>& u) const { return (c - u) * D + d * N; }
};

// Positive where the light lies on the side of T's plane that T's normal points to.
template <class NT>
NT lightSide(const Corners<NT>& t, const HomogeneousLight<NT>& light) {
  return dot(t.normal(), light.offsetFrom(t.u[0]));
}

// D times the signed distance of the sample from T's plane, times |n_T|: its sign times sign(D)
// is the sample's side.
template <class NT>
NT scaledSampleSide(const Corners<NT>& t, const SampleTerms<NT>& s) {
  return dot(t.normal(), s.offsetFrom(t.u[0]));
}

// det[D (p - ui); l - w ui; uj - ui]: the side of the plane through p, the light and the edge
// (ui, uj). Where p and the light lie strictly on opposite sides of T's plane, the line from p to
// the light meets closed T iff the three edges (u0, u1), (u1, u2), (u2, u0) give no two strictly
// opposite signs (their common factor D w, or D for w = 0, does not change that).
template <class NT>
NT edgeSide(const SampleTerms<NT>& s, const HomogeneousLight<NT>& light, const NumberVector<NT>& ui,
            const NumberVector<NT>& uj) {
  return dot(s.offsetFrom(ui), cross(light.offsetFrom(ui), uj - ui));
}

// det[ai - c; aj - c; d]: the side of the plane through the ray's line and the edge (ai, aj); the
// line meets closed triangle (a0, a1, a2) iff the three edges give no two strictly opposite signs.
template <class NT>
NT rayEdgeSide(const SampleTerms<NT>& s, const NumberVector<NT>& ai, const NumberVector<NT>& aj) {
  return dot(ai - s.c, cross(aj - s.c, s.d));
}

}  // namespace sombra
