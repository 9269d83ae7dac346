#version 460
#extension GL_GOOGLE_include_directive : require
// Z-pass needs the stencil count of the camera itself (Heidmann's method silently assumes 0): the
// number of per-triangle volumes holding it, i.e. of triangles with a non-zero facing that the
// segment from the camera to the light crosses (to infinity for a directional light). One
// invocation per triangle; then one `finish` invocation turns the count into the instance count of
// the indirect draw that increments the stencil, modulo 256 as the stencil wraps.
//
// The crossing test is watertight, so that a segment through an edge or vertex shared by several
// triangles is counted exactly once (an off-by-one inverts every pixel of the frame):
// - Range: the segment crosses the triangle's plane iff that plane separates camera and light
//   strictly, decided by facing() on the plane buffer's values, as the volumes are.
// - Inside: the line is tested in ray space (Woop, Benthin and Wald 2013): vertices relative to
//   the camera, sheared so that the line becomes the z axis. A welded vertex gets the same
//   projected bits in every triangle holding it. Each edge function is computed for the welded
//   edge in canonical order (lower index first; `sorted` has P0 < P1 < P2), so that two triangles
//   sharing an edge get exactly negated values, and `precise` keeps fma contraction from breaking
//   that.
// - Ties (an edge function exactly 0, a shared vertex on the line included) are broken by moving
//   the query point symbolically to (eps, eps^2): the perturbed edge function of the directed
//   edge P -> Q is P x Q + (Q - P) x (eps, eps^2), so a zero P x Q takes the sign of -(Q - P).y,
//   or of (Q - P).x where that is 0. Every triangle sees the same perturbed point, so exactly one
//   triangle of a fan or of a pair sharing an edge holds it.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Sorted { uvec4 sorted[]; };
layout(set = 0, binding = 1, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 2, std430) readonly buffer Vertices { vec4 vertices[]; };
// [0]: crossings, [4..7]: VkDrawIndirectCommand of the increments (vertices 3, first 0, 0).
layout(set = 0, binding = 3, std430) buffer Count { uint count[]; };

#include "stencil/camera_count_constants.h"

#include "linear_invocation.glslh"
#include "shadow_volume_math.glslh"

// The ray-space shear of the line camera + t * d: the axes (kx, ky, kz), with |d[kz]| largest,
// and the shear of x and y along z.
struct RaySpace {
  uint kx, ky, kz;
  float sx, sy;
};

RaySpace raySpace(vec3 d) {
  vec3 a = abs(d);
  RaySpace r;
  r.kz = a.x >= a.y ? (a.x >= a.z ? 0u : 2u) : (a.y >= a.z ? 1u : 2u);
  r.kx = (r.kz + 1u) % 3u;
  r.ky = (r.kx + 1u) % 3u;
  r.sx = d[r.kx] / d[r.kz];
  r.sy = d[r.ky] / d[r.kz];
  return r;
}

// Welded vertex v in ray space, its z dropped: the line passes through the origin.
vec2 project(RaySpace r, uint v) {
  precise vec3 a = vertices[v].xyz - pc.camera.xyz;
  precise float x = a[r.kx] - r.sx * a[r.kz];
  precise float y = a[r.ky] - r.sy * a[r.kz];
  return vec2(x, y);
}

// The side of the perturbed origin of the directed edge p -> q (p the lower welded index):
// sign of p x q, ties broken as described above.
int side(vec2 p, vec2 q) {
  precise float e = p.x * q.y - p.y * q.x;
  if (e != 0.0) return e > 0.0 ? 1 : -1;
  if (q.y != p.y) return q.y < p.y ? 1 : -1;
  return q.x > p.x ? 1 : (q.x < p.x ? -1 : 0);
}

bool crosses(uvec4 s, vec4 plane, int f, RaySpace r) {
  if (facing(plane, pc.camera) != -f) return false;
  vec2 p0 = project(r, s.x), p1 = project(r, s.y), p2 = project(r, s.z);
  // The cycle P0 -> P1 -> P2 -> P0; its last edge is the canonical P0 -> P2 reversed.
  int a = side(p0, p1), b = side(p1, p2), c = -side(p0, p2);
  return a != 0 && a == b && b == c;
}

void main() {
  if (pc.finish != 0u) {
    count[5] = count[0] & 255u;
    return;
  }
  uint t = linearInvocation();
  if (t >= pc.triangles) return;
  int f = facing(planes[t], pc.light);
  if (f == 0) return;
  vec3 d = pc.light.w != 0.0 ? pc.light.xyz / pc.light.w - pc.camera.xyz : pc.light.xyz;
  if (d == vec3(0.0)) return;
  if (crosses(sorted[t], planes[t], f, raySpace(d))) atomicAdd(count[0], 1u);
}
