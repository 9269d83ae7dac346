#include "triangle_image.hpp"

#include <fmt/format.h>

#include "glsl/triangle_image.h"
#include "sombra/gpu/method_options.hpp"
#include "texel_image_rows.hpp"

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
  return context.createImage(uint32_t(kWidth), uint32_t(rows(triangles)), vk::Format::eR32G32B32A32Uint,
                             vk::ImageUsageFlagBits::eStorage, vk::ImageAspectFlagBits::eColor);
}

}  // namespace sombra::gpu
