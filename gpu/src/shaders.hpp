#pragma once
// SPIR-V of the GLSL files under src/, compiled and embedded at build time (gpu/CMakeLists.txt):
// <name>.<stage>.glsl becomes shader_<name>_<stage>().
#include <cstdint>
#include <vector>

namespace sombra::gpu {

const std::vector<uint32_t>& shader_gbuffer_vert();
const std::vector<uint32_t>& shader_gbuffer_frag();
const std::vector<uint32_t>& shader_rt_shadow_comp();
const std::vector<uint32_t>& shader_cssv_silhouette_comp();
const std::vector<uint32_t>& shader_cssv_caps_comp();
const std::vector<uint32_t>& shader_shadow_volume_vert();
const std::vector<uint32_t>& shader_shadow_volume_frag();
const std::vector<uint32_t>& shader_stencil_mask_vert();
const std::vector<uint32_t>& shader_stencil_mask_frag();

}  // namespace sombra::gpu
