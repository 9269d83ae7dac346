#version 460
// The depth tssv_triangle_single_pass.tese.glsl gives each face; 1 is the near plane (reversed).
layout(location = 0) flat in vec4 depthPlane;

void main() {
  if (depthPlane.w != 0.0)
    gl_FragDepth = gl_FragCoord.z >= 1.0 ? 1.0 : 0.0;
  else
    gl_FragDepth = clamp(depthPlane.x * gl_FragCoord.x + depthPlane.y * gl_FragCoord.y + depthPlane.z, 0.0, 1.0);
}
