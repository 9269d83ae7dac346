#pragma once
// The floating-point mode interval arithmetic needs (CGAL::Interval_nt<false>): rounding towards
// +infinity, and neither flush-to-zero nor denormals-are-zero, which would round a tiny positive
// bound down to 0 and make an interval miss its value. Set for a batch of interval operations
// and restored afterwards, so that Embree and every other float code run in the caller's mode.
#include <xmmintrin.h>

namespace sombra {

class ScopedUpwardRounding {
 public:
  ScopedUpwardRounding() : saved_(_mm_getcsr()) {
    constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;
    _mm_setcsr((saved_ & ~(_MM_ROUND_MASK | kFlushToZero | kDenormalsAreZero)) | _MM_ROUND_UP);
  }
  ~ScopedUpwardRounding() { _mm_setcsr(saved_); }
  ScopedUpwardRounding(const ScopedUpwardRounding&) = delete;
  ScopedUpwardRounding& operator=(const ScopedUpwardRounding&) = delete;

 private:
  unsigned saved_;
};

}  // namespace sombra
