#pragma once
// The first, fastest stage of the referee's filter: a polynomial in float inputs evaluated in
// double together with a bound on its rounding error (a semi-static filter).
//
// Each value carries `magnitude`, the same expression evaluated on absolute values with + for -
// (so it bounds every partial sum), and `rounds`, k: 0 for an exact input, 1 for the rounded
// difference of two inputs (difference(): a coordinate taken into a frame near the sample, whose
// magnitude is then that of the difference, not of the coordinates), max(k_a, k_b) + 1 for a sum,
// k_a + k_b + 1 for a product. By induction over the expression (fl(a op b) = (a op b)(1 + e),
// |e| <= u = 2^-53): |computed - exact| <= ((1 + u)^k - 1) * exact magnitude, and the computed
// magnitude is at least the exact one times (1 - u)^k, so the error is below (k + 1) u magnitude
// for every k < 2^40.
//
// Underflow: a product that underflows adds an absolute error of at most 2^-1075, multiplied by
// the partial derivative of the result, a polynomial of degree at most 6 in the inputs with
// coefficients summing to less than 3^7: with every input at most 2^60 in magnitude (callers
// check; larger inputs skip this stage), below 3^7 2^366 2^-1075 per product, so less than 2^-690
// for the few hundred products of any predicate here. Nor can anything overflow (magnitudes stay
// below 2^450). A magnitude of exactly 0 means every monomial is 0: nonzero inputs and differences
// of floats are at least 2^-149, so no product of at most 7 of them underflows to 0.
// Callers run in round-to-nearest without flush-to-zero (ScopedNearestRounding).
#include <algorithm>
#include <cmath>

namespace sombra {

struct BoundedDouble {
  double value = 0.0;
  double magnitude = 0.0;
  int rounds = 0;

  BoundedDouble() = default;
  BoundedDouble(double v) : value(v), magnitude(std::abs(v)) {}  // an exact input

  // a - b, rounded once.
  static BoundedDouble difference(double a, double b) {
    BoundedDouble d(a - b);
    d.rounds = 1;
    return d;
  }

  // A bound on |computed - exact|.
  double error() const { return double(rounds + 1) * 0x1p-53 * magnitude + 0x1p-690; }
  // The certain sign, or 2 where the bound cannot tell.
  int sign() const {
    if (rounds == 0 || magnitude == 0.0) return (value > 0.0) - (value < 0.0);
    const double bound = error();
    return value > bound ? 1 : value < -bound ? -1 : 2;
  }
};

inline BoundedDouble operator+(const BoundedDouble& a, const BoundedDouble& b) {
  BoundedDouble r;
  r.value = a.value + b.value;
  r.magnitude = a.magnitude + b.magnitude;
  r.rounds = std::max(a.rounds, b.rounds) + 1;
  return r;
}

inline BoundedDouble operator-(const BoundedDouble& a, const BoundedDouble& b) {
  BoundedDouble r;
  r.value = a.value - b.value;
  r.magnitude = a.magnitude + b.magnitude;
  r.rounds = std::max(a.rounds, b.rounds) + 1;
  return r;
}

inline BoundedDouble operator*(const BoundedDouble& a, const BoundedDouble& b) {
  BoundedDouble r;
  r.value = a.value * b.value;
  r.magnitude = a.magnitude * b.magnitude;
  r.rounds = a.rounds + b.rounds + 1;
  return r;
}

}  // namespace sombra
