#version 460
// The visibility pass of GBufferPlanes::Visibility: the visible triangle's index alone (with the
// depth); gbuffer_resolve.comp.glsl computes the samples once per pixel afterwards.
layout(location = 0) out uint outTriangle;

void main() { outTriangle = uint(gl_PrimitiveID); }
