#version 460
#extension GL_GOOGLE_include_directive : require
// Ch. 6.1, second method (Fig. 6.2): one patch per triangle, tessellated into its whole closed
// volume on the 11 x 9 grid of tssv_triangle_single_pass.tese.glsl.
#include "adjacency_pulling.glslh"
#include "triangle_patch.glslh"

void main() { emitTrianglePatch(vec2(11.0, 9.0)); }
