#version 460
// One triangle that covers the whole viewport (corners (-1,-1), (3,-1), (-1,3) in clip space), so
// that the fragment pass shades every pixel once, with no diagonal seam.
void main() {
  vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
