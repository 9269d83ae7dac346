#version 460
// One vertex per patch of the per-triangle methods: its index (firstVertex included, unlike the
// control stage's gl_PrimitiveID) is the triangle, so the triangles can be drawn in batches.
layout(location = 0) out uint triangle;

void main() { triangle = uint(gl_VertexIndex); }
