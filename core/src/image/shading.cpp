#include "sombra/image/shading.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "image/shading_rows.hpp"

namespace sombra {
namespace {

uint32_t bitsOf(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

float floatOf(uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// The sRGB encoding steps up at 255 floats in (0, 1]: step[k] is the least float whose value is
// at least k (non-negative floats are ordered like their bit patterns, and the formula never
// decreases). For the lookup, start[b] is the value at the start of bucket b, the floats in
// [0, 1] sharing their top bits (bits >> kShift), from which a lookup steps up; with 8 mantissa
// bits per bucket it rarely has to. The vectors' table (shading_kernels::SrgbBuckets) holds per
// bucket its start and the float where it steps up, from the bucket below step[1]'s (below which
// every float encodes as 0), 3.3k buckets in the first-level cache: one lookup a value.
constexpr int kShift = 15;

struct SrgbTable {
  std::array<float, 257> step;
  std::vector<uint8_t> start;
  uint32_t firstBucket = 0;  // the bucket below step[1]'s
  std::vector<uint32_t> buckets;

  SrgbTable() {
    step[0] = 0.0f;
    for (int k = 1; k <= 255; ++k) {
      uint32_t low = bitsOf(0.0f), high = bitsOf(1.0f);  // formula(high) = 255 >= k
      while (low < high) {
        const uint32_t middle = low + (high - low) / 2;
        if (linearToSrgb8Formula(floatOf(middle)) >= k)
          high = middle;
        else
          low = middle + 1;
      }
      step[k] = floatOf(low);
    }
    step[256] = std::numeric_limits<float>::infinity();
    start.resize((bitsOf(1.0f) >> kShift) + 1);
    for (uint32_t b = 0; b < start.size(); ++b) start[b] = linearToSrgb8Formula(floatOf(b << kShift));
    firstBucket = (bitsOf(step[1]) >> kShift) - 1;
    for (uint32_t b = firstBucket; b < start.size(); ++b) {
      const uint32_t k = start[b];
      uint32_t stepUp = 0x8000u;
      if (k < 255 && bitsOf(step[k + 1]) >> kShift == b) {
        stepUp = bitsOf(step[k + 1]) & ((1u << kShift) - 1u);
        if (k + 1 < 255 && bitsOf(step[k + 2]) >> kShift == b)
          throw std::logic_error("linearToSrgb8: two steps of the encoding in one bucket");
      }
      buckets.push_back(k << 16 | stepUp);
    }
  }
};

const SrgbTable& srgbTable() {
  static const SrgbTable table;
  return table;
}

}  // namespace

uint8_t linearToSrgb8Formula(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float srgb = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(srgb * 255.0f));
}

uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return linearToSrgb8Formula(linear);  // zero, negative, NaN
  if (linear >= 1.0f) return 255;
  const SrgbTable& table = srgbTable();
  uint32_t k = table.start[bitsOf(linear) >> kShift];
  while (linear >= table.step[k + 1]) ++k;
  return uint8_t(k);
}

void shadeGBuffer(const GBuffer& gbuffer, const std::vector<const std::vector<uint8_t>*>& masks,
                  const std::vector<glm::vec3>& triangleBaseColor, const std::vector<glm::vec4>& lights, Image& out) {
  const size_t n = size_t(gbuffer.width) * gbuffer.height;
  if (lights.empty() || masks.size() != lights.size())
    throw std::invalid_argument(fmt::format("shadeGBuffer: {} masks for {} lights", masks.size(), lights.size()));
  for (const std::vector<uint8_t>* mask : masks)
    if (mask->size() != n || gbuffer.triangle.size() != n || gbuffer.position.size() != n ||
        gbuffer.normal.size() != n)
      throw std::invalid_argument(fmt::format("shadeGBuffer: {}x{} G-buffer with {} triangles, {} mask values",
                                              gbuffer.width, gbuffer.height, gbuffer.triangle.size(),
                                              mask->size()));
  if (out.width != gbuffer.width || out.height != gbuffer.height || out.channels != 3 || out.pixels.size() != 3 * n)
    out = Image(gbuffer.width, gbuffer.height, 3);
  const SrgbTable& table = srgbTable();
  const uint8_t background[3] = {linearToSrgb8(kBackground[0]), linearToSrgb8(kBackground[1]),
                                 linearToSrgb8(kBackground[2])};
  std::vector<shading_kernels::ShadingLight> shadingLights;
  for (size_t l = 0; l < lights.size(); ++l) {
    const glm::vec4& light = lights[l];
    const bool directional = light.w == 0.0f;
    shadingLights.push_back({directional, directional ? glm::vec3(light) : glm::vec3(light) / light.w, masks[l]->data()});
  }
  const shading_kernels::SrgbBuckets steps{table.buckets.data(), table.firstBucket};
  // Vector lanes gather a colour even on the background: an empty list still needs one.
  static const glm::vec3 anyColor(0.0f);
  const float* colors = triangleBaseColor.empty() ? &anyColor.x : &triangleBaseColor.data()->x;
  const size_t width = gbuffer.width;
  // The kernel checks every triangle's colour index as it goes: the first pixel without one.
  std::atomic<size_t> invalid{n};
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, gbuffer.height, 8), [&](const auto& rows) {
    const size_t last = rows.end() * width;
    const size_t bad = shading_kernels::shadePixels(gbuffer, shadingLights.data(), shadingLights.size(), colors,
                                                    triangleBaseColor.size(), steps, background,
                                                    rows.begin() * width, last, out.pixels.data());
    if (bad == last) return;
    size_t seen = invalid.load();
    while (bad < seen && !invalid.compare_exchange_weak(seen, bad)) {
    }
  });
  if (invalid.load() < n)
    throw std::invalid_argument(fmt::format("shadeGBuffer: triangle {} has no base colour ({} given)",
                                            gbuffer.triangle[invalid.load()], triangleBaseColor.size()));
}

Image shadeGBuffer(const GBuffer& gbuffer, const std::vector<std::vector<uint8_t>>& masks,
                   const std::vector<glm::vec3>& triangleBaseColor, const std::vector<glm::vec4>& lights) {
  std::vector<const std::vector<uint8_t>*> views;
  for (const std::vector<uint8_t>& mask : masks) views.push_back(&mask);
  Image image;
  shadeGBuffer(gbuffer, views, triangleBaseColor, lights, image);
  return image;
}

}  // namespace sombra
