#version 460
// G-buffer pass: the whole triangle soup in one draw, so gl_PrimitiveID is the scene triangle.
layout(location = 0) in vec3 position;

#include "gbuffer_view.glslh"

void main() { gl_Position = view.viewProjection * vec4(position, 1.0); }
