#version 460
#extension GL_GOOGLE_include_directive : require
// One invocation per triangle with a non-zero facing: its light cap (sorted welded corners,
// counter-clockwise seen from the light) and, for a point light, the reversed dark cap at infinity.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Sorted { uvec4 sorted[]; };  // P0 < P1 < P2
layout(set = 0, binding = 1, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 2, std430) readonly buffer Vertices { vec4 vertices[]; };
layout(set = 0, binding = 3, std430) buffer Commands { uint commands[]; };
layout(set = 0, binding = 4, std430) writeonly buffer DarkCaps { vec4 darkCaps[]; };
layout(set = 0, binding = 5, std430) writeonly buffer LightCaps { vec4 lightCaps[]; };

layout(push_constant) uniform Parameters {
  vec4 light;
  uint count;
} pc;

#include "shadow_volume_math.glslh"

void main() {
  uint t = gl_GlobalInvocationID.x;
  if (t >= pc.count) return;
  int f = facing(planes[t], pc.light);
  if (f == 0) return;
  uvec4 s = sorted[t];
  vec4 p0 = vertices[s.x], p1 = vertices[f > 0 ? s.y : s.z], p2 = vertices[f > 0 ? s.z : s.y];
  uint v = atomicAdd(commands[8], 3u);
  lightCaps[v] = p0;
  lightCaps[v + 1] = p1;
  lightCaps[v + 2] = p2;
  if (pc.light.w != 0.0) {
    uint d = atomicAdd(commands[4], 3u);
    darkCaps[d] = extrude(p0.xyz, pc.light);
    darkCaps[d + 1] = extrude(p2.xyz, pc.light);
    darkCaps[d + 2] = extrude(p1.xyz, pc.light);
  }
}
