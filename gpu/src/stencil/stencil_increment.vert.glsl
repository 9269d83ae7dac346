#version 460
// One triangle covering the whole viewport at the nearest depth, drawn once per instance: each
// draw adds 1 to the stencil of every pixel (z-pass's count of the camera).
void main() {
  vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(2.0 * corner - 1.0, 1.0, 1.0);
}
