#pragma once
// One validated renderer for a whole test program: device creation is the slow part.
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sombra/gpu/renderer.hpp"

namespace sombra::test {

inline gpu::Renderer& validatedRenderer() {
  // The Vulkan loader and Mesa want a runtime directory even when headless.
  setenv("XDG_RUNTIME_DIR", "/tmp/sombra-runtime", 0);
  std::filesystem::create_directories(std::getenv("XDG_RUNTIME_DIR"));
  static gpu::Renderer renderer(gpu::DeviceOptions{"", true, {}});
  return renderer;
}

// One measured frame of `method`, no warm-up: what a test compares against the reference. Stencil
// methods count z-fail unless `zPass` (the default "auto" would be z-pass for both).
inline gpu::MethodOptions singleFrame(const std::string& method, bool zPass = false) {
  gpu::MethodOptions options;
  options.method = gpu::parseMethod(method);
  using Counting = gpu::StencilOptions::Counting;
  if (gpu::findMethod(method).stencil()) options.stencil.counting = zPass ? Counting::ZPass : Counting::ZFail;
  options.warmupFrames = 0;
  options.measuredFrames = 1;
  return options;
}

// Every precise Vulkan method, and every stencil method again with z-pass ("cssv+zpass"): the
// methods whose masks must equal the reference. Shadow maps are scored instead
// (gpu_shadow_map_test.cpp).
inline std::vector<std::string> methodVariants() {
  std::vector<std::string> all;
  for (const gpu::MethodTraits& method : gpu::methodTraits()) {
    if (!method.onDevice || !method.precise) continue;
    all.push_back(method.name);
    if (method.stencil()) all.push_back(method.name + "+zpass");
  }
  return all;
}

// A variant as a GoogleTest name: "tssv-triangle-two-pass+zpass" -> "tssv_triangle_two_pass_zpass".
inline std::string variantTestName(const std::string& variant) {
  std::string name;
  for (const char c : variant) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

// Fails the current test if validation reported errors, printing the first messages.
inline void expectNoValidationErrors(const gpu::Renderer& renderer) {
  std::string messages;
  for (const auto& m : renderer.validationMessages()) messages += m + "\n";
  EXPECT_EQ(renderer.validationErrors(), 0u) << messages;
}

}  // namespace sombra::test
