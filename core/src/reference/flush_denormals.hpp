#pragma once
// Embree expects flush-to-zero and denormals-are-zero in every thread that traces rays; TBB
// tasks run on pool threads, so each task body sets both and restores the caller's MXCSR after.
#include <pmmintrin.h>
#include <xmmintrin.h>

namespace sombra {

class ScopedFlushDenormals {
 public:
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

 private:
  unsigned saved_;
};

}  // namespace sombra
