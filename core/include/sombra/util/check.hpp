#pragma once
// Internal invariants that a caller of a component must keep (sizes that fit, indices in range,
// objects that outlive others): a failed check throws std::logic_error naming the expression, both
// operands and where, so a broken contract surfaces at the boundary instead of as a wrong mask.
// Checks stay on in release builds; they guard boundaries, never inner loops.
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace sombra::detail {

template <typename A, typename B>
[[noreturn]] void checkFailed(const char* expression, const A& a, const B& b, const char* file, int line) {
  throw std::logic_error(fmt::format("{}:{}: check {} failed: {} vs {}", file, line, expression, a, b));
}

[[noreturn]] inline void checkFailed(const char* expression, const char* file, int line) {
  throw std::logic_error(fmt::format("{}:{}: check {} failed", file, line, expression));
}

}  // namespace sombra::detail

#define SOMBRA_CHECK(condition) \
  ((condition) ? void(0) : ::sombra::detail::checkFailed(#condition, __FILE__, __LINE__))
#define SOMBRA_CHECK_OP(a, op, b)                                                                  \
  do {                                                                                             \
    const auto& sombraCheckA = (a);                                                                \
    const auto& sombraCheckB = (b);                                                                \
    if (!(sombraCheckA op sombraCheckB))                                                           \
      ::sombra::detail::checkFailed(#a " " #op " " #b, sombraCheckA, sombraCheckB, __FILE__, __LINE__); \
  } while (false)
#define SOMBRA_CHECK_EQ(a, b) SOMBRA_CHECK_OP(a, ==, b)
#define SOMBRA_CHECK_NE(a, b) SOMBRA_CHECK_OP(a, !=, b)
#define SOMBRA_CHECK_LT(a, b) SOMBRA_CHECK_OP(a, <, b)
#define SOMBRA_CHECK_LE(a, b) SOMBRA_CHECK_OP(a, <=, b)
#define SOMBRA_CHECK_GT(a, b) SOMBRA_CHECK_OP(a, >, b)
#define SOMBRA_CHECK_GE(a, b) SOMBRA_CHECK_OP(a, >=, b)
