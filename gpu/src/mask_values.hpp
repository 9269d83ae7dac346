#pragma once
// The mask values of glsl/mask_values.glslh on the CPU, and what a byte read back from the mask
// image means.
#include <cstdint>

namespace sombra::gpu {

#include "glsl/mask_values.glslh"

enum class MaskReading : uint8_t { Shadow, Lit, Doubt };

// A byte of the R8_UNORM mask as the shaders read it (value / 255).
inline MaskReading readMaskByte(uint8_t byte) {
  const float value = float(byte) / 255.0f;
  return value < kMaskShadowBelow ? MaskReading::Shadow : value > kMaskLitAbove ? MaskReading::Lit : MaskReading::Doubt;
}

// The byte a shader's store of `value` leaves in the mask (round to nearest).
inline uint8_t maskByte(float value) { return uint8_t(value * 255.0f + 0.5f); }

}  // namespace sombra::gpu
