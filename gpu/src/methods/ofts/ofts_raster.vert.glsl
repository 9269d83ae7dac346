#version 460
// ofts' rasterization path draws one point per triangle; the geometry stage reads the triangle.
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
