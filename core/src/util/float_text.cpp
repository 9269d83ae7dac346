#include "sombra/util/float_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

namespace sombra {

std::string parseFloat(const std::string& text, float& value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const float v = std::strtof(begin, &end);
  if (text.empty() || end != begin + text.size()) return "is not a number";
  // strtof spells infinities and NaNs too; a magnitude beyond float's range comes back infinite.
  if (std::isinf(v) && errno == ERANGE)
    return fmt::format("overflows float (its magnitude is above {})", std::numeric_limits<float>::max());
  if (!std::isfinite(v)) return "is not a finite number";
  // A non-zero decimal that rounds to zero or to a subnormal float: ERANGE, or a subnormal result.
  if ((v == 0.0f && errno == ERANGE) || (v != 0.0f && std::fabs(v) < std::numeric_limits<float>::min()))
    return fmt::format("underflows float (its magnitude is below the smallest normal float, {})",
                       std::numeric_limits<float>::min());
  value = v;
  return "";
}

}  // namespace sombra
