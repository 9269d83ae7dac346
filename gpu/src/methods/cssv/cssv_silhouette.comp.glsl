#version 460
#extension GL_GOOGLE_include_directive : require
// Ch. 8.2: one invocation per edge instance. Its multiplicity is the sum over its opposite
// triangles of facing(plane, light) times the order sign (reference-edge algorithm, the same
// float test as the CPU's facing()); a non-zero one appends |m| side quads, wound by its sign.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Instances { uvec4 instances[]; };  // A, B, first opposite, count
layout(set = 0, binding = 1, std430) readonly buffer Opposites { ivec2 opposites[]; };  // triangle, order sign
layout(set = 0, binding = 2, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 3, std430) readonly buffer Vertices { vec4 vertices[]; };      // welded, w = 1
layout(set = 0, binding = 4, std430) buffer Commands { uint commands[]; };  // 3 VkDrawIndirectCommand
layout(set = 0, binding = 5, std430) writeonly buffer Sides { vec4 sides[]; };

layout(push_constant) uniform Parameters {
  vec4 light;
  uint count;
} pc;

#include "shadow_volume_math.glslh"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  uvec4 instance = instances[i];
  int m = 0;
  for (uint k = instance.z; k < instance.z + instance.w; ++k)
    m += opposites[k].y * facing(planes[opposites[k].x], pc.light);
  if (m == 0) return;
  // Against A->B for m > 0 (B, A, A', B'), along it for m < 0 (A, B, B', A'), as buildShadowVolume.
  vec4 p = vertices[m > 0 ? instance.y : instance.x];
  vec4 q = vertices[m > 0 ? instance.x : instance.y];
  vec4 pInf = extrude(p.xyz, pc.light), qInf = extrude(q.xyz, pc.light);
  bool directional = pc.light.w == 0.0;
  uint perCopy = directional ? 3u : 6u;
  uint copies = uint(abs(m));
  uint v = atomicAdd(commands[0], perCopy * copies);
  for (uint c = 0; c < copies; ++c) {
    sides[v++] = p;
    sides[v++] = q;
    sides[v++] = qInf;
    if (!directional) {
      sides[v++] = p;
      sides[v++] = qInf;
      sides[v++] = pInf;
    }
  }
}
