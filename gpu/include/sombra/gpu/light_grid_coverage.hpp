#pragma once
// How the light-space grid methods (dpm, ofts) find the texels a triangle covers, for `sombra
// methods` and reports.

namespace sombra::gpu {

// dpm's: "compute binning": a compute shader bins each triangle into every texel its widened cone
// from the light may meet (gpu/src/glsl/light_grid_coverage.glslh), on every device. ofts chooses
// with --ofts-coverage (Renderer::oftsCoverage() says what runs).
const char* lightGridCoveragePath();

}  // namespace sombra::gpu
