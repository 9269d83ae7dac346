#version 460
#extension GL_GOOGLE_include_directive : require
// gpu_exact_orientation_test's probe: exactDeterminantSign() (exact_orientation.glslh) of each
// case's four rows.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Rows { vec4 rows[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Signs { int signs[]; };

layout(push_constant) uniform Constants { uint count; } pc;

#include "exact_orientation.glslh"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  vec4 r[4] = vec4[4](rows[4u * i], rows[4u * i + 1u], rows[4u * i + 2u], rows[4u * i + 3u]);
  signs[i] = exactDeterminantSign(r);
}
