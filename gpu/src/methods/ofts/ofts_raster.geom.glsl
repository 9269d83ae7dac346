#version 460
#extension GL_GOOGLE_include_directive : require
// ofts' rasterization path: per triangle (point gl_PrimitiveIDIn) and active face, the primitive
// whose fragments are the texels the compute traversal visits (light_grid_coverage_bounds.glslh),
// with what the fragment stage needs to filter and test them: the projected triangle itself,
// pushed out by kGrowPixels, where it is drawn exactly enough (its corners' projection errors at
// most kTriangleError, every altitude at least a pixel, no corner angle below ~41 degrees), else
// the rectangle of the texel range (its edges on texel boundaries: texel centres are strictly
// inside or outside it). The caller sizes kGrowPixels (with the device's extra overestimation
// under VK_EXT_conservative_rasterization, or half a pixel's diagonal more where texel centres
// decide) so that every texel holding a point within kTriangleError plus half the margin of the
// triangle is drawn. A triangle whose plane holds the light or that its closed part drops
// (closed_part_rules.glslh) emits nothing.
layout(points) in;
layout(triangle_strip, max_vertices = 24) out;

layout(constant_id = 0) const bool kDepthBound = true;
layout(constant_id = 1) const float kGrowPixels = 0.0;
layout(constant_id = 2) const float kTriangleError = 0.0;  // texel coordinates

#include "light_grid.glslh"
layout(set = 0, binding = 6, std430) readonly buffer Windows { uint windows[]; };
uvec4 texelWindow(uint face) {
  return uvec4(windows[2u * face], windows[2u * face + 1u], windows[12u + 2u * face], windows[12u + 2u * face + 1u]);
}
#include "light_grid_coverage_bounds.glslh"
#include "ofts_depth.glslh"
#include "exact_orientation.glslh"
#define kClosedPartsBinding 15
#include "closed_part_rules.glslh"

layout(location = 0) flat out uvec4 cover;  // triangle, face, wedge, nearest depth (bits)
layout(location = 1) flat out uvec4 range;  // the texels first.xy to last.xy
layout(location = 2) flat out vec4 edges[3];  // n[i], reach[i]

void emit(vec2 ndc, uvec4 c, uvec4 r, vec4 e[3]) {
  gl_Position = vec4(ndc, 0.0, 1.0);
  cover = c;
  range = r;
  edges = e;
  EmitVertex();
}

// The corners (NDC = texel coordinates) of the projected triangle of light-space corners w pushed
// out by kGrowPixels, or false where the rectangle is drawn instead.
bool grownTriangle(vec3 w[3], out vec2 q[3]) {
  q = vec2[3](vec2(0.0), vec2(0.0), vec2(0.0));
  float error = max(projectionError(w[0]), max(projectionError(w[1]), projectionError(w[2])));
  if (!(error <= kTriangleError)) return false;
  float pixels = 0.5 * float(pc.size);
  vec2 a[3] = vec2[3](w[0].xy / w[0].z * pixels, w[1].xy / w[1].z * pixels, w[2].xy / w[2].z * pixels);
  for (int k = 0; k < 3; ++k)
    if (any(greaterThan(abs(a[k]), vec2(2.0 * pixels)))) return false;
  vec2 e[3] = vec2[3](a[1] - a[0], a[2] - a[1], a[0] - a[2]);
  float area2 = e[0].x * e[1].y - e[0].y * e[1].x;
  float longest = max(length(e[0]), max(length(e[1]), length(e[2])));
  if (!(abs(area2) >= longest)) return false;
  vec2 u[3];
  for (int i = 0; i < 3; ++i) u[i] = (area2 > 0.0 ? 1.0 : -1.0) * vec2(e[i].y, -e[i].x) / length(e[i]);
  for (int k = 0; k < 3; ++k) {
    vec2 before = u[(k + 2) % 3], after = u[k];
    float miter = 1.0 + dot(before, after);
    if (miter < 0.25) return false;
    q[k] = (a[k] + kGrowPixels * (before + after) / miter) / pixels;
  }
  return true;
}

void main() {
  uint triangle = uint(gl_PrimitiveIDIn);
  if (triangle >= pc.triangleCount || sides[triangle] == 0 || closedPartDrops(triangle, sides[triangle])) return;
  vec3 d[3] = vec3[3](lightRelative(corner(triangle, 0u)), lightRelative(corner(triangle, 1u)),
                      lightRelative(corner(triangle, 2u)));
  for (uint face = 0u; face < pc.faceCount; ++face) {
    if ((pc.faces & (1u << face)) == 0u) continue;
    vec3 w[3] = vec3[3](faceCoordinates(d[0], face), faceCoordinates(d[1], face), faceCoordinates(d[2], face));
    uvec2 first, last;
    GridLayer g = faceLayer(texelWindow(face));
    if (!coverageRange(w, g, first, last)) continue;
    vec3 n[3];
    float reach[3];
    bool wedge;
    coverageEdges(w, g, n, reach, wedge);
    uvec4 c = uvec4(triangle, face, wedge ? 1u : 0u, floatBitsToUint(kDepthBound ? nearestDepth(d, face) : 0.0));
    uvec4 r = uvec4(first, last);
    vec4 e[3] = vec4[3](vec4(n[0], reach[0]), vec4(n[1], reach[1]), vec4(n[2], reach[2]));
    vec2 q[3];
    if (wedge && grownTriangle(w, q)) {
      for (int k = 0; k < 3; ++k) emit(q[k], c, r, e);
    } else {
      // Texel x spans x * 2 / size - 1 to (x + 1) * 2 / size - 1 in NDC, exactly.
      float texel = 2.0 / float(pc.size);
      vec2 lo = vec2(first) * texel - 1.0, hi = vec2(last + 1u) * texel - 1.0;
      emit(lo, c, r, e);
      emit(vec2(hi.x, lo.y), c, r, e);
      emit(vec2(lo.x, hi.y), c, r, e);
      emit(hi, c, r, e);
    }
    EndPrimitive();
  }
}
