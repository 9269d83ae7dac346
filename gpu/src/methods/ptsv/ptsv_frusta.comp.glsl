#version 460
#extension GL_GOOGLE_include_directive : require
// Per triangle, its shadow frustum towards the light, classified against the root of the
// hierarchy: culled, marked, or queued for the traversal. Triangles whose plane holds the light
// (facing() on the rule-2 plane, as the reference and rt) and degenerate ones never occlude and
// get no frustum.
layout(local_size_x = 64) in;

#include "ptsv_common.glslh"
#include "linear_invocation.glslh"

const float kEpsilon = 5.9604645e-8;  // 2^-24: the unit roundoff of float

// The plane through p0 with normal m (not normalised) made from float vectors u and v
// (m = u x v), and in `error` a bound on |planeValue() - exact signed distance| over the scene's
// cube of side 2 * scale: the normal's direction error, about 16 eps |u| |v| / |m|, over
// distances up to 2 sqrt(3) scale, plus the rounding of the offset and of the evaluation. Zero
// plane and infinite bound where that fails (m too short, overflow).
vec4 boundedPlane(vec3 m, vec3 u, vec3 v, vec3 p0, out float error) {
  float len = length(m);
  vec3 n = m / len;
  vec4 plane = vec4(n, -dot(n, p0));
  error = kEpsilon * pc.scale * (64.0 * (length(u) * length(v) / len) + 64.0);
  bool bounded = len > 0.0 && !any(isnan(plane)) && !any(isinf(plane)) && !isinf(error) && !isnan(error);
  if (!bounded) error = 1.0 / 0.0;
  return bounded ? plane : vec4(0.0);
}

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount || facing(planes[triangle], pc.light) == 0) return;
  vec3 a = corner(triangle, 0), b = corner(triangle, 1), c = corner(triangle, 2);
  bool pointLight = pc.light.w != 0.0;
  vec3 lightPoint = pc.light.xyz / (pointLight ? pc.light.w : 1.0);
  // The side of the light, decided on the corners themselves with a bound on its rounding: a
  // wrong side would turn the frustum inside out. Too close to call, nothing is decided early.
  vec3 n = cross(b - a, c - a);
  vec3 toLight = pointLight ? lightPoint - a : lightPoint;
  float side = dot(n, toLight);
  float sideError = 32.0 * kEpsilon * length(b - a) * length(c - a) * length(toLight);
  Frustum f;
  const float infinity = 1.0 / 0.0;
  if (!(abs(side) > sideError) || isinf(sideError)) {
    for (int i = 0; i < 4; ++i) f.planes[i] = vec4(0.0);
    f.outer = f.inner = vec4(infinity);
  } else {
    if (side < 0.0) {  // wind a, b, c counter-clockwise as seen from the light
      vec3 t = b;
      b = c;
      c = t;
      n = -n;
    }
    float error[4];
    f.planes[0] = boundedPlane(-n, b - a, c - a, a, error[0]);
    vec3 corners[3] = vec3[3](a, b, c);
    for (int i = 0; i < 3; ++i) {
      vec3 p0 = corners[i], edge = corners[(i + 1) % 3] - p0;
      vec3 towards = pointLight ? lightPoint - p0 : lightPoint;
      f.planes[i + 1] = boundedPlane(cross(towards, edge), towards, edge, p0, error[i + 1]);
    }
    f.outer = vec4(error[0], error[1], error[2], error[3]);
    // The contact filters drop hits within roundingTolerance / kCoplanarSine of the sample along
    // the segment, or on planes within coplanarTolerance of it; farther than both beyond the
    // triangle's plane they cannot apply.
    float contact = 1.01 * max(pc.roundingTolerance / kCoplanarSine, pc.coplanarTolerance);
    f.inner = f.outer + vec4(contact, 0.0, 0.0, 0.0);
  }
  frusta[triangle] = f;
  uint k = classifyCell(f, pc.topLevel, 0u);
  if (k == kInside) mark(pc.topLevel, 0u);
  if (k != kStraddles) return;
  uint slot = atomicAdd(queued[0], 1u);
  if (slot < pc.capacity)
    pairs[slot] = uvec2(triangle, 0u);
  else
    traverseAlone(triangle, f, pc.topLevel, uvec2(0u));
}
