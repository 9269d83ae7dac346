#pragma once
// The floating-point modes of the referee's filters, each set for a scope and restored after it so
// that code around them runs in the caller's mode:
// - ScopedNearestRounding: IEEE's default, rounding to nearest with gradual underflow (neither
//   flush-to-zero nor denormals-are-zero), which the error bounds of BoundedDouble and the exact
//   error checks (TwoSum, fma) assume; the referee's threads run in it, Embree's traversal too.
// - ScopedUpwardRounding: rounding towards +infinity without flush-to-zero, which interval
//   arithmetic needs (CGAL::Interval_nt<false>): a flushed tiny positive bound would make an
//   interval miss its value.
#include <xmmintrin.h>

namespace sombra {

class ScopedRoundingMode {
 public:
  ScopedRoundingMode(const ScopedRoundingMode&) = delete;
  ScopedRoundingMode& operator=(const ScopedRoundingMode&) = delete;

 protected:
  explicit ScopedRoundingMode(unsigned rounding) : saved_(_mm_getcsr()) {
    constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;
    _mm_setcsr((saved_ & ~(_MM_ROUND_MASK | kFlushToZero | kDenormalsAreZero)) | rounding);
  }
  ~ScopedRoundingMode() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
};

class ScopedNearestRounding : public ScopedRoundingMode {
 public:
  ScopedNearestRounding() : ScopedRoundingMode(_MM_ROUND_NEAREST) {}
};

class ScopedUpwardRounding : public ScopedRoundingMode {
 public:
  ScopedUpwardRounding() : ScopedRoundingMode(_MM_ROUND_UP) {}
};

}  // namespace sombra
