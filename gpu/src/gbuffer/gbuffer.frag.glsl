#version 460
// Stores the point where the pixel-centre ray of PinholeRays meets the plane of the visible
// triangle (not an interpolated position, which would lie off the plane), the triangle's unit
// normal turned towards the camera, and the triangle index.
layout(push_constant) uniform View {
  mat4 viewProjection;
  vec4 origin;   // w: pixel scale
  vec4 forward;  // w: half width
  vec4 right;    // w: half height
  vec4 up;
} view;

layout(set = 0, binding = 0, std430) readonly buffer Positions { float coordinates[]; };
layout(set = 0, binding = 1, std430) readonly buffer Triangles { uint indices[]; };

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out uint outTriangle;

vec3 corner(uint triangle, uint k) {
  uint v = indices[3 * triangle + k];
  return vec3(coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]);
}

void main() {
  uint triangle = uint(gl_PrimitiveID);
  vec3 a = corner(triangle, 0);
  vec3 n = cross(corner(triangle, 1) - a, corner(triangle, 2) - a);
  float scale = view.origin.w;
  vec3 direction = view.forward.xyz + (gl_FragCoord.x * scale - view.forward.w) * view.right.xyz +
                   (view.right.w - gl_FragCoord.y * scale) * view.up.xyz;
  float t = dot(n, a - view.origin.xyz) / dot(n, direction);
  outPosition = vec4(view.origin.xyz + t * direction, 1.0);
  vec3 unit = normalize(n);
  outNormal = vec4(dot(unit, direction) > 0.0 ? -unit : unit, 0.0);
  outTriangle = triangle;
}
