#version 460
#extension GL_GOOGLE_include_directive : require
// Every layer of the map in one pass (thesis Sec. 4.3.1): each triangle is emitted into the
// layers of the draw's mask (object and face culling, decided on the CPU) that it can cover, with
// gl_Layer choosing the layer. A triangle entirely beyond one clip plane of a layer is left out
// there, which the clipper would do anyway.
layout(triangles) in;
layout(triangle_strip, max_vertices = 18) out;

layout(location = 0) in vec3 world[];
layout(location = 0) out float hemisphere;

#include "shadow_map_projection.glslh"

void main() {
  for (uint layer = 0u; layer < layerCount(); ++layer) {
    if ((sm.layerMask & (1u << layer)) == 0u) continue;
    vec4 c[3];
    float h[3];
    for (int k = 0; k < 3; ++k) c[k] = layerClip(world[k], layer, h[k]);
    bool outside = (h[0] < 0.0 && h[1] < 0.0 && h[2] < 0.0) ||
                   (c[0].x > c[0].w && c[1].x > c[1].w && c[2].x > c[2].w) ||
                   (c[0].x < -c[0].w && c[1].x < -c[1].w && c[2].x < -c[2].w) ||
                   (c[0].y > c[0].w && c[1].y > c[1].w && c[2].y > c[2].w) ||
                   (c[0].y < -c[0].w && c[1].y < -c[1].w && c[2].y < -c[2].w) ||
                   (c[0].z > c[0].w && c[1].z > c[1].w && c[2].z > c[2].w);
    if (outside) continue;
    for (int k = 0; k < 3; ++k) {
      gl_Position = c[k];
      gl_Layer = int(layer);
      hemisphere = h[k];
      EmitVertex();
    }
    EndPrimitive();
  }
}
