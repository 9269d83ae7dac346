#include "triangle_image.hpp"

#include <fmt/format.h>

#include "glsl/triangle_image.h"
#include "sombra/gpu/method_options.hpp"
#include "texel_image_rows.hpp"
#include "texel_table_image.hpp"

namespace sombra::gpu {
namespace {

constexpr uint64_t kWidth = 3 * glsl::kTrianglesPerImageRow;

uint64_t rows(uint64_t triangles) { return texelImageRows(3 * triangles, kWidth); }

}  // namespace

uint64_t triangleImageBytes(uint64_t triangles) { return texelImageBytes(3 * triangles, kWidth); }

std::string triangleImageProblem(const Context& context, uint64_t triangles) {
  const uint64_t side = context.physicalDevice().getProperties().limits.maxImageDimension2D;
  if (rows(triangles) <= side) return "";
  return fmt::format("{} triangles need a triangle image of {} rows, over the device's maxImageDimension2D of {}",
                     triangles, rows(triangles), side);
}

Image createTriangleImage(const Context& context, uint64_t triangles) {
  const std::string problem = triangleImageProblem(context, triangles);
  if (!problem.empty()) throw OptionError(MethodOption::MemoryBudget, problem);
  return createTexelTable(context, 3 * triangles, uint32_t(kWidth));
}

}  // namespace sombra::gpu
