#pragma once
// Three-component vectors over any number type with +, - and * (CGAL's intervals and exact
// numbers): the exact predicates are written once on them and evaluated in each type.
namespace sombra {

template <class NT>
struct NumberVector {
  NT x, y, z;

  NumberVector operator+(const NumberVector& o) const { return {x + o.x, y + o.y, z + o.z}; }
  NumberVector operator-(const NumberVector& o) const { return {x - o.x, y - o.y, z - o.z}; }
  NumberVector operator*(const NT& s) const { return {x * s, y * s, z * s}; }
};

template <class NT>
NT dot(const NumberVector<NT>& a, const NumberVector<NT>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class NT>
NumberVector<NT> cross(const NumberVector<NT>& a, const NumberVector<NT>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace sombra
