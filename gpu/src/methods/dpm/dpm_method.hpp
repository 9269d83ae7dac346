#pragma once
// Method dpm: deep primitive maps (Story 2015, thesis Sec. 3.2.2), omnidirectional. Per light, the
// light-space grid of light_grids/light_grid.hpp (six cube faces, or one orthographic face for a
// directional light, options.lightGrid.dpmSize texels per side) lists the triangles that may shadow each
// texel; each G-buffer sample then tests its texel's triangles with the reference's segment test
// and filters (rt's), so the mask is the reference's whatever the grid's size. With
// options.lightGrid.dpmClosedParts the triangles the light's closed parts drop (closed_part_rules.hpp)
// are in no list and decide no sample (their side 0 in the grid's image). Stages: "dpm_bin",
// "dpm_lookup". With options.workCounters it counts, summed over the frame's lights:
// "dpm_samples", "dpm_triangle_tests" (triangle-sample decisions), "dpm_list_length" (per sample
// the length of its texels' and its face's lists, 0 for a sample that tests every triangle) and
// "dpm_every_triangle_samples" (samples whose lists overflowed or whose error box spans more than
// 4 texels a side or leaves its face, dpm_shadow.comp.glsl), the
// first two per sample ("dpm_triangle_tests_per_sample", "dpm_list_length_per_sample") and their
// 99th percentiles over the samples ("dpm_triangle_tests_p99", "dpm_list_length_p99").
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createDpmMethod(const MethodSetup& setup);
// Bytes of the grid and its lists for `size` at the default --dpm-size and node pool.
uint64_t dpmMemoryEstimate(const WorkloadSize& size);

}  // namespace sombra::gpu
